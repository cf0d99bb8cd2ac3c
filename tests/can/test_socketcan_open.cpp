// SocketCanBus where no CAN interface exists: the host may lack AF_CAN entirely (these
// build machines) or have it (the test VM, a desk with vcan). Either way opening must
// give a clear SocketCanError or a reported outage, never a crash or a hang.
#include <gtest/gtest.h>
#include <linux/can.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <thread>

#include "hil/can/socketcan_bus.hpp"

namespace hil::can {
namespace {

bool kernel_has_af_can() {
  const int fd = ::socket(PF_CAN, SOCK_RAW, CAN_RAW);
  if (fd < 0) return false;
  ::close(fd);
  return true;
}

SocketCanOptions missing_interface() {
  SocketCanOptions options;
  options.interface = "hilmissing0";
  return options;
}

std::string open_error(const SocketCanOptions& options) {
  try {
    SocketCanBus bus(options);
  } catch (const SocketCanError& e) {
    return e.what();
  }
  return "";
}

TEST(SocketCanOpen, MissingInterfaceOrMissingSocketCanIsAClearError) {
  const std::string message = open_error(missing_interface());
  EXPECT_NE(message.find("hilmissing0"), std::string::npos) << message;
  if (kernel_has_af_can()) {
    EXPECT_NE(message.find("no such CAN interface"), std::string::npos) << message;
  } else {
    EXPECT_NE(message.find("no SocketCAN"), std::string::npos) << message;
  }
}

TEST(SocketCanOpen, BadOptionsAreRejectedBeforeAnySocket) {
  SocketCanOptions empty_name;
  empty_name.interface = "";
  EXPECT_NE(open_error(empty_name).find("interface name"), std::string::npos);
  SocketCanOptions long_name;
  long_name.interface = "a_name_longer_than_ifnamsiz";
  EXPECT_NE(open_error(long_name).find("interface name"), std::string::npos);
  SocketCanOptions bad_filter = missing_interface();
  bad_filter.receive_ids = {{0x800, false}};
  EXPECT_NE(open_error(bad_filter).find("0x800"), std::string::npos);
}

TEST(SocketCanOpen, WaitingForAMissingInterfaceIsAnOutageWithPacedReopens) {
  if (!kernel_has_af_can()) {
    // No AF_CAN will not fix itself: still an error even when asked to wait.
    SocketCanOptions options = missing_interface();
    options.wait_for_interface = true;
    EXPECT_NE(open_error(options).find("no SocketCAN"), std::string::npos);
    return;
  }
  SocketCanOptions options = missing_interface();
  options.wait_for_interface = true;
  options.reopen_backoff_min = std::chrono::milliseconds(20);
  options.reopen_backoff_max = std::chrono::milliseconds(20);
  SocketCanBus bus(options);
  EXPECT_EQ(bus.state(), BusState::kGone);
  Frame frame;
  frame.id = 0x10;
  EXPECT_EQ(bus.send(frame), SendResult::kDropped);
  std::array<Frame, 4> out;
  EXPECT_EQ(bus.receive(out), 0u);
  bus.poll();  // first attempt at once
  const std::uint64_t first = bus.counters().reopen_attempts;
  EXPECT_EQ(first, 1u);
  for (int i = 0; i < 100; ++i) bus.poll();  // back-to-back polls: paced, not 100 attempts
  EXPECT_LT(bus.counters().reopen_attempts, 50u);
  std::this_thread::sleep_for(std::chrono::milliseconds(30));
  bus.poll();
  EXPECT_GT(bus.counters().reopen_attempts, first);
  EXPECT_EQ(bus.state(), BusState::kGone);
  EXPECT_EQ(bus.counters().tx_dropped, 1u);
}

}  // namespace
}  // namespace hil::can
