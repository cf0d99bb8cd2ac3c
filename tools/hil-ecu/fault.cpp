#include "fault.hpp"

#include <charconv>
#include <stdexcept>
#include <string>

#include "hil/can/frame.hpp"

namespace hil::ecu {

const char* to_string(FaultKind kind) {
  switch (kind) {
    case FaultKind::kWrongCrc:
      return "wrong-crc";
    case FaultKind::kStuckCounter:
      return "stuck-counter";
    case FaultKind::kSkipCounter:
      return "skip-counter";
    case FaultKind::kSilence:
      return "silence";
    case FaultKind::kWrongDlc:
      return "wrong-dlc";
    case FaultKind::kUnknownIdBurst:
      return "unknown-ids";
  }
  return "?";
}

namespace {

FaultKind parse_kind(std::string_view word) {
  for (std::size_t k = 0; k < kFaultKinds; ++k) {
    const auto kind = static_cast<FaultKind>(k);
    if (word == to_string(kind)) return kind;
  }
  throw std::invalid_argument("unknown fault '" + std::string(word) +
                              "': expected wrong-crc, stuck-counter, skip-counter, silence, "
                              "wrong-dlc or unknown-ids");
}

std::uint64_t parse_number(std::string_view key, std::string_view text, std::uint64_t max) {
  int base = 10;
  if (text.size() > 2 && text[0] == '0' && (text[1] == 'x' || text[1] == 'X')) {
    text.remove_prefix(2);
    base = 16;
  }
  std::uint64_t value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value, base);
  if (error != std::errc{} || end != text.data() + text.size() || text.empty() || value > max) {
    throw std::invalid_argument("fault option " + std::string(key) + "=" + std::string(text) +
                                ": expected a number from 0 to " + std::to_string(max));
  }
  return value;
}

}  // namespace

Fault parse_fault(std::string_view line) {
  Fault fault;
  bool have_kind = false;
  while (!line.empty()) {
    const auto start = line.find_first_not_of(" \t");
    if (start == std::string_view::npos) break;
    line.remove_prefix(start);
    const auto end = line.find_first_of(" \t");
    const std::string_view word = line.substr(0, end);
    line.remove_prefix(end == std::string_view::npos ? line.size() : end);
    if (!have_kind) {
      fault.kind = parse_kind(word);
      have_kind = true;
      continue;
    }
    const auto equals = word.find('=');
    if (equals == std::string_view::npos) {
      throw std::invalid_argument("fault option '" + std::string(word) + "': expected key=value");
    }
    const std::string_view key = word.substr(0, equals);
    const std::string_view value = word.substr(equals + 1);
    constexpr std::uint64_t kMaxCount = 1'000'000;
    if (key == "message") {
      if (value.empty()) throw std::invalid_argument("fault option message= needs a name");
      fault.message = std::string(value);
    } else if (key == "at") {
      fault.at_ms = static_cast<std::int64_t>(parse_number(key, value, 86'400'000));
    } else if (key == "frames") {
      fault.frames = static_cast<std::uint32_t>(parse_number(key, value, kMaxCount));
    } else if (key == "steps") {
      fault.steps = static_cast<std::uint32_t>(parse_number(key, value, 14));
    } else if (key == "ms") {
      fault.duration_ms = static_cast<std::int64_t>(parse_number(key, value, 3'600'000));
    } else if (key == "dlc") {
      fault.dlc = static_cast<std::uint8_t>(parse_number(key, value, can::kMaxClassicPayload));
    } else if (key == "count") {
      fault.count = static_cast<std::uint32_t>(parse_number(key, value, kMaxCount));
    } else if (key == "id") {
      fault.first_id = static_cast<std::uint32_t>(parse_number(key, value, can::kMaxStandardId));
    } else {
      throw std::invalid_argument("unknown fault option '" + std::string(key) +
                                  "': expected message, at, frames, steps, ms, dlc, count or id");
    }
  }
  if (!have_kind) throw std::invalid_argument("empty fault: expected a fault kind");
  if (fault.kind == FaultKind::kSkipCounter && fault.steps == 0) {
    throw std::invalid_argument("skip-counter steps=0 skips nothing: expected 1 to 14");
  }
  if (fault.kind == FaultKind::kUnknownIdBurst &&
      fault.first_id + fault.count - 1 > can::kMaxStandardId) {
    throw std::invalid_argument("unknown-ids: id + count - 1 exceeds the 11-bit range");
  }
  return fault;
}

}  // namespace hil::ecu
