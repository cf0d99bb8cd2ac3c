#pragma once
// A piecewise-linear function of time: the time-table of one driver channel.
#include <utility>
#include <vector>

namespace hil::model {

class TimeTable {
 public:
  TimeTable() = default;  // zero at all times
  // points: (t_s, value) with strictly increasing t_s; throws std::invalid_argument otherwise.
  explicit TimeTable(const std::vector<std::pair<double, double>>& points);
  // Linear between points, the first value before the first point, the last one after the
  // last point. No allocation.
  double at(double t_s) const;
  bool empty() const { return t_s_.empty(); }

 private:
  std::vector<double> t_s_;
  std::vector<double> value_;
};

}  // namespace hil::model
