#include "drive_level_set.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include <Eigen/QR>
#include <ceres/ceres.h>

#include "cost_below.hpp"

namespace vfbeam::fit_detail {

DriveModel drive_model(const Eigen::VectorXd& rc, const Eigen::MatrixXd& J3, const Eigen::Vector3d& zc) {
  DriveModel d;
  d.zc = zc;
  Eigen::HouseholderQR<Eigen::MatrixXd> qr(J3);
  const Eigen::MatrixXd Q = qr.householderQ() * Eigen::MatrixXd::Identity(J3.rows(), 3);
  d.R = qr.matrixQR().topRows(3).triangularView<Eigen::Upper>();
  d.b = Q.transpose() * rc;
  d.c_floor = 0.5 * rc.squaredNorm() - 0.5 * d.b.squaredNorm();
  return d;
}

namespace {

/// ρ(a) = b + R (z(a) − z_c) as a Ceres cost of the five activations (bounds built in as in
/// MisfitCost: a = lo + (hi − lo) sin² t), with one column held (≥ 0) and, with μ > 0, the
/// rows μ (a − centre) that pick the member of a level set nearest the centre.
class DriveCost final : public ceres::CostFunction {
public:
  DriveCost(PostureMap& pm, const DriveModel& d, const std::array<double, 5>& lo, const std::array<double, 5>& hi,
            int held, double held_value, double mu, const std::array<double, 5>& centre)
      : pm_(pm), d_(d), lo_(lo), hi_(hi), held_(held), held_value_(held_value), mu_(mu), centre_(centre) {
    set_num_residuals(mu > 0 ? 8 : 3);
    mutable_parameter_block_sizes()->push_back(5);
  }
  std::array<double, 5> activations(const double* t) const {
    std::array<double, 5> a{};
    for (std::size_t j = 0; j < 5; ++j) {
      const double sn = std::sin(t[j]);
      a[j] = std::clamp(lo_[j] + (hi_[j] - lo_[j]) * sn * sn, lo_[j], hi_[j]);
    }
    if (held_ >= 0) a[static_cast<std::size_t>(held_)] = held_value_;
    return a;
  }
  std::array<double, 5> parameters(const std::array<double, 5>& a) const {
    std::array<double, 5> t{};
    for (std::size_t j = 0; j < 5; ++j) t[j] = std::asin(std::sqrt(std::clamp((a[j] - lo_[j]) / (hi_[j] - lo_[j]), 0.0, 1.0)));
    return t;
  }
  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override {
    const bool want_j = jacobians != nullptr && jacobians[0] != nullptr;
    const std::array<double, 5> a = activations(parameters[0]);
    Eigen::Vector3d z;
    Eigen::Matrix<double, 3, 5> Z;
    if (!pm_.map(a, z, want_j ? &Z : nullptr)) return false;
    const Eigen::Vector3d rho = d_.b + d_.R * (z - d_.zc);
    for (int i = 0; i < 3; ++i) residuals[i] = rho[i];
    if (mu_ > 0)
      for (std::size_t j = 0; j < 5; ++j) residuals[3 + j] = mu_ * (a[j] - centre_[j]);
    if (want_j) {
      const Eigen::Matrix<double, 3, 5> RZ = d_.R * Z;
      const int rows = num_residuals();
      for (int i = 0; i < rows * 5; ++i) jacobians[0][i] = 0.0;
      for (int j = 0; j < 5; ++j) {
        if (j == held_) continue;
        const auto ju = static_cast<std::size_t>(j);
        const double da_dt = (hi_[ju] - lo_[ju]) * std::sin(2.0 * parameters[0][j]);
        for (int i = 0; i < 3; ++i) jacobians[0][i * 5 + j] = RZ(i, j) * da_dt;
        if (mu_ > 0) jacobians[0][(3 + j) * 5 + j] = mu_ * da_dt;
      }
    }
    return true;
  }

private:
  PostureMap& pm_;
  const DriveModel& d_;
  std::array<double, 5> lo_, hi_;
  int held_;
  double held_value_, mu_;
  std::array<double, 5> centre_;
};

}  // namespace

/// Least ½|ρ(a)|² (+ the centre rows with μ > 0) from a0 with column `held` (≥ 0) fixed at
/// its value in a0; stops once ½|ρ|² ≤ stop_at. Returns the activations reached and sets
/// `cost` to ½|ρ|² there (without the centre rows; +∞ when the posture fails).
std::array<double, 5> drive_fit(PostureMap& pm, const DriveModel& d, const std::array<double, 5>& a0, const FitOptions& o,
                                int held, double mu, const std::array<double, 5>& centre, double stop_at, double& cost) {
  DriveCost f(pm, d, o.lower, o.upper, held, held >= 0 ? a0[static_cast<std::size_t>(held)] : 0.0, mu, centre);
  // From just inside the bounds: at a bound, da/dt = 0 would hold the activation there for good.
  std::array<double, 5> inner = a0;
  for (std::size_t m = 0; m < 5; ++m) {
    const double margin = 1e-3 * (o.upper[m] - o.lower[m]);
    if (static_cast<int>(m) != held) inner[m] = std::clamp(a0[m], o.lower[m] + margin, o.upper[m] - margin);
  }
  std::array<double, 5> t = f.parameters(inner);
  {  // a start the posture refuses: nothing to fit (and no message from Ceres)
    std::array<double, 8> r0{};
    const double* pt = t.data();
    if (!f.Evaluate(&pt, r0.data(), nullptr)) {
      cost = std::numeric_limits<double>::infinity();
      return a0;
    }
  }
  ceres::Problem::Options po;
  po.cost_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  po.manifold_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  ceres::Problem problem(po);
  problem.AddResidualBlock(&f, nullptr, t.data());
  std::optional<ceres::SubsetManifold> hold;
  if (held >= 0) {
    hold.emplace(5, std::vector<int>{held});
    problem.SetManifold(t.data(), &*hold);
  }
  ceres::Solver::Options so;
  so.linear_solver_type = ceres::DENSE_QR;
  so.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  so.jacobi_scaling = false;
  so.max_num_iterations = o.max_iterations;
  so.function_tolerance = 1e-10;
  so.gradient_tolerance = 1e-14;
  so.parameter_tolerance = 1e-12;
  so.logging_type = ceres::SILENT;
  so.num_threads = 1;
  CostBelow below(mu > 0 ? -1.0 : stop_at);
  so.callbacks.push_back(&below);
  ceres::Solver::Summary summary;
  ceres::Solve(so, &problem, &summary);
  const std::array<double, 5> a = f.activations(t.data());
  Eigen::Vector3d z;
  cost = pm.map(a, z, nullptr) ? 0.5 * (d.b + d.R * (z - d.zc)).squaredNorm() : std::numeric_limits<double>::infinity();
  return a;
}

/// The end of {a_j : min over the others of ½|ρ(a)|² ≤ target} toward the bound on `side`,
/// by bisection as profile_end, each point a drive_fit with a_j held (warm-started from the
/// nearest point inside).
double drive_profile_end(PostureMap& pm, const DriveModel& d, const std::array<double, 5>& ac, int j, int side,
                         double target, const FitOptions& o, bool* refused, const double* beyond) {
  if (refused) *refused = false;
  const auto ju = static_cast<std::size_t>(j);
  const double bound = side > 0 ? o.upper[ju] : o.lower[ju];
  double in = ac[ju], out = bound;
  if (std::abs(bound - in) < 1e-9) return bound;
  std::array<double, 5> inside = ac;
  double c_in = 0, c_out = 0;
  {
    Eigen::Vector3d z;
    c_in = pm.map(ac, z, nullptr) ? 0.5 * (d.b + d.R * (z - d.zc)).squaredNorm() : 0.0;
  }
  auto profile = [&](double v, double& cost) {
    std::array<double, 5> start = inside;
    start[ju] = v;
    return drive_fit(pm, d, start, o, j, 0.0, {}, target, cost);
  };
  double c = 0;
  profile(bound, c);
  if (c <= target) return bound;
  c_out = c;
  bool any_refused = !std::isfinite(c);
  if (beyond) {  // the end is sought beyond *beyond only (the bound is outside)
    if (std::abs(bound - *beyond) < 1e-9) return std::numeric_limits<double>::quiet_NaN();
    const std::array<double, 5> a = profile(*beyond, c);
    if (!(c <= target)) return std::numeric_limits<double>::quiet_NaN();
    in = *beyond;
    c_in = c;
    inside = a;
  }
  bool moved = false;
  for (int it = 0; it < o.profile_bisections; ++it) {
    const double mid = 0.5 * (in + out);
    const std::array<double, 5> a = profile(mid, c);
    if (c <= target) {
      in = mid;
      c_in = c;
      inside = a;
      moved = true;
    } else {
      out = mid;
      c_out = c;
      any_refused = any_refused || !std::isfinite(c);
    }
  }
  if (moved) {  // the bound again, from the farthest point inside
    profile(bound, c);
    if (c <= target) return bound;
  }
  if (refused) *refused = any_refused;
  if (!std::isfinite(c_out) || !(c_out > c_in)) return in;
  return in + (out - in) * std::clamp((target - c_in) / (c_out - c_in), 0.0, 1.0);
}

}  // namespace vfbeam::fit_detail
