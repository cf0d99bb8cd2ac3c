#pragma once
// Puts the calling thread (and the process's memory) into real-time shape:
// SCHED_FIFO at a priority, mlockall(MCL_CURRENT | MCL_FUTURE), stack and heap
// prefaulted, optional CPU affinity, and a CPU-time safety net (RLIMIT_RTTIME)
// so a thread that stops sleeping at FIFO priority is killed instead of locking a core.
// Call it at start-up, before the loop, from the thread that will run the loop.
#include <string>
#include <vector>

namespace hil::rt {

struct RealtimeOptions {
  int priority = 80;        // SCHED_FIFO priority 1..99; 0: stay SCHED_OTHER
  int cpu = -1;             // pin to this CPU; -1: no affinity
  bool lock_memory = true;  // mlockall
  std::size_t stack_prefault_bytes = 256 * 1024;
  std::size_t heap_prefault_bytes = 8 * 1024 * 1024;
  // Soft RLIMIT_RTTIME: CPU time a FIFO thread may use without blocking (0: leave as is).
  long rttime_limit_us = 2'000'000;
};

struct RealtimeReport {
  bool fifo = false;  // SCHED_FIFO in effect
  bool memory_locked = false;
  bool affinity_set = false;
  std::vector<std::string> failures;  // one line each, with errno text
  bool complete() const { return failures.empty(); }
};

RealtimeReport apply_realtime(const RealtimeOptions& options);

}  // namespace hil::rt
