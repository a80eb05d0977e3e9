#include "vfbeam/solvers/posture_fixed_step.hpp"

namespace vfbeam {

void posture_fixed_step(const PostureModel& model, const Activations& a, double Ts, PostureState& y) {
  // The Kelvin rates at the old state (forward Euler, both equations with the old values).
  PostureState d;
  model.dynamics(y, a, d);
  PostureState z = y;
  for (int k = 10; k < kPostureStateSize; ++k) z[k] = y[k] + Ts * d[k];
  // Joint accelerations with the new forces at the old joint state.
  PostureState dz;
  model.dynamics(z, a, dz);
  for (int j = 0; j < 5; ++j) {
    const int pos = 2 * j, vel = 2 * j + 1;
    const double acc = dz[vel];
    z[pos] = y[pos] + Ts * y[vel] + 0.5 * Ts * Ts * acc;
    z[vel] = y[vel] + Ts * acc;
  }
  y = z;
}

}  // namespace vfbeam
