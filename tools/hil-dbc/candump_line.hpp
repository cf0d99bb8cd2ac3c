#pragma once
// One line of a candump log, in the two formats candump writes:
//   -L (log file):   (1436509052.249713) vcan0 123#DEADBEEF   FD: 123##1DEADBEEF
//   default screen:  vcan0  123   [4]  DE AD BE EF          (optionally "(ts)" first)
// and the bare cansend form 123#DEADBEEF. Identifiers of 8 hex digits are extended.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "hil/can/frame.hpp"

namespace hil::dbc_tool {

struct LogFrame {
  std::string timestamp;  // as written, without parentheses; may be empty
  std::string interface;  // may be empty
  can::Frame frame;
};

// nullopt with error set if the line is not a frame; empty and comment lines give
// nullopt with an empty error.
std::optional<LogFrame> parse_candump_line(std::string_view line, std::string& error);

}  // namespace hil::dbc_tool
