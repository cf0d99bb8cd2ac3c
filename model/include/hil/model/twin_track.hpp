#pragma once
// Twin-track 16-state vehicle model (CTU-FEE text after Schramm et al.): body
// Newton-Euler with aero drag, spring-damper per corner along earth z, wheel spin,
// per-wheel powertrain and friction brakes, any TireModel. docs/model.md has every
// equation as implemented and each deviation from the text.
#include <Eigen/Core>
#include <memory>

#include "hil/model/tire_model.hpp"
#include "hil/model/twin_track_params.hpp"
#include "hil/model/vehicle_model.hpp"

namespace hil::model {

// The text's 16 states plus the 8 tire deflection states of the low-speed method.
struct TwinTrackState {
  Eigen::Vector3d velocity_body_mps = Eigen::Vector3d::Zero();        // v
  Eigen::Vector3d angular_rate_body_radps = Eigen::Vector3d::Zero();  // Omega
  Eigen::Vector3d euler_rad = Eigen::Vector3d::Zero();                // phi, Theta, Psi
  Eigen::Vector3d position_earth_m = Eigen::Vector3d::Zero();         // s_E (CG)
  Eigen::Vector4d wheel_omega_radps = Eigen::Vector4d::Zero();        // omega_1..4
  Eigen::Vector4d tire_deflection_x_m = Eigen::Vector4d::Zero();      // longitudinal
  Eigen::Vector4d tire_deflection_y_m = Eigen::Vector4d::Zero();      // lateral
};

class TwinTrackModel final : public VehicleModel {
 public:
  // front_tire serves wheels fl, fr; rear_tire serves rl, rr (may be the same object).
  // A tire measured on one side (TireModel::mounted_side()) is mirrored on the other.
  TwinTrackModel(const TwinTrackParams& params, std::shared_ptr<const TireModel> front_tire,
                 std::shared_ptr<const TireModel> rear_tire);
  ~TwinTrackModel() override;
  TwinTrackModel(const TwinTrackModel&) = delete;
  TwinTrackModel& operator=(const TwinTrackModel&) = delete;

  StepStatus step(const VehicleInputs& inputs, double dt_s) override;
  const VehicleOutputs& outputs() const override;
  // Speed straight ahead, wheels free rolling, body at static equilibrium on its springs.
  void reset(const InitialCondition& initial) override;
  void set_road_friction(double scale) override;
  std::uint64_t rejected_steps() const override;
  std::string_view name() const override { return "twin_track"; }

  const TwinTrackParams& params() const;
  // The tire as mounted on that wheel (mirrored where its side is not the wheel's).
  const TireModel& tire(std::size_t wheel) const;
  const TwinTrackState& state() const;
  // Replaces the state (tests, snapshot restore); actuators keep their state.
  void set_state(const TwinTrackState& state);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hil::model
