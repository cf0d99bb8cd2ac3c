#pragma once
// The seam between hil-sim's monitor thread and whatever watches the simulator.
// The monitor thread calls, in a loop: on_snapshot() with each new snapshot,
// on_frame() with each mirrored frame (when frames_wanted()), then poll(), which
// waits up to timeout_ms for operator commands and queues them for the loop.
#include <memory>
#include <string>

#include "hil/monitor/command_gate.hpp"
#include "hil/monitor/monitor_counters.hpp"
#include "hil/rt/handoff.hpp"

namespace hil::sim {

struct MonitorOptions {
  bool enabled = true;  // false: no publisher, the monitor thread only paces itself
  std::string lcm_url;  // empty: the publisher's default
  bool publish_can = false;
  double loop_period_s = 1e-3;
  std::string command_url;  // empty: lcm_url
  monitor::CommandPolicy commands;
};

class MonitorSink {
 public:
  virtual ~MonitorSink() = default;
  virtual bool frames_wanted() const = 0;
  virtual void on_snapshot(const rt::Snapshot& snapshot) = 0;
  virtual void on_frame(const rt::FrameRecord& record, std::uint64_t tick) = 0;
  virtual void poll(int timeout_ms, rt::CommandQueue& commands) = 0;
  virtual void on_stop(const rt::Snapshot& final_snapshot) = 0;
  // The monitor's own counts (commands received and rejected by cause); null: none kept.
  virtual const monitor::MonitorCounters* counters() const = 0;
};

// The LCM publisher (hil_monitor), unless disabled. Without LCM (no route, bad URL)
// it reports once and only paces the monitor thread; the loop runs on regardless.
std::unique_ptr<MonitorSink> make_monitor_sink(const MonitorOptions& options);

}  // namespace hil::sim
