#include "candump_line.hpp"

#include <cctype>
#include <charconv>
#include <vector>

namespace hil::dbc_tool {
namespace {

std::vector<std::string_view> split_blanks(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i])) != 0) ++i;
    const std::size_t begin = i;
    while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i])) == 0) ++i;
    if (i > begin) out.push_back(line.substr(begin, i - begin));
  }
  return out;
}

bool is_hex(std::string_view s) {
  if (s.empty()) return false;
  for (const char c : s) {
    if (std::isxdigit(static_cast<unsigned char>(c)) == 0) return false;
  }
  return true;
}

int hex_value(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  return (std::tolower(static_cast<unsigned char>(c)) - 'a') + 10;
}

bool parse_id(std::string_view text, can::Frame& frame, std::string& error) {
  if (!is_hex(text) || (text.size() != 3 && text.size() != 8)) {
    error = "expected a CAN id of 3 or 8 hex digits, found '" + std::string(text) + "'";
    return false;
  }
  std::uint32_t id = 0;
  std::from_chars(text.data(), text.data() + text.size(), id, 16);
  frame.extended = text.size() == 8;
  if (frame.extended ? id > can::kMaxExtendedId : id > can::kMaxStandardId) {
    error = "CAN id '" + std::string(text) + "' out of range";
    return false;
  }
  frame.id = id;
  return true;
}

bool valid_fd_length(std::size_t n) {
  return n <= 8 || n == 12 || n == 16 || n == 20 || n == 24 || n == 32 || n == 48 || n == 64;
}

// id#data, id##<flags>data, id#R[len].
bool parse_compact(std::string_view text, can::Frame& frame, std::string& error) {
  const std::size_t hash = text.find('#');
  if (!parse_id(text.substr(0, hash), frame, error)) return false;
  std::string_view data = text.substr(hash + 1);
  if (!data.empty() && (data[0] == 'R' || data[0] == 'r')) {
    frame.rtr = true;
    return true;
  }
  if (!data.empty() && data[0] == '#') {
    if (data.size() < 2 || !is_hex(data.substr(1, 1))) {
      error = "expected a flags digit after '##'";
      return false;
    }
    frame.fd = true;
    frame.brs = (hex_value(data[1]) & 1) != 0;
    data.remove_prefix(2);
  }
  std::string digits;
  for (const char c : data) {
    if (c != '.') digits.push_back(c);  // cansend allows '.' between bytes
  }
  const std::size_t max = frame.fd ? can::kMaxFdPayload : can::kMaxClassicPayload;
  if ((!digits.empty() && !is_hex(digits)) || digits.size() % 2 != 0 || digits.size() / 2 > max ||
      (frame.fd && !valid_fd_length(digits.size() / 2))) {
    error = "expected payload hex bytes, found '" + std::string(data) + "'";
    return false;
  }
  frame.len = static_cast<std::uint8_t>(digits.size() / 2);
  for (std::size_t i = 0; i < frame.len; ++i) {
    frame.data[i] =
        static_cast<std::uint8_t>(hex_value(digits[2 * i]) * 16 + hex_value(digits[2 * i + 1]));
  }
  return true;
}

}  // namespace

std::optional<LogFrame> parse_candump_line(std::string_view line, std::string& error) {
  error.clear();
  auto tokens = split_blanks(line);
  if (tokens.empty() || tokens[0].starts_with('#')) return std::nullopt;
  LogFrame out;
  std::size_t t = 0;
  if (tokens[t].starts_with('(') && tokens[t].ends_with(')')) {
    out.timestamp = std::string(tokens[t].substr(1, tokens[t].size() - 2));
    ++t;
  }
  // Compact form, with or without an interface before it.
  for (std::size_t k = t; k < tokens.size() && k < t + 2; ++k) {
    if (tokens[k].find('#') != std::string_view::npos) {
      if (k == t + 1) out.interface = std::string(tokens[t]);
      if (!parse_compact(tokens[k], out.frame, error)) return std::nullopt;
      return out;
    }
  }
  // Screen form: interface, id, [len], bytes.
  if (tokens.size() < t + 3) {
    error = "expected a candump line (-L or screen format)";
    return std::nullopt;
  }
  out.interface = std::string(tokens[t]);
  if (!parse_id(tokens[t + 1], out.frame, error)) return std::nullopt;
  const std::string_view len_token = tokens[t + 2];
  std::size_t len = 0;
  const bool bracketed =
      len_token.size() >= 3 && len_token.front() == '[' && len_token.back() == ']';
  const std::string_view len_digits = bracketed ? len_token.substr(1, len_token.size() - 2) : "";
  if (!bracketed ||
      std::from_chars(len_digits.data(), len_digits.data() + len_digits.size(), len).ptr !=
          len_digits.data() + len_digits.size() ||
      len > can::kMaxFdPayload || !valid_fd_length(len)) {
    error = "expected a length in brackets like [8], found '" + std::string(len_token) + "'";
    return std::nullopt;
  }
  // candump prints FD lengths with two digits ([08], [12]).
  out.frame.fd = len > 8 || len_digits.size() == 2;
  if (tokens.size() > t + 3 && tokens[t + 3] == "remote") {
    if (out.frame.fd) {
      error = "a remote frame with a CAN FD length '" + std::string(len_token) +
              "': CAN FD has no remote frames";
      return std::nullopt;
    }
    out.frame.rtr = true;
    out.frame.len = static_cast<std::uint8_t>(len);
    return out;
  }
  if (tokens.size() < t + 3 + len) {
    error = "expected " + std::to_string(len) + " data bytes";
    return std::nullopt;
  }
  for (std::size_t i = 0; i < len; ++i) {
    const std::string_view b = tokens[t + 3 + i];
    if (b.size() != 2 || !is_hex(b)) {
      error = "expected a hex byte, found '" + std::string(b) + "'";
      return std::nullopt;
    }
    out.frame.data[i] = static_cast<std::uint8_t>(hex_value(b[0]) * 16 + hex_value(b[1]));
  }
  out.frame.len = static_cast<std::uint8_t>(len);
  return out;
}

}  // namespace hil::dbc_tool
