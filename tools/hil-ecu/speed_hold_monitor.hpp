#pragma once
// Judges a speed hold the way a test engineer reads the trace: when the speed
// first entered the tolerance band, and the largest deviation after it had
// settled there (from `settle_s` after reaching it to the end of the run).
#include <cstdint>

namespace hil::ecu {

class SpeedHoldMonitor {
 public:
  SpeedHoldMonitor(double target_mps, double tolerance_fraction, double settle_s);
  void sample(double time_s, double speed_mps) noexcept;

  bool reached() const noexcept { return reached_s_ >= 0.0; }
  double reached_s() const noexcept { return reached_s_; }  // -1: never
  double hold_seconds() const noexcept;                     // length of the judged window
  double hold_max_error_mps() const noexcept { return hold_max_error_mps_; }
  double hold_mean_speed_mps() const noexcept;
  // Held: reached, judged over a window of at least min_hold_s, and never outside the band.
  bool held(double min_hold_s) const noexcept;
  double target_mps() const noexcept { return target_mps_; }

 private:
  double target_mps_, tolerance_fraction_, settle_s_;
  double reached_s_ = -1.0;
  double hold_first_s_ = -1.0, hold_last_s_ = -1.0;
  double hold_max_error_mps_ = 0.0;
  double hold_speed_sum_ = 0.0;
  std::uint64_t hold_samples_ = 0;
};

}  // namespace hil::ecu
