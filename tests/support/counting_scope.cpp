#include "counting_scope.hpp"

#include <pthread.h>

#include <cstddef>
#include <cstdlib>
#include <new>

// The replacements pair operator new with free() on purpose: every form allocates
// with malloc (or posix_memalign), which GCC's check cannot see.
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"

namespace {
// Per thread, so that a test's helper threads (gtest, a monitor) do not count.
thread_local int t_armed = 0;
thread_local long t_allocations = 0;
thread_local long t_mutex_locks = 0;

void note_allocation() noexcept {
  if (t_armed > 0) ++t_allocations;
}

// malloc without counting, so that an operator new counts once.
void* uncounted_malloc(std::size_t size) noexcept;

void* allocate(std::size_t size, std::size_t alignment) noexcept {
  note_allocation();
  if (size == 0) size = 1;
  if (alignment <= alignof(std::max_align_t)) return uncounted_malloc(size);
  void* p = nullptr;
  return posix_memalign(&p, alignment, size) == 0 ? p : nullptr;
}

void* allocate_or_throw(std::size_t size, std::size_t alignment) {
  if (void* p = allocate(size, alignment)) return p;
  throw std::bad_alloc();
}
}  // namespace

namespace hil::test {

CountingScope::CountingScope() noexcept
    : allocations_at_start_(t_allocations), mutex_locks_at_start_(t_mutex_locks) {
  ++t_armed;
}
CountingScope::~CountingScope() { --t_armed; }
long CountingScope::allocations() const noexcept { return t_allocations - allocations_at_start_; }
long CountingScope::mutex_locks() const noexcept { return t_mutex_locks - mutex_locks_at_start_; }

}  // namespace hil::test

// noinline: GCC would otherwise see malloc and free meet at an inlined new/delete
// pair and warn.
[[gnu::noinline]] void* operator new(std::size_t size) { return allocate_or_throw(size, 0); }
[[gnu::noinline]] void* operator new[](std::size_t size) { return allocate_or_throw(size, 0); }
[[gnu::noinline]] void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  return allocate(size, 0);
}
[[gnu::noinline]] void* operator new[](std::size_t size, const std::nothrow_t&) noexcept {
  return allocate(size, 0);
}
[[gnu::noinline]] void* operator new(std::size_t size, std::align_val_t a) {
  return allocate_or_throw(size, static_cast<std::size_t>(a));
}
[[gnu::noinline]] void* operator new[](std::size_t size, std::align_val_t a) {
  return allocate_or_throw(size, static_cast<std::size_t>(a));
}
[[gnu::noinline]] void* operator new(std::size_t size, std::align_val_t a,
                                     const std::nothrow_t&) noexcept {
  return allocate(size, static_cast<std::size_t>(a));
}
[[gnu::noinline]] void* operator new[](std::size_t size, std::align_val_t a,
                                       const std::nothrow_t&) noexcept {
  return allocate(size, static_cast<std::size_t>(a));
}
[[gnu::noinline]] void operator delete(void* p) noexcept { std::free(p); }
[[gnu::noinline]] void operator delete[](void* p) noexcept { std::free(p); }
[[gnu::noinline]] void operator delete(void* p, std::size_t) noexcept { std::free(p); }
[[gnu::noinline]] void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
[[gnu::noinline]] void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
[[gnu::noinline]] void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }
[[gnu::noinline]] void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
[[gnu::noinline]] void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
[[gnu::noinline]] void operator delete(void* p, std::size_t, std::align_val_t) noexcept {
  std::free(p);
}
[[gnu::noinline]] void operator delete[](void* p, std::size_t, std::align_val_t) noexcept {
  std::free(p);
}
[[gnu::noinline]] void operator delete(void* p, std::align_val_t, const std::nothrow_t&) noexcept {
  std::free(p);
}
[[gnu::noinline]] void operator delete[](void* p, std::align_val_t,
                                         const std::nothrow_t&) noexcept {
  std::free(p);
}

#if defined(__SANITIZE_ADDRESS__)
// ASan owns malloc and the pthread interceptors: there only operator new is counted.
bool hil::test::libc_is_interposed() noexcept { return false; }
namespace {
void* uncounted_malloc(std::size_t size) noexcept { return std::malloc(size); }
}  // namespace
#else
bool hil::test::libc_is_interposed() noexcept { return true; }

extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
}
namespace {
void* uncounted_malloc(std::size_t size) noexcept { return __libc_malloc(size); }
}  // namespace

extern "C" {
void* malloc(std::size_t size) {
  note_allocation();
  return __libc_malloc(size);
}
void* calloc(std::size_t n, std::size_t size) {
  note_allocation();
  return __libc_calloc(n, size);
}
void* realloc(void* p, std::size_t size) {
  note_allocation();
  return __libc_realloc(p, size);
}
// glibc keeps the implementation under this older versioned name as well.
int hil_real_mutex_lock(pthread_mutex_t*);
int hil_real_mutex_trylock(pthread_mutex_t*);
__asm__(".symver hil_real_mutex_lock,__pthread_mutex_lock@GLIBC_2.2.5");
__asm__(".symver hil_real_mutex_trylock,__pthread_mutex_trylock@GLIBC_2.2.5");
int pthread_mutex_lock(pthread_mutex_t* mutex) {
  if (t_armed > 0) ++t_mutex_locks;
  return hil_real_mutex_lock(mutex);
}
int pthread_mutex_trylock(pthread_mutex_t* mutex) {
  if (t_armed > 0) ++t_mutex_locks;
  return hil_real_mutex_trylock(mutex);
}
}
#endif
