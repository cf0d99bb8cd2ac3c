#pragma once
// One CSV row per logged tick: time, driver inputs, body states, sensor outputs and per-wheel
// slips, loads and forces. SI units; the unit is in each column's name.
#include <cstdio>
#include <string>

#include "hil/model/vehicle_model.hpp"

namespace hil::offline {

class CsvLog {
 public:
  // Opens path ("-" for stdout); throws std::runtime_error if it cannot.
  explicit CsvLog(const std::string& path);
  ~CsvLog();
  CsvLog(const CsvLog&) = delete;
  CsvLog& operator=(const CsvLog&) = delete;

  void write(const model::VehicleInputs& inputs, const model::VehicleOutputs& outputs);
  // Flushes and reports write errors (disk full) as std::runtime_error.
  void close();

 private:
  std::FILE* file_ = nullptr;
  bool owned_ = false;
  std::string path_;
};

}  // namespace hil::offline
