#pragma once
// The hil LCM types as tables of named columns, for CSV export and plots.
// Column names are the LCM field names; array elements get a suffix: _fl _fr
// _rl _rr for per-wheel arrays, _x _y _z for vectors, _roll _pitch _yaw for
// euler_rad, _0.._31 for input_age_ns. hil_stats_t's latency histogram is not a column (see
// latency_histogram()).
#include <cstdint>
#include <memory>
#include <ostream>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace hil::log {

class MessageColumns {
 public:
  virtual ~MessageColumns() = default;
  virtual std::string_view type_name() const = 0;
  virtual const std::vector<std::string>& names() const = 0;
  // Decodes one message; false if the bytes are not exactly one message of this type.
  virtual bool decode(std::span<const std::uint8_t> data) = 0;
  // Writes column `column` of the last decoded message (shortest round-trip text).
  virtual void write(std::ostream& out, std::size_t column) const = 0;
};

// The table for the type of an encoded message, told by its LCM fingerprint
// (the first 8 bytes), whatever the channel; nullptr if it is none of ours.
std::unique_ptr<MessageColumns> columns_for_message(std::span<const std::uint8_t> data);

}  // namespace hil::log
