#include "value_list.hpp"

#include <charconv>
#include <cmath>
#include <stdexcept>
#include <string_view>

namespace hil::tools {
namespace {

constexpr long kMaxCount = 100000;  // a sweep longer than this is a typo

double parse_number(std::string_view text, const std::string& item) {
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  double value = 0.0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || ec != std::errc() || end != text.data() + text.size() ||
      !std::isfinite(value)) {
    throw std::invalid_argument("'" + item + "': expected a number or start:stop:count");
  }
  return value;
}

void append_item(std::string_view item, std::vector<double>& out) {
  const std::string name(item);
  const std::size_t first = item.find(':');
  if (first == std::string_view::npos) {
    out.push_back(parse_number(item, name));
    return;
  }
  const std::size_t second = item.find(':', first + 1);
  if (second == std::string_view::npos || item.find(':', second + 1) != std::string_view::npos) {
    throw std::invalid_argument("'" + name + "': a sweep is start:stop:count");
  }
  const double start = parse_number(item.substr(0, first), name);
  const double stop = parse_number(item.substr(first + 1, second - first - 1), name);
  const double count = parse_number(item.substr(second + 1), name);
  if (count != std::floor(count) || count < 2 || count > kMaxCount) {
    throw std::invalid_argument("'" + name + "': count must be a whole number from 2 to " +
                                std::to_string(kMaxCount));
  }
  const long n = static_cast<long>(count);
  for (long i = 0; i < n; ++i) {
    out.push_back(start + (stop - start) * static_cast<double>(i) / static_cast<double>(n - 1));
  }
}

}  // namespace

std::vector<double> parse_value_list(const std::string& spec) {
  std::vector<double> values;
  std::string_view rest(spec);
  while (true) {
    const std::size_t comma = rest.find(',');
    append_item(rest.substr(0, comma), values);
    if (comma == std::string_view::npos) break;
    rest.remove_prefix(comma + 1);
  }
  if (values.size() > static_cast<std::size_t>(kMaxCount)) {
    throw std::invalid_argument("'" + spec + "': more than " + std::to_string(kMaxCount) +
                                " values");
  }
  return values;
}

}  // namespace hil::tools
