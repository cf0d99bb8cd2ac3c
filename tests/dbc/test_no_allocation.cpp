// decode, encode and the E2E checks run on the real-time thread: they must not
// allocate. The global operator new is replaced to count calls while armed.
#include <atomic>
#include <cstdlib>
#include <new>

#include "hil/dbc/e2e.hpp"
#include "test_support.hpp"

namespace {
std::atomic<bool> g_armed{false};
std::atomic<std::size_t> g_allocations{0};
}  // namespace

// Every non-aligned form is replaced, so that no memory from one allocator
// reaches the other (the library may use the nothrow forms). noinline: GCC would
// otherwise see malloc and free meet at an inlined new/delete pair and warn.
namespace {
void* counted_allocation(std::size_t size) noexcept {
  if (g_armed.load(std::memory_order_relaxed)) g_allocations.fetch_add(1);
  return std::malloc(size == 0 ? 1 : size);
}
void* counted_allocation_or_throw(std::size_t size) {
  if (void* p = counted_allocation(size)) return p;
  throw std::bad_alloc();
}
}  // namespace

[[gnu::noinline]] void* operator new(std::size_t size) { return counted_allocation_or_throw(size); }
[[gnu::noinline]] void* operator new[](std::size_t size) {
  return counted_allocation_or_throw(size);
}
[[gnu::noinline]] void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  return counted_allocation(size);
}
[[gnu::noinline]] void* operator new[](std::size_t size, const std::nothrow_t&) noexcept {
  return counted_allocation(size);
}
[[gnu::noinline]] void operator delete(void* p) noexcept { std::free(p); }
[[gnu::noinline]] void operator delete[](void* p) noexcept { std::free(p); }
[[gnu::noinline]] void operator delete(void* p, std::size_t) noexcept { std::free(p); }
[[gnu::noinline]] void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
[[gnu::noinline]] void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
[[gnu::noinline]] void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }

namespace hil::dbc::test {
namespace {

TEST(NoAllocation, DecodeEncodeAndE2eOfEveryMessage) {
  std::vector<const Database*> databases = {&default_interface(), &codec_cases()};
  for (const Database* db : databases) {
    for (const Message& m : db->messages) {
      const MessageCodec codec(m);
      std::vector<double> phys(codec.signal_count(), 1.0);
      std::vector<std::uint8_t> valid(codec.signal_count());
      std::vector<std::uint8_t> data(m.length, 0x5A);
      g_allocations = 0;
      g_armed = true;
      for (int i = 0; i < 100; ++i) {
        codec.encode(phys, data);
        codec.decode(data, phys, valid);
        codec.decode(std::span(data).first(data.size() / 2), phys, valid);  // short frame
        (void)codec.decode_raw(data, 0);
        codec.encode_raw(1, 0, data);
      }
      g_armed = false;
      EXPECT_EQ(g_allocations.load(), 0u) << m.name;
    }
  }
  const Message& torque = message(default_interface(), "ECU_TorqueCmd");
  const MessageCodec codec(torque);
  E2eConfig config;
  config.counter_signal = "TorqueCmd_Counter";
  config.checksum_signal = "TorqueCmd_CRC";
  config.algorithm = ChecksumAlgorithm::kAutosarProfile2;
  config.data_id_list.assign(16, 7);
  E2eTransmitter tx(codec, config);
  E2eReceiver rx(codec, config);
  std::vector<std::uint8_t> data(8);
  g_allocations = 0;
  g_armed = true;
  for (int i = 0; i < 100; ++i) {
    tx.protect(data);
    (void)rx.check(data);
  }
  g_armed = false;
  EXPECT_EQ(g_allocations.load(), 0u);
  // The counter really counts: the detector is armed around real work.
  std::vector<int>* probe = nullptr;
  g_armed = true;
  probe = new std::vector<int>(3);
  g_armed = false;
  EXPECT_EQ(g_allocations.load(), 2u);  // the vector object and its buffer
  delete probe;
}

}  // namespace
}  // namespace hil::dbc::test
