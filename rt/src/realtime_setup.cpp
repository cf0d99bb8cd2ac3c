#include "hil/rt/realtime_setup.hpp"

#include <malloc.h>
#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>
#include <sys/resource.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <memory>

namespace hil::rt {
namespace {

std::string failure(const char* what, int error) {
  return std::string(what) + ": " + std::strerror(error);
}

// Touches a stack area so that its pages are mapped (and locked) before the loop runs.
__attribute__((noinline)) void prefault_stack(std::size_t bytes) {
  constexpr std::size_t kChunk = 16 * 1024;
  unsigned char area[kChunk];
  std::memset(area, 0, sizeof(area));
  asm volatile("" : : "r"(area) : "memory");  // keep the writes
  if (bytes > kChunk) prefault_stack(bytes - kChunk);
}

// Maps heap pages now and keeps glibc from returning them (and from using mmap for
// big blocks), so later allocations in start-up code do not page-fault in the loop.
void prefault_heap(std::size_t bytes) {
  mallopt(M_TRIM_THRESHOLD, -1);
  mallopt(M_MMAP_MAX, 0);
  if (bytes == 0) return;
  const std::unique_ptr<unsigned char[]> block(new unsigned char[bytes]);
  const long page = sysconf(_SC_PAGESIZE);
  for (std::size_t i = 0; i < bytes; i += static_cast<std::size_t>(page)) {
    static_cast<volatile unsigned char*>(block.get())[i] = 0;
  }
}

}  // namespace

RealtimeReport apply_realtime(const RealtimeOptions& options) {
  RealtimeReport report;
  if (options.rttime_limit_us > 0) {
    rlimit limit{};
    if (getrlimit(RLIMIT_RTTIME, &limit) == 0) {
      const auto soft = static_cast<rlim_t>(options.rttime_limit_us);
      if (limit.rlim_cur == RLIM_INFINITY || limit.rlim_cur > soft) {
        limit.rlim_cur = soft;
        if (limit.rlim_max != RLIM_INFINITY && limit.rlim_max < soft)
          limit.rlim_cur = limit.rlim_max;
        setrlimit(RLIMIT_RTTIME, &limit);  // best effort: a lower limit set by the user stays
      }
    }
  }
  if (options.lock_memory) {
    if (mlockall(MCL_CURRENT | MCL_FUTURE) == 0) {
      report.memory_locked = true;
    } else {
      report.failures.push_back(failure("mlockall(MCL_CURRENT|MCL_FUTURE)", errno));
    }
  }
  prefault_heap(options.heap_prefault_bytes);
  prefault_stack(options.stack_prefault_bytes);
  if (options.cpu >= 0) {
    cpu_set_t set;
    CPU_ZERO(&set);
    CPU_SET(static_cast<std::size_t>(options.cpu), &set);
    const int error = pthread_setaffinity_np(pthread_self(), sizeof(set), &set);
    if (error == 0) {
      report.affinity_set = true;
    } else {
      report.failures.push_back(failure("pthread_setaffinity_np", error));
    }
  }
  if (options.priority > 0) {
    sched_param param{};
    param.sched_priority = options.priority;
    const int error = pthread_setschedparam(pthread_self(), SCHED_FIFO, &param);
    if (error == 0) {
      report.fifo = true;
    } else {
      report.failures.push_back(
          failure(("SCHED_FIFO priority " + std::to_string(options.priority)).c_str(), error));
    }
  }
  return report;
}

}  // namespace hil::rt
