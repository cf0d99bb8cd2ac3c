#pragma once
// Shared fixtures: the original CTU vehicle's numbers, copied here from the
// specification's parameter table (not from config/), and a small driver.
#include <memory>

#include "hil/model/simplified_pacejka.hpp"
#include "hil/model/twin_track.hpp"

namespace hil::model::test {

inline constexpr double kGravity = 9.81;

TwinTrackParams original_params();
SimplifiedPacejkaParams original_tire();
std::shared_ptr<const SimplifiedPacejka> make_tire(const SimplifiedPacejkaParams& p);
std::unique_ptr<TwinTrackModel> make_model(const TwinTrackParams& p,
                                           const SimplifiedPacejkaParams& front,
                                           const SimplifiedPacejkaParams& rear);
std::unique_ptr<TwinTrackModel> make_original_model();

// Runs the model for duration_s at dt_s with constant inputs; returns false on a
// rejected step.
bool run(TwinTrackModel& model, const VehicleInputs& in, double duration_s, double dt_s = 1e-3);

}  // namespace hil::model::test
