// Triple buffer and SPSC queue: single-thread semantics, then two threads.
#include <gtest/gtest.h>

#include <thread>

#include "hil/rt/handoff.hpp"

namespace hil::rt {
namespace {

TEST(TripleBuffer, ReaderGetsNewestPublishedValue) {
  TripleBuffer<int> buffer;
  EXPECT_FALSE(buffer.update());
  buffer.write_slot() = 1;
  buffer.publish();
  buffer.write_slot() = 2;
  buffer.publish();
  ASSERT_TRUE(buffer.update());
  EXPECT_EQ(buffer.read(), 2);
  EXPECT_FALSE(buffer.update());
  EXPECT_EQ(buffer.read(), 2);
  buffer.write_slot() = 3;
  buffer.publish();
  ASSERT_TRUE(buffer.update());
  EXPECT_EQ(buffer.read(), 3);
}

// A value the writer fills field by field: a torn read would show mixed fields.
struct Pair {
  std::uint64_t a = 0;
  std::uint64_t b = 0;
};

TEST(TripleBuffer, ConcurrentReaderNeverSeesTornOrOlderValue) {
  TripleBuffer<Pair> buffer;
  constexpr std::uint64_t kCount = 200'000;
  std::thread writer([&] {
    for (std::uint64_t i = 1; i <= kCount; ++i) {
      Pair& slot = buffer.write_slot();
      slot.a = i;
      slot.b = ~i;
      buffer.publish();
    }
  });
  std::uint64_t last = 0;
  while (last < kCount) {
    if (!buffer.update()) continue;
    const Pair& value = buffer.read();
    ASSERT_EQ(value.b, ~value.a);
    ASSERT_GT(value.a, last);
    last = value.a;
  }
  writer.join();
}

TEST(SpscQueue, FifoAndFullAndEmpty) {
  SpscQueue<int, 4> queue;
  int out = 0;
  EXPECT_FALSE(queue.pop(out));
  for (int i = 0; i < 4; ++i) EXPECT_TRUE(queue.push(i));
  EXPECT_FALSE(queue.push(99));
  for (int i = 0; i < 4; ++i) {
    ASSERT_TRUE(queue.pop(out));
    EXPECT_EQ(out, i);
  }
  EXPECT_FALSE(queue.pop(out));
}

TEST(SpscQueue, ConcurrentTransferKeepsOrderAndLosesNothing) {
  SpscQueue<std::uint64_t, 64> queue;
  constexpr std::uint64_t kCount = 200'000;
  std::thread producer([&] {
    for (std::uint64_t i = 0; i < kCount; ++i) {
      while (!queue.push(i)) std::this_thread::yield();
    }
  });
  std::uint64_t expected = 0;
  std::uint64_t value = 0;
  while (expected < kCount) {
    if (queue.pop(value)) {
      ASSERT_EQ(value, expected);
      ++expected;
    }
  }
  producer.join();
}

TEST(FrameRing, DropsAndCountsWhenFull) {
  auto handoff = std::make_unique<Handoff>();
  FrameRecord record;
  for (int i = 0; i < 4096 + 10; ++i) handoff->frames.push(record);
  EXPECT_EQ(handoff->frames.dropped(), 10U);
  int popped = 0;
  while (handoff->frames.pop(record)) ++popped;
  EXPECT_EQ(popped, 4096);
}

}  // namespace
}  // namespace hil::rt
