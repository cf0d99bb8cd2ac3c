// Error frames built by hand from the bit layout documented in linux/can/error.h.
#include <gtest/gtest.h>

#include <array>

#include "error_frame.hpp"

namespace hil::can {
namespace {

constexpr std::uint32_t kErrFlag = 0x20000000U;  // CAN_ERR_FLAG

std::optional<BusState> count(std::uint32_t classes, std::array<std::uint8_t, 8> data,
                              BusCounters& counters) {
  return count_error_frame(kErrFlag | classes, std::span<const std::uint8_t, 8>(data), counters);
}

TEST(ErrorFrame, BusOffIsCountedAndReported) {
  BusCounters c;
  EXPECT_EQ(count(0x40, {}, c), BusState::kBusOff);
  EXPECT_EQ(c.err_bus_off, 1u);
  EXPECT_EQ(c.rx_error_frames, 1u);
  EXPECT_EQ(c.err_controller + c.err_protocol + c.err_other, 0u);
}

TEST(ErrorFrame, ControllerPassiveAndWarningFromDataByte1) {
  BusCounters c;
  // controller problem (0x04); data[1]: 0x20 TX passive
  EXPECT_EQ(count(0x04, {0, 0x20, 0, 0, 0, 0, 0, 0}, c), BusState::kErrorPassive);
  // 0x04 RX warning: counted, no state change reported
  EXPECT_EQ(count(0x04, {0, 0x04, 0, 0, 0, 0, 0, 0}, c), std::nullopt);
  // 0x40 back to error active
  EXPECT_EQ(count(0x04, {0, 0x40, 0, 0, 0, 0, 0, 0}, c), BusState::kUp);
  EXPECT_EQ(c.err_controller, 3u);
  EXPECT_EQ(c.err_passive, 1u);
  EXPECT_EQ(c.err_warning, 1u);
}

TEST(ErrorFrame, OtherClassesEachCounted) {
  BusCounters c;
  EXPECT_EQ(count(0x02, {}, c), std::nullopt);         // lost arbitration
  EXPECT_EQ(count(0x08, {}, c), std::nullopt);         // protocol violation
  EXPECT_EQ(count(0x100, {}, c), BusState::kUp);       // controller restarted
  EXPECT_EQ(count(0x20 | 0x80, {}, c), std::nullopt);  // no ACK + bus error: one frame, other
  EXPECT_EQ(c.err_lost_arbitration, 1u);
  EXPECT_EQ(c.err_protocol, 1u);
  EXPECT_EQ(c.err_restarted, 1u);
  EXPECT_EQ(c.err_other, 1u);
  EXPECT_EQ(c.rx_error_frames, 4u);
}

TEST(ErrorFrame, OneFrameWithSeveralClassesCountsEach) {
  BusCounters c;
  EXPECT_EQ(count(0x08 | 0x40, {}, c), BusState::kBusOff);
  EXPECT_EQ(c.err_protocol, 1u);
  EXPECT_EQ(c.err_bus_off, 1u);
  EXPECT_EQ(c.rx_error_frames, 1u);
}

}  // namespace
}  // namespace hil::can
