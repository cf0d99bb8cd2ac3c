#include "monitor.hpp"

#include <thread>

#include "hil/monitor/lcm_publisher.hpp"

namespace hil::sim {
namespace {

monitor::PublisherConfig publisher_config(const MonitorOptions& options) {
  monitor::PublisherConfig config;
  if (!options.lcm_url.empty()) config.url = options.lcm_url;
  config.loop_period_s = options.loop_period_s;
  config.publish_can = options.publish_can;
  config.command_url = options.command_url;
  config.commands = options.commands;
  return config;
}

// HIL_STATE/HIL_STATS/HIL_CAN out, HIL_COMMAND in (hil_monitor, see docs/lcm.md).
// LCM trouble is reported by the publisher and never stops the simulator.
class LcmSink final : public MonitorSink {
 public:
  explicit LcmSink(const MonitorOptions& options)
      : publisher_(publisher_config(options), [this](const rt::Command& command) {
          return queue_ != nullptr && queue_->push(command);
        }) {}
  bool frames_wanted() const override {
    return publisher_.config().publish_can && publisher_.lcm_available();
  }
  void on_snapshot(const rt::Snapshot& snapshot) override { publisher_.publish(snapshot); }
  void on_frame(const rt::FrameRecord& record, std::uint64_t tick) override {
    publisher_.publish_frame(record, tick);
  }
  void poll(int timeout_ms, rt::CommandQueue& commands) override {
    queue_ = &commands;  // the callback runs inside handle_commands()
    publisher_.handle_commands(timeout_ms);
  }
  void on_stop(const rt::Snapshot& final_snapshot) override {
    publisher_.publish_stats(final_snapshot);
  }
  const monitor::MonitorCounters* counters() const override { return &publisher_.counters(); }

 private:
  rt::CommandQueue* queue_ = nullptr;
  monitor::LcmPublisher publisher_;
};

// --no-lcm: nothing to publish, nothing to receive; keeps the monitor thread's pace.
class PacingSink final : public MonitorSink {
 public:
  bool frames_wanted() const override { return false; }
  void on_snapshot(const rt::Snapshot&) override {}
  void on_frame(const rt::FrameRecord&, std::uint64_t) override {}
  void poll(int timeout_ms, rt::CommandQueue&) override {
    std::this_thread::sleep_for(std::chrono::milliseconds(timeout_ms));
  }
  void on_stop(const rt::Snapshot&) override {}
  const monitor::MonitorCounters* counters() const override { return nullptr; }
};

}  // namespace

std::unique_ptr<MonitorSink> make_monitor_sink(const MonitorOptions& options) {
  if (!options.enabled) return std::make_unique<PacingSink>();
  return std::make_unique<LcmSink>(options);
}

}  // namespace hil::sim
