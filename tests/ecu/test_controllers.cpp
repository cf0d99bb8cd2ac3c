// Speed and traction controllers against hand-worked values and against small
// plants written here from first principles (not from the code under test).
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "speed_controller.hpp"
#include "traction_controller.hpp"
#include "wheels.hpp"

namespace hil::ecu {
namespace {

TEST(SpeedController, ProportionalAndIntegralByHand) {
  SpeedController pi({.kp_Nm_per_mps = 100.0,
                      .ki_Nm_per_m = 10.0,
                      .drive_torque_max_Nm = 1e4,
                      .brake_torque_max_Nm = 1e4});
  // error 2 m/s, dt 0.5 s: integral 10 * 2 * 0.5 = 10, P 200 -> 210.
  EXPECT_DOUBLE_EQ(pi.update(12.0, 10.0, 0.5), 210.0);
  // same again: integral 20 -> 220.
  EXPECT_DOUBLE_EQ(pi.update(12.0, 10.0, 0.5), 220.0);
  // too fast by 1 m/s: integral 20 - 5 = 15, P -100 -> -85 (braking).
  EXPECT_DOUBLE_EQ(pi.update(10.0, 11.0, 0.5), -85.0);
}

TEST(SpeedController, SaturatesAndDoesNotWindUp) {
  SpeedController pi({.kp_Nm_per_mps = 100.0,
                      .ki_Nm_per_m = 100.0,
                      .drive_torque_max_Nm = 500.0,
                      .brake_torque_max_Nm = 300.0});
  for (int i = 0; i < 1000; ++i) EXPECT_DOUBLE_EQ(pi.update(30.0, 0.0, 0.01), 500.0);
  EXPECT_LE(pi.integral_Nm(), 500.0);
  EXPECT_DOUBLE_EQ(pi.update(0.0, 30.0, 0.01), -300.0);
}

TEST(SpeedController, NonFiniteMeasurementCommandsNothing) {
  SpeedController pi({});
  EXPECT_DOUBLE_EQ(pi.update(20.0, NAN, 0.01), 0.0);
  EXPECT_DOUBLE_EQ(pi.update(20.0, 10.0, 0.0), 0.0);
}

TEST(SpeedController, RejectsBadGains) {
  EXPECT_THROW(SpeedController({.kp_Nm_per_mps = -1.0}), std::invalid_argument);
  EXPECT_THROW(SpeedController({.drive_torque_max_Nm = 0.0}), std::invalid_argument);
  EXPECT_THROW(SpeedController({.ki_Nm_per_m = NAN}), std::invalid_argument);
}

// Point mass with rolling resistance and aerodynamic drag: m dv/dt = T/r - F_roll - c v^2.
// A PI controller must reach the target and hold it with no steady-state error,
// however large the resistance (the integrator supplies it).
TEST(SpeedController, ClosedLoopOnPointMassHoldsTargetWithinTwoPercent) {
  const double mass_kg = 1800.0, radius_m = 0.32, roll_N = 250.0, drag_Ns2pm2 = 0.45;
  SpeedController pi({});
  double v = 0.0;
  const double dt = 0.001;
  double max_error_late = 0.0;
  for (int step = 0; step < 40000; ++step) {
    const double torque = pi.update(20.0, v, dt);
    const double force = torque / radius_m - (v > 0.0 ? roll_N + drag_Ns2pm2 * v * v : 0.0);
    v = std::max(0.0, v + force / mass_kg * dt);
    if (step > 30000) max_error_late = std::max(max_error_late, std::abs(v - 20.0));
  }
  EXPECT_LT(max_error_late, 0.02 * 20.0);
  // The integrator then carries exactly the resistance: T = r (F_roll + c v^2).
  EXPECT_NEAR(pi.integral_Nm(), radius_m * (roll_N + drag_Ns2pm2 * 400.0), 1.0);
}

TEST(Wheels, ReferenceSpeedFromNonDrivenWheels) {
  const WheelSpeeds speeds{10.0, 12.0, 15.0, 17.0};
  EXPECT_DOUBLE_EQ(reference_speed_mps(DriveLayout::kRear, speeds), 11.0);
  EXPECT_DOUBLE_EQ(reference_speed_mps(DriveLayout::kFront, speeds), 16.0);
  EXPECT_DOUBLE_EQ(reference_speed_mps(DriveLayout::kAll, speeds), 10.0);
  EXPECT_TRUE(is_driven(DriveLayout::kRear, kRL));
  EXPECT_FALSE(is_driven(DriveLayout::kRear, kFL));
  EXPECT_EQ(parse_drive_layout("front"), DriveLayout::kFront);
  EXPECT_THROW(parse_drive_layout("4wd"), std::invalid_argument);
}

TEST(TractionController, SlipByHandAndNoReductionBelowTarget) {
  TractionController tc({.layout = DriveLayout::kRear, .slip_target = 0.1});
  const PerWheelTorque request{0.0, 0.0, 500.0, 500.0};
  // v_ref = 10 m/s; RL 10.5 -> slip 0.05, RR 10.9 -> 0.09: both below target.
  const auto out = tc.update(request, {10.0, 10.0, 10.5, 10.9}, 0.001);
  EXPECT_NEAR(tc.slip()[kRL], 0.05, 1e-12);
  EXPECT_NEAR(tc.slip()[kRR], 0.09, 1e-12);
  EXPECT_DOUBLE_EQ(out[kRL], 500.0);
  EXPECT_DOUBLE_EQ(out[kRR], 500.0);
  EXPECT_FALSE(tc.active());
}

TEST(TractionController, ReducesOnlyTheSpinningWheelAndNeverBelowZero) {
  TractionController tc({.layout = DriveLayout::kRear,
                         .slip_target = 0.1,
                         .kp_Nm_per_mps = 100.0,
                         .ki_Nm_per_m = 0.0});
  const PerWheelTorque request{0.0, 0.0, 500.0, 500.0};
  // v_ref 10 m/s, target wheel speed 11 m/s. RL at 13 m/s: reduction 100 * 2 = 200 -> 300 Nm.
  // RR at 30 m/s: 1900 Nm asked, clamped to the request -> 0 Nm.
  const auto out = tc.update(request, {10.0, 10.0, 13.0, 30.0}, 0.001);
  EXPECT_NEAR(out[kRL], 300.0, 1e-9);
  EXPECT_DOUBLE_EQ(out[kRR], 0.0);
  EXPECT_TRUE(tc.active());
  // At standstill the slip is referred to 1 m/s: wheel at 0.5 m/s -> slip 0.5.
  tc.update(request, {0.0, 0.0, 0.5, 0.0}, 0.001);
  EXPECT_NEAR(tc.slip()[kRL], 0.5, 1e-12);
}

TEST(TractionController, BrakingTorquePassesUnchanged) {
  TractionController tc({.layout = DriveLayout::kRear});
  const auto out = tc.update({0.0, 0.0, -100.0, -100.0}, {10.0, 10.0, 5.0, 5.0}, 0.001);
  EXPECT_DOUBLE_EQ(out[kRL], -100.0);
}

// One driven wheel on ice: J dw/dt = T - r Fx, Fx = mu Fz g(slip) with a simple
// peaked curve (linear to the peak at slip 0.1, falling to 80 % at full spin);
// vehicle (quarter mass) m dv/dt = Fx. Without traction control, full torque
// spins the wheel up; with it, slip stays near the target and the car accelerates
// at least as well.
struct QuarterCarOnIce {
  double v = 0.0, omega = 0.0;
  static constexpr double kRadius = 0.3, kInertia = 1.2, kMass = 450.0, kFz = 4400.0, kMu = 0.15;
  static double force_fraction(double slip) {
    const double s = std::abs(slip);
    const double f = s < 0.1 ? s / 0.1 : 1.0 - 0.2 * std::min(1.0, (s - 0.1) / 0.9);
    return std::copysign(f, slip);
  }
  double slip() const { return (omega * kRadius - v) / std::max(v, 1.0); }
  void step(double torque, double dt) {
    const double fx = kMu * kFz * force_fraction(slip());
    omega += (torque - kRadius * fx) / kInertia * dt;
    v += fx / kMass * dt;
  }
};

// The loop as it runs over CAN: hil-sim sends wheel speeds every 10 ms, the ECU
// sees them `seen_at` ms later and holds them, and its torque frame goes out every
// 10 ms (at 5 ms in the cycle), applied by the model until the next one: 5 to 15 ms
// from a sample to its torque, depending on the phases. A PI on slip itself cycled
// here between zero and full torque (max slip 0.56; 1 ms feedback hid it). The
// phase-sensitive limit cycle of three times the gains does not show on this plant,
// only on the simulator's own: test_traction_with_model.cpp.
TEST(TractionController, LimitsSlipOfAFullTorqueLaunchOnIceThroughTheBusCycles) {
  const auto launch = [](bool with_tc, int seen_at) {
    QuarterCarOnIce car;
    TractionController tc({.layout = DriveLayout::kRear, .slip_target = 0.1});
    double max_slip_late = 0.0, applied_torque = 0.0;
    double seen_v = 0.0, seen_wheel = 0.0, sampled_v = 0.0, sampled_wheel = 0.0;
    const double dt = 0.001;
    for (int step = 0; step < 6000; ++step) {
      if (step % 10 == 0) {  // SIM_WheelSpeeds encoded
        sampled_v = car.v;
        sampled_wheel = car.omega * QuarterCarOnIce::kRadius;
      }
      if (step % 10 == seen_at) {  // ... and received by the ECU
        seen_v = sampled_v;
        seen_wheel = sampled_wheel;
      }
      PerWheelTorque torque{0.0, 0.0, 1500.0, 0.0};
      if (with_tc) torque = tc.update(torque, {seen_v, seen_v, seen_wheel, seen_v}, dt);
      if (step % 10 == 5) applied_torque = torque[kRL];  // ECU_TorqueCmd sent and applied
      car.step(applied_torque, dt);
      if (step > 2000) max_slip_late = std::max(max_slip_late, car.slip());
    }
    return std::pair{max_slip_late, car.v};
  };
  const auto [slip_without, v_without] = launch(false, 0);
  EXPECT_GT(slip_without, 1.0);  // the wheel spins up
  for (const int seen_at : {0, 2, 4, 6, 8, 9}) {
    const auto [slip_with, v_with] = launch(true, seen_at);
    EXPECT_LT(slip_with, 0.2) << "seen at " << seen_at;     // held near the 0.1 target
    EXPECT_GT(v_with, v_without) << "seen at " << seen_at;  // peak friction beats sliding
  }
}

}  // namespace
}  // namespace hil::ecu
