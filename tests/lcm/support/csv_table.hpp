#pragma once
// A CSV file as written by hil-log csv, read back for checks.
#include <cstddef>
#include <string>
#include <vector>

namespace hil::test {

struct CsvTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::size_t column(const std::string& name) const;  // header.size() if absent
};

CsvTable read_csv(const std::string& path);

// Integers exactly (as int64), anything else as the double it denotes.
long double parse_cell(const std::string& cell);

}  // namespace hil::test
