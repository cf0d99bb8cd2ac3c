#pragma once
// Wait-free single-producer single-consumer triple buffer: the writer always has
// a slot to write, the reader always gets the newest complete value. Neither side
// ever waits for the other; values are copied in place, nothing is allocated.
#include <array>
#include <atomic>
#include <cstdint>

namespace hil::rt {

template <typename T>
class TripleBuffer {
 public:
  // Writer side (one thread).
  T& write_slot() { return slots_[back_]; }
  void publish() {
    back_ = static_cast<std::uint8_t>(
        middle_.exchange(static_cast<std::uint8_t>(back_ | kFresh), std::memory_order_acq_rel) &
        kIndexMask);
  }

  // Reader side (one thread). Returns true when a newer value was taken.
  bool update() {
    if ((middle_.load(std::memory_order_relaxed) & kFresh) == 0) return false;
    front_ =
        static_cast<std::uint8_t>(middle_.exchange(front_, std::memory_order_acq_rel) & kIndexMask);
    return true;
  }
  const T& read() const { return slots_[front_]; }

 private:
  static constexpr std::uint8_t kIndexMask = 0x3;
  static constexpr std::uint8_t kFresh = 0x4;
  std::array<T, 3> slots_{};
  alignas(64) std::atomic<std::uint8_t> middle_{1};
  alignas(64) std::uint8_t back_ = 0;   // writer's
  alignas(64) std::uint8_t front_ = 2;  // reader's
  static_assert(std::atomic<std::uint8_t>::is_always_lock_free);
};

}  // namespace hil::rt
