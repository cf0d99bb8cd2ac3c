#include "monitor.hpp"

#include <thread>

namespace hil::sim {
namespace {

// Without a publisher the monitor thread still paces itself and keeps the final
// statistics; commands can only come from a publisher.
class PacingSink final : public MonitorSink {
 public:
  bool frames_wanted() const override { return false; }
  void on_snapshot(const rt::Snapshot&) override {}
  void on_frame(const rt::FrameRecord&, std::uint64_t) override {}
  void poll(int timeout_ms, rt::CommandQueue&) override {
    std::this_thread::sleep_for(std::chrono::milliseconds(timeout_ms));
  }
  void on_stop(const rt::Snapshot&) override {}
};

}  // namespace

std::unique_ptr<MonitorSink> make_monitor_sink(const MonitorOptions&) {
  return std::make_unique<PacingSink>();
}

}  // namespace hil::sim
