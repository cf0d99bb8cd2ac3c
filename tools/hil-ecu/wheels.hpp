#pragma once
// Per-wheel quantities as the ECU sees them, indexed FL, FR, RL, RR (the order
// of the DBC's wheel signals and of hil::model::WheelIndex).
#include <array>
#include <cstddef>
#include <string_view>

namespace hil::ecu {

inline constexpr std::size_t kWheels = 4;
enum Wheel : std::size_t { kFL = 0, kFR = 1, kRL = 2, kRR = 3 };
using PerWheelTorque = std::array<double, kWheels>;  // Nm
using WheelSpeeds = std::array<double, kWheels>;     // m/s (wheel circumferential speed)

// Which axle the ECU drives; the other axle's wheels give the vehicle speed.
// kAll has no free-rolling wheel: the slowest wheel serves as reference, which
// underestimates slip when all wheels spin together (said in --help).
enum class DriveLayout { kFront, kRear, kAll };

bool is_driven(DriveLayout layout, std::size_t wheel) noexcept;
// Vehicle speed estimate from the wheel speeds: mean of the non-driven wheels
// (or the slowest wheel for kAll).
double reference_speed_mps(DriveLayout layout, const WheelSpeeds& speeds_mps) noexcept;
// "front", "rear", "all"; throws std::invalid_argument naming the accepted values.
DriveLayout parse_drive_layout(std::string_view text);

}  // namespace hil::ecu
