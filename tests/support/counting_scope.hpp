#pragma once
// Proof that a real-time path allocates nothing and locks nothing: a test binary
// that links hil_test_counting has every form of the global operator new replaced
// and, in builds without AddressSanitizer (which owns them there), malloc, calloc,
// realloc and pthread_mutex_lock/trylock interposed. While a CountingScope lives,
// what its thread does through them is counted.
namespace hil::test {

class CountingScope {
 public:
  CountingScope() noexcept;
  ~CountingScope();
  CountingScope(const CountingScope&) = delete;
  CountingScope& operator=(const CountingScope&) = delete;

  long allocations() const noexcept;  // heap allocations by this thread since construction
  long mutex_locks() const noexcept;  // 0 always where libc is not interposed

 private:
  long allocations_at_start_;
  long mutex_locks_at_start_;
};

// Whether malloc and the mutex functions are counted too (false under ASan).
bool libc_is_interposed() noexcept;

}  // namespace hil::test
