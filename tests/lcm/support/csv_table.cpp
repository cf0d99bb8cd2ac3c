#include "csv_table.hpp"

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace hil::test {
namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream stream(line);
  std::string cell;
  while (std::getline(stream, cell, ',')) cells.push_back(cell);
  return cells;
}

}  // namespace

std::size_t CsvTable::column(const std::string& name) const {
  return static_cast<std::size_t>(std::find(header.begin(), header.end(), name) - header.begin());
}

CsvTable read_csv(const std::string& path) {
  CsvTable table;
  std::ifstream in(path);
  std::string line;
  if (std::getline(in, line)) table.header = split(line);
  while (std::getline(in, line)) table.rows.push_back(split(line));
  return table;
}

long double parse_cell(const std::string& cell) {
  const bool integer = !cell.empty() && cell.find_first_not_of("-0123456789") == std::string::npos;
  if (integer) return static_cast<long double>(std::strtoll(cell.c_str(), nullptr, 10));
  return static_cast<long double>(std::strtod(cell.c_str(), nullptr));
}

}  // namespace hil::test
