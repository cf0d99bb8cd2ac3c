#pragma once
// The monitor's LCM side: publishes the loop's snapshots on HIL_STATE / HIL_STATS
// (and frames on HIL_CAN when enabled), and hands HIL_COMMAND messages that pass the
// command gate (off by default, optionally signed; command_gate.hpp) to a callback.
// Runs on a non-real-time thread; one thread calls all of it. LCM trouble (an URL
// that cannot be created, a failing publish) is reported once on stderr and counted,
// never thrown: the simulator keeps running without monitoring.
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "hil/monitor/channels.hpp"
#include "hil/monitor/command_gate.hpp"
#include "hil/monitor/monitor_counters.hpp"
#include "hil/rt/command.hpp"
#include "hil/rt/frame_record.hpp"
#include "hil/rt/snapshot.hpp"

namespace hil::monitor {

inline constexpr double kMaxStateRateHz = 1000.0;

enum class PublishStatus : std::uint8_t { kOk, kEncodeError, kSendError };

struct PublisherConfig {
  std::string url{kDefaultLcmUrl};
  double loop_period_s = 1e-3;
  // HIL_STATE every Nth tick, N = ceil(loop rate / state_rate_hz): every tick of a
  // 1 ms loop by default, every 10th of a 100 us loop. 0 disables HIL_STATE.
  double state_rate_hz = kMaxStateRateHz;
  double stats_rate_hz = 1.0;  // HIL_STATS, by the loop's monotonic time; 0 disables
  bool publish_can = false;    // HIL_CAN: one message per frame given to publish_frame()
  // HIL_COMMAND is taken on this URL (its own LCM instance) instead of `url`, so that
  // state can leave the host (ttl=1) while commands stay on it (ttl=0). Empty: `url`.
  std::string command_url;
  CommandPolicy commands;  // off by default
};

class LcmPublisher {
 public:
  // Takes a command that passed the gate to the loop; false: it could not (queue
  // full), and the command is counted as rejected.
  using CommandHandler = std::function<bool(const rt::Command&)>;

  // Throws std::invalid_argument for a configuration out of range (before any LCM).
  LcmPublisher(PublisherConfig config, CommandHandler on_command);
  ~LcmPublisher();
  LcmPublisher(const LcmPublisher&) = delete;
  LcmPublisher& operator=(const LcmPublisher&) = delete;

  bool lcm_available() const { return counters_.lcm_available; }
  std::uint64_t state_decimation() const { return state_decimation_; }

  // Publishes what is due for this snapshot; a snapshot of an already seen tick is
  // ignored, so the caller may hand the latest snapshot as often as it likes.
  void publish(const rt::Snapshot& snapshot);
  // HIL_STATS now, whatever the rate (e.g. the final statistics at shutdown).
  void publish_stats(const rt::Snapshot& snapshot);
  // One HIL_CAN message (when publish_can), e.g. for each record of rt's FrameRing.
  void publish_frame(const rt::FrameRecord& record, std::uint64_t tick);

  // Waits up to timeout_ms for HIL_COMMAND messages, then dispatches all that are
  // queued; returns how many commands the callback took. Without LCM it just sleeps
  // timeout_ms, so a caller's loop keeps its pace.
  int handle_commands(int timeout_ms);

  const MonitorCounters& counters() const { return counters_; }
  const PublisherConfig& config() const { return config_; }

 private:
  struct Lcm;  // keeps lcm-cpp.hpp and the generated types out of this header

  void publish_state(const rt::Snapshot& snapshot);
  bool publish_result(std::string_view channel, PublishStatus status);
  void dispatch_command(const void* data, std::size_t size);
  void reject_command(CommandVerdict why, std::optional<std::int64_t> sequence,
                      const std::string& error);

  PublisherConfig config_;
  CommandHandler on_command_;
  std::uint64_t state_decimation_ = 1;
  std::int64_t stats_period_ns_ = 0;
  MonitorCounters counters_;
  bool have_tick_ = false;
  std::uint64_t last_tick_ = 0;
  bool have_state_ = false;
  std::uint64_t last_state_tick_ = 0;
  bool have_stats_ = false;
  std::int64_t last_stats_ns_ = 0;
  bool publish_error_reported_ = false;
  CommandGate gate_;
  std::uint32_t rejection_causes_reported_ = 0;  // bit per cause: printed once each
  std::unique_ptr<Lcm> lcm_;
};

}  // namespace hil::monitor
