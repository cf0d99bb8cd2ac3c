#include "hil/model/manoeuvre_time_table.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace hil::model {

TimeTable::TimeTable(const std::vector<std::pair<double, double>>& points) {
  for (const auto& [t, v] : points) {
    if (!std::isfinite(t) || !std::isfinite(v)) {
      throw std::invalid_argument("TimeTable: non-finite point");
    }
    if (!t_s_.empty() && !(t > t_s_.back())) {
      throw std::invalid_argument("TimeTable: times must increase strictly");
    }
    t_s_.push_back(t);
    value_.push_back(v);
  }
}

double TimeTable::at(double t_s) const {
  if (t_s_.empty()) return 0.0;
  if (!(t_s > t_s_.front())) return value_.front();
  if (t_s >= t_s_.back()) return value_.back();
  const auto upper = std::upper_bound(t_s_.begin(), t_s_.end(), t_s);
  const auto i = static_cast<std::size_t>(upper - t_s_.begin());
  const double w = (t_s - t_s_[i - 1]) / (t_s_[i] - t_s_[i - 1]);
  return value_[i - 1] + w * (value_[i] - value_[i - 1]);
}

}  // namespace hil::model
