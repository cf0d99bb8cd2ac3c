#include "hil/model/mirrored_tire.hpp"

#include <utility>

namespace hil::model {

MirroredTire::MirroredTire(std::shared_ptr<const TireModel> measured)
    : measured_(std::move(measured)), name_(std::string(measured_->name()) + " (mirrored)") {}

TireForces MirroredTire::evaluate(const TireInput& in) const {
  TireInput mirrored = in;
  mirrored.alpha_rad = -in.alpha_rad;
  mirrored.gamma_rad = -in.gamma_rad;
  TireForces f = measured_->evaluate(mirrored);
  f.Fy_N = -f.Fy_N;
  f.Mz_Nm = -f.Mz_Nm;
  f.Mx_Nm = -f.Mx_Nm;
  return f;
}

double MirroredTire::longitudinal_stiffness_N(double Fz_N) const {
  return measured_->longitudinal_stiffness_N(Fz_N);
}

// dFy/dalpha is unchanged by mirroring: both signs flip.
double MirroredTire::cornering_stiffness_N_per_rad(double Fz_N) const {
  return measured_->cornering_stiffness_N_per_rad(Fz_N);
}

TireSide MirroredTire::mounted_side() const {
  const TireSide side = measured_->mounted_side();
  if (side == TireSide::kLeft) return TireSide::kRight;
  if (side == TireSide::kRight) return TireSide::kLeft;
  return side;
}

std::shared_ptr<const TireModel> mount_on_side(std::shared_ptr<const TireModel> tire,
                                               TireSide wheel_side) {
  const TireSide side = tire->mounted_side();
  if (side == TireSide::kSymmetric || side == wheel_side) return tire;
  return std::make_shared<MirroredTire>(std::move(tire));
}

}  // namespace hil::model
