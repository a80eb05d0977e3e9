#include "posture_map.hpp"

#include <cmath>

#include <Eigen/LU>

namespace vfbeam::fit_detail {

bool PostureMap::map(const std::array<double, 5>& p, Eigen::Vector3d& z, Eigen::Matrix<double, 3, 5>* Z) {
  const Activations a{p[0], p[1], p[2], p[3], p[4]};
  if (!(have_last_ && p == last_p_)) {
    for (double v : p)
      if (!std::isfinite(v)) return false;
    ++solves;
    PostureStaticResult res;
    if (have_q_) res = solve_posture_static(model_, a, options_, &q_);
    if (have_seed_ && (!have_q_ || !succeeded(res.status))) res = solve_posture_static(model_, a, options_, &seed_);
    const bool tried = have_q_ || have_seed_;
    // With joints to start from, a failed Newton refuses the point (an optimiser's trial
    // step, which it then shortens) rather than run the slow relaxation.
    if (!tried || (!succeeded(res.status) && relaxations_-- > 0)) res = solve_posture_equilibrium(model_, a, options_);
    relaxations += res.relaxations;
    if (!succeeded(res.status)) {
      have_last_ = false;  // (the last joints that converged stay the warm start)
      return false;
    }
    q_ = res.q;
    have_q_ = true;
    z_ = {res.outputs.strain, res.outputs.theta_g, a.ta};
    last_p_ = p;
    have_last_ = true;
    z_dirty_ = true;
  }
  z = z_;
  if (!Z) return true;
  if (z_dirty_) {
    Eigen::Matrix<double, 5, 1> r;
    Eigen::Matrix<double, 5, 5> Jq;
    posture_residual_jacobian(model_, q_, a, r, Jq);
    Eigen::Matrix<double, 5, 5> Ra;  // ∂R/∂a, central differences (R is affine in a)
    constexpr double h = 1e-6;
    for (int k = 0; k < 5; ++k) {
      Activations ap = a, am = a;
      ap.muscle(k) += h;
      am.muscle(k) -= h;
      const std::array<double, 5> rp = model_.static_residual(q_, ap), rm = model_.static_residual(q_, am);
      for (int i = 0; i < 5; ++i) Ra(i, k) = (rp[static_cast<std::size_t>(i)] - rm[static_cast<std::size_t>(i)]) / (2 * h);
    }
    const Eigen::Matrix<double, 5, 5> dq = -Jq.partialPivLu().solve(Ra);
    Eigen::Matrix<double, 1, 5> ds, dt;
    posture_drive_gradients(model_, q_, ds, dt);
    Z_.setZero();
    Z_.row(0) = ds * dq;
    Z_.row(1) = dt * dq;
    Z_(2, 4) = 1.0;
    z_dirty_ = false;
  }
  *Z = Z_;
  return Z_.allFinite();
}

}  // namespace vfbeam::fit_detail
