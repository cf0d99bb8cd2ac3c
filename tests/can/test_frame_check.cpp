#include <gtest/gtest.h>

#include "hil/can/frame_check.hpp"

namespace hil::can {
namespace {

TEST(FrameCheck, FdLengthsAreThoseOfTheIso11898DlcTable) {
  // DLC 0..8 -> 0..8 bytes, DLC 9..15 -> 12, 16, 20, 24, 32, 48, 64 bytes.
  const std::size_t valid[] = {0, 1, 2, 3, 4, 5, 6, 7, 8, 12, 16, 20, 24, 32, 48, 64};
  std::size_t next = 0;
  for (std::size_t len = 0; len <= 70; ++len) {
    const bool expected = next < std::size(valid) && valid[next] == len;
    if (expected) ++next;
    EXPECT_EQ(is_fd_length(len), expected) << len;
  }
}

Frame classic(std::uint32_t id, std::uint8_t len) {
  Frame f;
  f.id = id;
  f.len = len;
  return f;
}

TEST(FrameCheck, ClassicFramesNeedElevenBitIdAndAtMostEightBytes) {
  EXPECT_TRUE(is_sendable(classic(0x7FF, 8), false));
  EXPECT_FALSE(is_sendable(classic(0x800, 8), false));
  EXPECT_FALSE(is_sendable(classic(0x100, 9), false));
  Frame ext = classic(0x1FFFFFFF, 0);
  ext.extended = true;
  EXPECT_TRUE(is_sendable(ext, false));
  ext.id = 0x20000000;
  EXPECT_FALSE(is_sendable(ext, false));
}

TEST(FrameCheck, FdFramesOnlyOnFdBusesWithFdLengthsAndNoRtr) {
  Frame fd = classic(0x123, 64);
  fd.fd = true;
  EXPECT_TRUE(is_sendable(fd, true));
  EXPECT_FALSE(is_sendable(fd, false));
  fd.len = 13;
  EXPECT_FALSE(is_sendable(fd, true));
  fd.len = 12;
  fd.rtr = true;
  EXPECT_FALSE(is_sendable(fd, true));
  Frame brs_without_fd = classic(0x123, 8);
  brs_without_fd.brs = true;
  EXPECT_FALSE(is_sendable(brs_without_fd, true));
}

}  // namespace
}  // namespace hil::can
