#pragma once
// A tire mounted on the other side of the car from the one it was measured on: its
// characteristics mirrored in the x-z plane. Slip angle and inclination change sign on
// the way in; Fy, Mz and Mx on the way out (Fx, My, Fz and kappa are unchanged). This is
// MF-Tyre's TYRESIDE rule, so that conicity, ply-steer and camber offsets of a left
// tire act mirror-symmetrically on the right.
#include <memory>
#include <string>

#include "hil/model/tire_model.hpp"

namespace hil::model {

class MirroredTire final : public TireModel {
 public:
  explicit MirroredTire(std::shared_ptr<const TireModel> measured);

  TireForces evaluate(const TireInput& in) const override;
  double longitudinal_stiffness_N(double Fz_N) const override;
  double cornering_stiffness_N_per_rad(double Fz_N) const override;
  std::string_view name() const override { return name_; }
  TireSide mounted_side() const override;

 private:
  std::shared_ptr<const TireModel> measured_;
  std::string name_;
};

// The tire to put on a wheel of side wheel_side (kLeft or kRight): the tire itself if it
// was measured on that side or is symmetric, else its mirror image.
std::shared_ptr<const TireModel> mount_on_side(std::shared_ptr<const TireModel> tire,
                                               TireSide wheel_side);

}  // namespace hil::model
