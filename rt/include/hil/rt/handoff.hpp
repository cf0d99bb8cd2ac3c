#pragma once
// Everything that crosses between the real-time loop and the non-real-time
// threads, all wait-free: the newest Snapshot (loop -> monitor), commands
// (monitor -> loop) and, optionally, a mirror of every frame for HIL_CAN.
//
//   Monitor side:  if (handoff.snapshots.update()) use(handoff.snapshots.read());
//                  handoff.commands.push(command);   // false: queue full, try later
//                  while (handoff.frames.pop(record)) publish(record);
#include <atomic>
#include <cstdint>

#include "hil/rt/command.hpp"
#include "hil/rt/frame_record.hpp"
#include "hil/rt/snapshot.hpp"
#include "hil/rt/spsc_queue.hpp"
#include "hil/rt/triple_buffer.hpp"

namespace hil::rt {

using SnapshotBuffer = TripleBuffer<Snapshot>;
using CommandQueue = SpscQueue<Command, 64>;

// Frames for the HIL_CAN mirror. Off until a consumer enables it; when the
// consumer falls behind, frames are dropped and counted, the loop never waits.
class FrameRing {
 public:
  void enable(bool on) { enabled_.store(on, std::memory_order_relaxed); }
  bool enabled() const { return enabled_.load(std::memory_order_relaxed); }
  void push(const FrameRecord& record) {  // loop side
    if (!queue_.push(record)) dropped_.fetch_add(1, std::memory_order_relaxed);
  }
  bool pop(FrameRecord& record) { return queue_.pop(record); }  // monitor side
  std::uint64_t dropped() const { return dropped_.load(std::memory_order_relaxed); }

 private:
  SpscQueue<FrameRecord, 4096> queue_;
  std::atomic<bool> enabled_{false};
  std::atomic<std::uint64_t> dropped_{0};
};

// Large (several hundred KB): allocate it once at start-up, e.g. std::make_unique<Handoff>().
struct Handoff {
  SnapshotBuffer snapshots;
  CommandQueue commands;
  FrameRing frames;
};

}  // namespace hil::rt
