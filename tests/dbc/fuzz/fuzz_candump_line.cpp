// libFuzzer target: one line of a candump log, as hil-dbc decode reads it. A line
// either parses into a frame CAN allows (identifier in range for its format, a
// classic or FD length, no FD remote frame) that survives printing as cansend's
// id#data and parsing again, or fails with a message; only blank and comment lines
// give neither.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include "candump_line.hpp"

namespace {

bool allowed_length(const hil::can::Frame& f) {
  if (!f.fd) return f.len <= hil::can::kMaxClassicPayload;
  return f.len <= 8 || f.len == 12 || f.len == 16 || f.len == 20 || f.len == 24 ||
         f.len == 32 || f.len == 48 || f.len == 64;
}

bool blank_or_comment(std::string_view line) {
  const std::size_t first = line.find_first_not_of(" \t\n\v\f\r");
  return first == std::string_view::npos || line[first] == '#';
}

std::string as_cansend(const hil::can::Frame& f) {
  char text[8 + 3 + 2 * hil::can::kMaxFdPayload + 1];
  int n = std::snprintf(text, sizeof(text), f.extended ? "%08X#" : "%03X#", f.id);
  if (f.fd) n += std::snprintf(text + n, sizeof(text) - static_cast<std::size_t>(n), "#%d", f.brs ? 1 : 0);
  for (std::size_t i = 0; i < f.len; ++i) {
    n += std::snprintf(text + n, sizeof(text) - static_cast<std::size_t>(n), "%02X", f.data[i]);
  }
  return std::string(text, static_cast<std::size_t>(n));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view line(reinterpret_cast<const char*>(data), size);
  std::string error;
  const auto parsed = hil::dbc_tool::parse_candump_line(line, error);
  if (!parsed) {
    if (error.empty() != blank_or_comment(line)) std::abort();
    return 0;
  }
  const hil::can::Frame& f = parsed->frame;
  if (!error.empty()) std::abort();
  if (f.id > (f.extended ? hil::can::kMaxExtendedId : hil::can::kMaxStandardId)) std::abort();
  if (!allowed_length(f) || (f.rtr && f.fd) || (f.brs && !f.fd)) std::abort();
  if (f.rtr) return 0;  // id#R carries no payload to compare
  const auto again = hil::dbc_tool::parse_candump_line(as_cansend(f), error);
  if (!again || again->frame.id != f.id || again->frame.extended != f.extended ||
      again->frame.fd != f.fd || again->frame.brs != f.brs || again->frame.len != f.len) {
    std::abort();
  }
  for (std::size_t i = 0; i < f.len; ++i) {
    if (again->frame.data[i] != f.data[i]) std::abort();
  }
  return 0;
}
