#include "wheels.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace hil::ecu {

bool is_driven(DriveLayout layout, std::size_t wheel) noexcept {
  switch (layout) {
    case DriveLayout::kFront:
      return wheel == kFL || wheel == kFR;
    case DriveLayout::kRear:
      return wheel == kRL || wheel == kRR;
    case DriveLayout::kAll:
      return true;
  }
  return true;
}

double reference_speed_mps(DriveLayout layout, const WheelSpeeds& speeds_mps) noexcept {
  switch (layout) {
    case DriveLayout::kFront:
      return 0.5 * (speeds_mps[kRL] + speeds_mps[kRR]);
    case DriveLayout::kRear:
      return 0.5 * (speeds_mps[kFL] + speeds_mps[kFR]);
    case DriveLayout::kAll:
      return *std::min_element(speeds_mps.begin(), speeds_mps.end());
  }
  return 0.0;
}

DriveLayout parse_drive_layout(std::string_view text) {
  if (text == "front") return DriveLayout::kFront;
  if (text == "rear") return DriveLayout::kRear;
  if (text == "all") return DriveLayout::kAll;
  throw std::invalid_argument("drive layout '" + std::string(text) +
                              "': expected front, rear or all");
}

}  // namespace hil::ecu
