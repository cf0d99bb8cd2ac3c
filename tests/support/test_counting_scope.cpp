// The instrument itself: allocations and mutex locks inside a scope register, those
// outside it and on other threads do not. Without this, a zero count proves nothing.
#include <gtest/gtest.h>
#include <pthread.h>

#include <atomic>
#include <cstdlib>
#include <memory>
#include <new>
#include <thread>
#include <vector>

#include "counting_scope.hpp"

namespace hil::test {
namespace {

// Kept out of reach of new/delete elision.
void* volatile g_sink = nullptr;

TEST(CountingScope, SeesEveryFormOfOperatorNew) {
  CountingScope counting;
  g_sink = ::operator new(16);
  ::operator delete(g_sink);
  g_sink = ::operator new[](16);
  ::operator delete[](g_sink);
  g_sink = ::operator new(16, std::nothrow);
  ::operator delete(g_sink);
  g_sink = ::operator new (64, std::align_val_t{64});
  ::operator delete (g_sink, std::align_val_t{64});
  g_sink = ::operator new[](64, std::align_val_t{64}, std::nothrow);
  ::operator delete[](g_sink, std::align_val_t{64});
  EXPECT_EQ(counting.allocations(), 5);
}

TEST(CountingScope, SeesContainersMallocAndMutexes) {
  CountingScope counting;
  std::vector<int> v(10);
  g_sink = std::malloc(8);
  std::free(g_sink);
  pthread_mutex_t m = PTHREAD_MUTEX_INITIALIZER;
  pthread_mutex_lock(&m);
  pthread_mutex_unlock(&m);
  EXPECT_EQ(counting.allocations(), libc_is_interposed() ? 2 : 1);
  EXPECT_EQ(counting.mutex_locks(), libc_is_interposed() ? 1 : 0);
}

TEST(CountingScope, CountsOnlyItsThreadAndItsLifetime) {
  g_sink = ::operator new(16);  // before the scope
  ::operator delete(g_sink);
  std::atomic<int> phase{0};
  std::thread other([&] {
    while (phase.load() == 0) std::this_thread::yield();
    auto p = std::make_unique<int>(1);  // while the main thread's scope is armed
    g_sink = p.get();
    phase = 2;
  });
  long seen = -1;
  {
    CountingScope counting;
    phase = 1;
    while (phase.load() != 2) std::this_thread::yield();
    seen = counting.allocations();
  }
  other.join();
  EXPECT_EQ(seen, 0);
}

}  // namespace
}  // namespace hil::test
