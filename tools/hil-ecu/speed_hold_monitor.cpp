#include "speed_hold_monitor.hpp"

#include <algorithm>
#include <cmath>

namespace hil::ecu {

SpeedHoldMonitor::SpeedHoldMonitor(double target_mps, double tolerance_fraction, double settle_s)
    : target_mps_(target_mps), tolerance_fraction_(tolerance_fraction), settle_s_(settle_s) {}

void SpeedHoldMonitor::sample(double time_s, double speed_mps) noexcept {
  const double error = std::abs(speed_mps - target_mps_);
  if (!std::isfinite(error)) {
    hold_max_error_mps_ = INFINITY;  // a broken measurement never counts as held
    return;
  }
  if (!reached()) {
    if (error <= tolerance_fraction_ * target_mps_) reached_s_ = time_s;
    return;
  }
  if (time_s < reached_s_ + settle_s_) return;
  if (hold_samples_ == 0) hold_first_s_ = time_s;
  hold_last_s_ = time_s;
  hold_max_error_mps_ = std::max(hold_max_error_mps_, error);
  hold_speed_sum_ += speed_mps;
  ++hold_samples_;
}

double SpeedHoldMonitor::hold_seconds() const noexcept {
  return hold_samples_ == 0 ? 0.0 : hold_last_s_ - hold_first_s_;
}

double SpeedHoldMonitor::hold_mean_speed_mps() const noexcept {
  return hold_samples_ == 0 ? 0.0 : hold_speed_sum_ / static_cast<double>(hold_samples_);
}

bool SpeedHoldMonitor::held(double min_hold_s) const noexcept {
  return reached() && hold_seconds() >= min_hold_s &&
         hold_max_error_mps_ <= tolerance_fraction_ * target_mps_;
}

}  // namespace hil::ecu
