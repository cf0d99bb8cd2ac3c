#include "hil/monitor/lcm_publisher.hpp"

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <lcm/lcm-cpp.hpp>
#include <stdexcept>
#include <thread>
#include <vector>

#include "hil/hil_can_frame_t.hpp"
#include "hil/hil_command_t.hpp"
#include "hil/hil_state_t.hpp"
#include "hil/hil_stats_t.hpp"
#include "hil/monitor/can_frame_message.hpp"
#include "hil/monitor/command_message.hpp"
#include "hil/monitor/state_message.hpp"
#include "hil/monitor/stats_message.hpp"
#include "hil/rt/clock.hpp"

namespace hil::monitor {

// The LCM instances and the messages and encode buffer reused for every publish.
// `commands` is the instance HIL_COMMAND is taken on: `lcm` itself, or its own.
struct LcmPublisher::Lcm {
  explicit Lcm(const std::string& url) : lcm(url) {}
  lcm::LCM lcm;
  std::unique_ptr<lcm::LCM> own_command_lcm;
  lcm::LCM* commands = nullptr;  // null: no LCM to take commands on
  hil::hil_state_t state{};
  hil::hil_stats_t stats{};
  hil::hil_can_frame_t frame{};
  std::vector<std::uint8_t> buffer;
};

namespace {

void check_rate(double rate_hz, double max_hz, const char* what) {
  if (!std::isfinite(rate_hz) || rate_hz < 0.0 || rate_hz > max_hz) {
    throw std::invalid_argument(std::string(what) + " must be within [0, " +
                                std::to_string(max_hz) + "] Hz, got " + std::to_string(rate_hz));
  }
}

// Every Nth tick so that the state rate never exceeds the one asked for; the
// epsilon keeps 1 kHz on a 1 ms loop at N = 1 despite rounding.
std::uint64_t decimation_for(double loop_period_s, double rate_hz) {
  const double ticks_per_state = 1.0 / (rate_hz * loop_period_s);
  return std::max<std::uint64_t>(1, static_cast<std::uint64_t>(std::ceil(ticks_per_state - 1e-9)));
}

// Encodes into the reused buffer (grown once) and publishes.
template <typename Message>
PublishStatus encode_and_publish(lcm::LCM& lcm, std::vector<std::uint8_t>& buffer,
                                 std::string_view channel, const Message& message) {
  const int size = message.getEncodedSize();
  if (buffer.size() < static_cast<std::size_t>(size)) buffer.resize(static_cast<std::size_t>(size));
  const int encoded = message.encode(buffer.data(), 0, size);
  if (encoded < 0) return PublishStatus::kEncodeError;
  const int status =
      lcm.publish(std::string(channel), buffer.data(), static_cast<unsigned int>(encoded));
  return status == 0 ? PublishStatus::kOk : PublishStatus::kSendError;
}

std::int64_t realtime_now_ns() { return rt::MonotonicClock().wall_ns(); }

std::uint64_t& rejection_counter(CommandRejections& by, CommandVerdict why) {
  switch (why) {
    case CommandVerdict::kDisabled:
      return by.disabled;
    case CommandVerdict::kUnsigned:
      return by.unsigned_commands;
    case CommandVerdict::kBadTag:
      return by.bad_tag;
    case CommandVerdict::kReplayed:
      return by.replayed;
    case CommandVerdict::kClock:
      return by.clock;
    case CommandVerdict::kQueueFull:
      return by.queue_full;
    case CommandVerdict::kAccepted:  // not a rejection; not reached
    case CommandVerdict::kInvalid:
      break;
  }
  return by.invalid;
}

}  // namespace

LcmPublisher::LcmPublisher(PublisherConfig config, CommandHandler on_command)
    : config_(std::move(config)),
      on_command_(std::move(on_command)),
      gate_(config_.commands, realtime_now_ns()) {
  counters_.commands_enabled = config_.commands.enabled;
  counters_.commands_authenticated = config_.commands.key.has_value();
  if (!std::isfinite(config_.loop_period_s) || config_.loop_period_s <= 0.0) {
    throw std::invalid_argument("loop period must be > 0 s");
  }
  check_rate(config_.state_rate_hz, kMaxStateRateHz, "HIL_STATE rate");
  check_rate(config_.stats_rate_hz, kMaxStateRateHz, "HIL_STATS rate");
  if (config_.state_rate_hz > 0.0) {
    state_decimation_ = decimation_for(config_.loop_period_s, config_.state_rate_hz);
  }
  if (config_.stats_rate_hz > 0.0) {
    stats_period_ns_ = static_cast<std::int64_t>(std::llround(1e9 / config_.stats_rate_hz));
  }

  lcm_ = std::make_unique<Lcm>(config_.url);
  counters_.lcm_available = lcm_->lcm.good();
  if (!counters_.lcm_available) {
    std::fprintf(stderr,
                 "hil-monitor: cannot create LCM on '%s': no monitoring, no HIL_COMMAND; "
                 "the simulator keeps running\n",
                 config_.url.c_str());
    return;
  }
  lcm_->commands = &lcm_->lcm;
  if (!config_.command_url.empty() && config_.command_url != config_.url) {
    lcm_->own_command_lcm = std::make_unique<lcm::LCM>(config_.command_url);
    lcm_->commands = lcm_->own_command_lcm.get();
    if (!lcm_->commands->good()) {
      lcm_->commands = nullptr;
      std::fprintf(stderr, "hil-monitor: cannot create LCM on '%s': no HIL_COMMAND\n",
                   config_.command_url.c_str());
      return;
    }
  }
  // Subscribed even while commands are off, so that what arrives is counted.
  lcm_->commands->subscribeFunction(
      std::string(kCommandChannel),
      +[](const lcm::ReceiveBuffer* buffer, const std::string&, LcmPublisher* self) {
        self->dispatch_command(buffer->data, buffer->data_size);
      },
      this);
}

LcmPublisher::~LcmPublisher() = default;

void LcmPublisher::publish(const rt::Snapshot& snapshot) {
  if (have_tick_ && snapshot.tick == last_tick_) return;
  if (have_tick_ && snapshot.tick < last_tick_) {
    have_state_ = false;  // the loop started counting again: follow it
  }
  have_tick_ = true;
  last_tick_ = snapshot.tick;

  if (config_.state_rate_hz > 0.0) {
    if (!have_state_) {
      publish_state(snapshot);
    } else if (snapshot.tick >= last_state_tick_ + state_decimation_) {
      const std::uint64_t due = (snapshot.tick - last_state_tick_) / state_decimation_;
      counters_.states_not_seen += due - 1;
      publish_state(snapshot);
    }
  }
  if (stats_period_ns_ > 0 &&
      (!have_stats_ || snapshot.monotonic_ns - last_stats_ns_ >= stats_period_ns_)) {
    publish_stats(snapshot);
  }
}

void LcmPublisher::publish_state(const rt::Snapshot& snapshot) {
  have_state_ = true;
  last_state_tick_ = snapshot.tick;
  fill_state_message(snapshot, lcm_->state);
  if (!counters_.lcm_available) {
    ++counters_.not_published;
  } else if (publish_result(kStateChannel, encode_and_publish(lcm_->lcm, lcm_->buffer,
                                                              kStateChannel, lcm_->state))) {
    ++counters_.states_published;
  }
}

void LcmPublisher::publish_stats(const rt::Snapshot& snapshot) {
  have_stats_ = true;
  last_stats_ns_ = snapshot.monotonic_ns;
  fill_stats_message(snapshot, counters_, lcm_->stats);
  if (!counters_.lcm_available) {
    ++counters_.not_published;
  } else if (publish_result(kStatsChannel, encode_and_publish(lcm_->lcm, lcm_->buffer,
                                                              kStatsChannel, lcm_->stats))) {
    ++counters_.stats_published;
  }
}

void LcmPublisher::publish_frame(const rt::FrameRecord& record, std::uint64_t tick) {
  if (!config_.publish_can) return;
  fill_can_frame_message(record, tick, lcm_->frame);
  if (!counters_.lcm_available) {
    ++counters_.not_published;
  } else if (publish_result(kCanChannel, encode_and_publish(lcm_->lcm, lcm_->buffer, kCanChannel,
                                                            lcm_->frame))) {
    ++counters_.frames_published;
  }
}

bool LcmPublisher::publish_result(std::string_view channel, PublishStatus status) {
  if (status == PublishStatus::kOk) return true;
  ++counters_.publish_errors;
  if (!publish_error_reported_) {
    publish_error_reported_ = true;
    std::fprintf(stderr,
                 "hil-monitor: publishing %.*s on '%s' failed (%s); further failures are "
                 "only counted (HIL_STATS monitor_publish_errors)\n",
                 static_cast<int>(channel.size()), channel.data(), config_.url.c_str(),
                 status == PublishStatus::kEncodeError ? "encode error" : std::strerror(errno));
  }
  return false;
}

int LcmPublisher::handle_commands(int timeout_ms) {
  if (lcm_->commands == nullptr) {
    std::this_thread::sleep_for(std::chrono::milliseconds(timeout_ms));
    return 0;
  }
  const std::uint64_t before = counters_.commands_received - counters_.commands_rejected;
  int wait_ms = timeout_ms;
  while (lcm_->commands->handleTimeout(wait_ms) > 0) wait_ms = 0;  // then drain what is queued
  return static_cast<int>(counters_.commands_received - counters_.commands_rejected - before);
}

void LcmPublisher::dispatch_command(const void* data, std::size_t size) {
  ++counters_.commands_received;
  const CommandCheck check = gate_.check(data, size, realtime_now_ns());
  if (!check.command) {
    reject_command(check.verdict, check.sequence, check.error);
    return;
  }
  if (on_command_ && !on_command_(*check.command)) {
    reject_command(CommandVerdict::kQueueFull, check.sequence,
                   std::string(rt::to_string(check.command->type)) +
                       " dropped: the loop's command queue is full");
  }
}

// Printed once per cause: a flood of foreign or forged datagrams must not flood the
// journal; HIL_STATS keeps the counts.
void LcmPublisher::reject_command(CommandVerdict why, std::optional<std::int64_t> sequence,
                                  const std::string& error) {
  ++counters_.commands_rejected;
  ++rejection_counter(counters_.commands_rejected_by, why);
  const std::uint32_t bit = 1U << static_cast<unsigned>(why);
  if ((rejection_causes_reported_ & bit) != 0) return;
  rejection_causes_reported_ |= bit;
  const std::string which =
      sequence ? " (sequence " + std::to_string(*sequence) + ")" : std::string();
  std::fprintf(stderr,
               "hil-monitor: rejected HIL_COMMAND%s: %s; further ones of this kind are only "
               "counted (HIL_STATS monitor_commands_rejected_*)\n",
               which.c_str(), error.c_str());
}

}  // namespace hil::monitor
