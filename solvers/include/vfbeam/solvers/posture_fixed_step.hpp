#pragma once
/// \file posture_fixed_step.hpp
/// The original code's fixed-step scheme (spec §8.1–§8.2), for validation against its
/// transients: forward Euler on the Kelvin stresses, then a constant-acceleration Taylor step
/// of the joints with the accelerations evaluated at the old joint state and the new forces.
#include "vfbeam/core/posture_model.hpp"

namespace vfbeam {

/// Advance y by one step of length Ts_s [s] with constant activations a.
void posture_fixed_step(const PostureModel& model, const Activations& a, double Ts_s, PostureState& y);

}  // namespace vfbeam
