#include "vfbeam/solvers/inverse/glottis_fit.hpp"
#include "vfbeam/solvers/base/stopwatch.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <exception>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <Eigen/QR>

#include <boost/math/special_functions/gamma.hpp>
#include <ceres/ceres.h>

#include "vfbeam/core/invalid_input.hpp"
#include "vfbeam/core/posture_parameters.hpp"
#include "vfbeam/solvers/posture/posture_static_solver.hpp"

namespace vfbeam {

void FitOptions::validate() const {
  parameters.validate();
  for (int k : parameters.free_muscles()) {
    const double lo = lower[static_cast<std::size_t>(k)], hi = upper[static_cast<std::size_t>(k)];
    if (!std::isfinite(lo) || !std::isfinite(hi) || lo < 0.0 || hi > 1.0 || !(lo < hi))
      throw InvalidInput(std::string("bounds.") + kMuscleNames[k], format_value(lo) + ":" + format_value(hi),
                         "lower:upper with 0 <= lower < upper <= 1");
  }
  require_in_closed("starts", starts, 1, 10000);
  require_in_closed("screening", screening, 1, 100);
  require_in_closed("max_iterations", max_iterations, 1, 10000);
  if (!std::isfinite(cluster_tolerance) || !(cluster_tolerance > 0.0) || cluster_tolerance > 1.0)
    throw InvalidInput("cluster_tolerance", format_value(cluster_tolerance), "(0, 1]");
  require_in_closed("threads", threads, 0, 256);
  require_in_closed("band_points", band_points, 2, 10000);
  require_in_closed("profile_bisections", profile_bisections, 1, 50);
}

const char* to_string(IntervalMethod m) {
  switch (m) {
    case IntervalMethod::linearised: return "linearised";
    case IntervalMethod::profile: return "profile";
  }
  return "?";
}

std::array<double, 5> halton_point(int i, int dimensions) {
  static constexpr std::array<int, 5> bases{2, 3, 5, 7, 11};
  std::array<double, 5> p{};
  for (int d = 0; d < std::min(dimensions, 5); ++d) {
    const int b = bases[static_cast<std::size_t>(d)];
    double f = 1.0, v = 0.0;
    for (long n = i + 1; n > 0; n /= b) {
      f /= b;
      v += f * static_cast<double>(n % b);
    }
    p[static_cast<std::size_t>(d)] = v;
  }
  return p;
}

namespace {

int thread_count(const FitOptions& o) {
  return o.threads > 0 ? o.threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

/// Runs work(i) for i = 0 … tasks − 1 on `threads` threads; rethrows the first exception.
template <class Work>
void for_each_index(int threads, int tasks, Work&& work) {
  std::atomic<int> next{0};
  std::mutex mutex;
  std::exception_ptr error;
  auto run = [&] {
    for (int i = next++; i < tasks; i = next++) {
      try {
        work(i);
      } catch (...) {
        std::lock_guard<std::mutex> lock(mutex);
        if (!error) error = std::current_exception();
        next = tasks;
      }
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < std::min(threads, tasks); ++t) pool.emplace_back(run);
  run();
  for (std::thread& t : pool) t.join();
  if (error) std::rethrow_exception(error);
}

/// Runs work(i, misfit) for tasks i = 0 … tasks − 1 on `threads` threads, each task on its own
/// fresh copy of `pristine` (a misfit that has solved nothing: no warm start, no cache), so that
/// a task's result depends on its inputs only, not on which thread ran which tasks before.
/// The copies' counters are added to `main`'s. An exception in any task is rethrown once all
/// threads have joined.
template <class Work>
void for_each_task(GlottisMisfit& main, const GlottisMisfit& pristine, int threads, int tasks, Work&& work) {
  std::mutex mutex;
  for_each_index(threads, tasks, [&](int i) {
    GlottisMisfit own(pristine);
    work(i, own);
    std::lock_guard<std::mutex> lock(mutex);
    main.add_counters(own);
  });
}

bool misfit_is_free(const std::vector<int>& free, int m) { return std::find(free.begin(), free.end(), m) != free.end(); }

/// GlottisMisfit as a Ceres cost function of one parameter block t, with the bounds built in:
/// a_j = lo_j + (hi_j − lo_j) sin² t_j, so that every t is feasible. (With Ceres' own bounds,
/// SetParameterLower/UpperBound, its projected steps stalled on an active bound: starts ended
/// "converged" with gradients of 10²–10³ in the interior activations.)
class MisfitCost final : public ceres::CostFunction {
public:
  /// `held` ≥ 0: that column stays at `held_value` whatever its t.
  /// `transformed` false: t is a itself (for a run with Ceres' own bounds).
  MisfitCost(GlottisMisfit& m, std::vector<double> lo, std::vector<double> hi, bool transformed, int held = -1,
             double held_value = 0)
      : m_(m), lo_(std::move(lo)), hi_(std::move(hi)), transformed_(transformed), held_(held), held_value_(held_value) {
    set_num_residuals(m.residuals());
    mutable_parameter_block_sizes()->push_back(m.parameters());
  }
  /// The activations of t, and back (t ∈ [0, π/2]).
  void to_activations(const double* t, std::vector<double>& a) const {
    a.resize(lo_.size());
    for (std::size_t j = 0; j < lo_.size(); ++j) {
      if (!transformed_) {
        a[j] = t[j];
        continue;
      }
      const double sn = std::sin(t[j]);
      a[j] = std::clamp(lo_[j] + (hi_[j] - lo_[j]) * sn * sn, lo_[j], hi_[j]);
    }
    if (held_ >= 0) a[static_cast<std::size_t>(held_)] = held_value_;
  }
  std::vector<double> to_parameters(const std::vector<double>& a) const {
    if (!transformed_) return a;
    std::vector<double> t(a.size());
    for (std::size_t j = 0; j < a.size(); ++j)
      t[j] = std::asin(std::sqrt(std::clamp((a[j] - lo_[j]) / (hi_[j] - lo_[j]), 0.0, 1.0)));
    return t;
  }
  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override {
    const bool want_j = jacobians != nullptr && jacobians[0] != nullptr;
    to_activations(parameters[0], a_);
    if (!m_.evaluate(a_.data(), r_, want_j ? &J_ : nullptr)) return false;
    std::copy(r_.data(), r_.data() + r_.size(), residuals);
    if (want_j) {
      const int k = m_.parameters();
      for (int j = 0; j < k; ++j) {
        const auto ju = static_cast<std::size_t>(j);
        const double da_dt = transformed_ ? (hi_[ju] - lo_[ju]) * std::sin(2.0 * parameters[0][j]) : 1.0;
        for (Eigen::Index i = 0; i < J_.rows(); ++i) jacobians[0][i * k + j] = J_(i, j) * da_dt;  // row-major
      }
    }
    return true;
  }

private:
  GlottisMisfit& m_;
  std::vector<double> lo_, hi_;
  bool transformed_;
  int held_;
  double held_value_;
  mutable std::vector<double> a_;
  mutable Eigen::VectorXd r_;
  mutable Eigen::MatrixXd J_;
};

struct LocalSolution {
  std::vector<double> p;
  double cost = std::numeric_limits<double>::infinity();
  bool converged = false;
  int iterations = 0;
  std::string message;
  Eigen::VectorXd r;  // the data residuals at p
};

/// One Ceres run from p: in t with the bounds built in (`transformed`), or in a with Ceres'
/// own bounds; with `held` ≥ 0 that column stays at its value in p.
LocalSolution run_ceres(GlottisMisfit& misfit, const std::vector<double>& p, const FitOptions& o, int held,
                        bool transformed) {
  const std::vector<int>& free = misfit.free_muscles();
  std::vector<double> lo, hi;
  for (int m : free) {
    lo.push_back(o.lower[static_cast<std::size_t>(m)]);
    hi.push_back(o.upper[static_cast<std::size_t>(m)]);
  }
  MisfitCost cost(misfit, lo, hi, transformed, held, held >= 0 ? p[static_cast<std::size_t>(held)] : 0.0);
  std::vector<double> t = cost.to_parameters(p);
  ceres::Problem::Options po;
  po.cost_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  po.manifold_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  ceres::Problem problem(po);
  problem.AddResidualBlock(&cost, nullptr, t.data());
  std::optional<ceres::SubsetManifold> hold;
  if (held >= 0) {
    hold.emplace(static_cast<int>(free.size()), std::vector<int>{held});
    problem.SetManifold(t.data(), &*hold);
  }
  if (!transformed)
    for (std::size_t j = 0; j < free.size(); ++j) {
      if (static_cast<int>(j) == held) continue;
      problem.SetParameterLowerBound(t.data(), static_cast<int>(j), lo[j]);
      problem.SetParameterUpperBound(t.data(), static_cast<int>(j), hi[j]);
    }
  ceres::Solver::Options so;
  so.linear_solver_type = ceres::DENSE_QR;
  so.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  // Unscaled damping keeps the steps in the row space of the Jacobian: no motion along the
  // undetermined directions, where the curved valley of equal cost would refuse them.
  so.jacobi_scaling = false;
  so.max_num_iterations = o.max_iterations;
  // A profile point needs its cost to ~1e-6 of the threshold only.
  so.function_tolerance = held >= 0 ? 1e-8 : 1e-10;
  so.gradient_tolerance = 1e-12;
  so.parameter_tolerance = 1e-14;  // the valleys of unidentified combinations are long: stop on the cost
  so.logging_type = ceres::SILENT;
  so.minimizer_progress_to_stdout = false;
  so.num_threads = 1;
  ceres::Solver::Summary summary;
  ceres::Solve(so, &problem, &summary);
  LocalSolution s;
  cost.to_activations(t.data(), s.p);
  s.cost = summary.IsSolutionUsable() ? summary.final_cost : std::numeric_limits<double>::infinity();
  s.converged = summary.termination_type == ceres::CONVERGENCE && summary.IsSolutionUsable();
  s.message = summary.message;
  s.iterations = static_cast<int>(summary.iterations.size());
  return s;
}

/// A local fit from p; with `held` ≥ 0 that column stays at its value in p (a profile). First in
/// t (bounds built in), which moves freely along active bounds but approaches a minimum on a
/// bound only linearly (da/dt vanishes there); then polished with Ceres' own bounds from there.
LocalSolution local_fit(GlottisMisfit& misfit, std::vector<double> p, const FitOptions& o, int held = -1) {
  const std::vector<int>& free = misfit.free_muscles();
  if (held >= 0 && free.size() == 1) {  // nothing left to fit
    LocalSolution s;
    s.p = p;
    Eigen::VectorXd r;
    s.converged = misfit.evaluate(p.data(), r, nullptr);
    s.cost = s.converged ? 0.5 * r.squaredNorm() : std::numeric_limits<double>::infinity();
    return s;
  }
  LocalSolution first = run_ceres(misfit, p, o, held, true);
  LocalSolution s = first;
  if (std::isfinite(first.cost)) {
    LocalSolution polished = run_ceres(misfit, first.p, o, held, false);
    // The polished point is the answer when it is better and as certain: a polishing run that
    // hit its iteration cap does not replace a first run that converged. What is reported
    // (the flag, the message) is the kept run's own.
    if (polished.cost <= first.cost && (polished.converged || !first.converged)) {
      polished.iterations += first.iterations;
      s = std::move(polished);
    } else {
      s.iterations += polished.iterations;
    }
  }
  if (s.converged && held < 0) {
    Eigen::VectorXd r;
    if (misfit.evaluate(s.p.data(), r, nullptr)) s.r = r.head(misfit.data_residuals());
  }
  return s;
}

/// The 95 % profile-likelihood interval's end of column j on one side (+1 upper, −1 lower):
/// the farthest value of p_j toward its bound at which the least cost over the other
/// activations stays within `threshold` (cost_best + ½ χ²₁(0.95)), by bisection on the profile
/// (each point a local fit with p_j held, warm-started from the nearest point inside).
double profile_end(GlottisMisfit& misfit, const LocalSolution& best, int j, int side, double threshold,
                   const FitOptions& o, int bisections) {
  const auto m = static_cast<std::size_t>(misfit.free_muscles()[static_cast<std::size_t>(j)]);
  const double bound = side > 0 ? o.upper[m] : o.lower[m];
  const auto ju = static_cast<std::size_t>(j);
  double in = best.p[ju], out = bound, c_in = best.cost, c_out = 0;
  if (std::abs(bound - in) < 1e-9) return bound;
  std::vector<double> inside = best.p;
  auto profile = [&](double v) {
    std::vector<double> start = inside;
    start[ju] = v;
    return local_fit(misfit, start, o, j);
  };
  const LocalSolution at_bound = profile(bound);
  if (at_bound.cost <= threshold) return bound;
  c_out = at_bound.cost;
  for (int it = 0; it < bisections; ++it) {
    const double mid = 0.5 * (in + out);
    const LocalSolution l = profile(mid);
    if (l.cost <= threshold) {
      in = mid;
      c_in = l.cost;
      inside = l.p;
    } else {
      out = mid;
      c_out = l.cost;
    }
  }
  // The bound once more, from the nearest point inside (the refit from the best point may have
  // stopped in a worse local minimum there).
  if (inside != best.p && profile(bound).cost <= threshold) return bound;
  if (!std::isfinite(c_out) || !(c_out > c_in)) return in;
  return in + (out - in) * std::clamp((threshold - c_in) / (c_out - c_in), 0.0, 1.0);
}

// ---------------------------------------------------------------------------------------------
/// Iterations of a local fit in the drive (at most FitOptions::max_iterations).
constexpr int kDriveIterations = 30;
// The reduced search (docs/inverse.md §10). Under one-way coupling the shape depends on the
// activations only through the drive z = (ε̄, θ_G, a_ta): the residuals are r(a) = ρ(z(a)).

/// The posture's map a ↦ z(a) = (ε̄, θ_G, a_ta) and its derivative dz/da (3 × 5): the static
/// posture solve (Newton from the last joints, the safeguarded path from rest when it fails),
/// and dq/da = −(∂R/∂q)⁻¹ ∂R/∂a by the implicit-function theorem on the balance R(q, a) = 0.
class PostureMap {
public:
  /// `seed`: joints to try Newton from (after the last solve's), before the safeguarded path
  /// from rest (whose relaxation fallback near the vocal processes' collision is slow).
  /// `relaxations`: how many times a failed Newton may still fall back on the safeguarded path
  /// (the relaxation, ~20 ms) rather than refuse the point.
  explicit PostureMap(const CoupledSettings& s, const JointState<double>* seed = nullptr, int relaxations = 0)
      : model_(posture_parameters(s.set, s.posture_overrides), s.posture), options_(s.posture_solver),
        relaxations_(relaxations) {
    if (seed) {
      seed_ = *seed;
      have_seed_ = true;
    }
  }
  const JointState<double>& joints() const { return q_; }
  bool map(const std::array<double, 5>& p, Eigen::Vector3d& z, Eigen::Matrix<double, 3, 5>* Z) {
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
  int solves = 0;

private:
  PostureModel model_;
  PostureStaticOptions options_;
  int relaxations_ = 0;
  JointState<double> q_{}, seed_{};
  bool have_q_ = false, have_seed_ = false, have_last_ = false, z_dirty_ = true;
  std::array<double, 5> last_p_{};
  Eigen::Vector3d z_;
  Eigen::Matrix<double, 3, 5> Z_;
};


/// The drive's linearised cost about a point z_c of the drive: ½|r_c + J₃(z − z_c)|² =
/// const + ½|b + R(z − z_c)|² with J₃ = QR (thin QR) and b = Qᵀ r_c (docs/inverse.md eq. R3).
struct DriveModel {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  Eigen::Vector3d zc = Eigen::Vector3d::Zero();
  double c_floor = 0;  ///< ½|r_c|² − ½|b|²: the part of the cost no drive removes
  double cost(const Eigen::Vector3d& z) const { return c_floor + 0.5 * (b + R * (z - zc)).squaredNorm(); }
};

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

/// Stops Ceres once the cost is at most `target` (a profile point only needs to know that).
class CostBelow final : public ceres::IterationCallback {
public:
  explicit CostBelow(double target) : target_(target) {}
  ceres::CallbackReturnType operator()(const ceres::IterationSummary& s) override {
    return s.cost <= target_ ? ceres::SOLVER_TERMINATE_SUCCESSFULLY : ceres::SOLVER_CONTINUE;
  }

private:
  double target_;
};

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
                         double target, const FitOptions& o) {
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
  for (int it = 0; it < o.profile_bisections; ++it) {
    const double mid = 0.5 * (in + out);
    const std::array<double, 5> a = profile(mid, c);
    if (c <= target) {
      in = mid;
      c_in = c;
      inside = a;
    } else {
      out = mid;
      c_out = c;
    }
  }
  if (inside != ac) {
    profile(bound, c);
    if (c <= target) return bound;
  }
  if (!std::isfinite(c_out) || !(c_out > c_in)) return in;
  return in + (out - in) * std::clamp((target - c_in) / (c_out - c_in), 0.0, 1.0);
}

/// The data residuals in the drive z = (ε̄, θ_G, a_ta) as a Ceres cost of z, from beam solves
/// (GlottisMisfit::evaluate_drive); the Jacobian by central differences (one-sided where a
/// side leaves the model's range), 2 × 3 more beam solves.
class DriveMisfitCost final : public ceres::CostFunction {
public:
  /// `central` false: forward differences (3 beam solves per Jacobian, for the local fits);
  /// true: central (6, for the linearisations R3 about the region's nodes).
  explicit DriveMisfitCost(GlottisMisfit& m, bool central = false) : m_(m), central_(central) {
    set_num_residuals(m.data_residuals());
    mutable_parameter_block_sizes()->push_back(3);
  }
  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override {
    const double* z = parameters[0];
    Eigen::VectorXd r;
    if (!m_.evaluate_drive(BeamLoad{z[0], z[1], z[2]}, r)) return false;
    std::copy(r.data(), r.data() + r.size(), residuals);
    if (jacobians == nullptr || jacobians[0] == nullptr) return true;
    const int n = static_cast<int>(r.size());
    constexpr double h = 1e-6;  // [-], [rad], [-]
    for (int j = 0; j < 3; ++j) {
      std::array<double, 3> zp{z[0], z[1], z[2]}, zm = zp;
      zp[static_cast<std::size_t>(j)] += h;
      zm[static_cast<std::size_t>(j)] -= h;
      Eigen::VectorXd rp, rm;
      const bool okp = m_.evaluate_drive(BeamLoad{zp[0], zp[1], zp[2]}, rp);
      const bool okm = (central_ || !okp) && m_.evaluate_drive(BeamLoad{zm[0], zm[1], zm[2]}, rm);
      Eigen::VectorXd d;
      if (okp && okm) d = (rp - rm) / (2 * h);
      else if (okp) d = (rp - r) / h;
      else if (okm) d = (r - rm) / h;
      else return false;
      for (int i = 0; i < n; ++i) jacobians[0][i * 3 + j] = d[i];
    }
    return true;
  }

private:
  GlottisMisfit& m_;
  bool central_;
};

struct DriveLocal {
  Eigen::Vector3d z = Eigen::Vector3d::Zero();
  double cost = std::numeric_limits<double>::infinity();
  bool converged = false;
  Eigen::VectorXd r;   // data residuals at z
  Eigen::MatrixXd J3;  // dr/dz at z
};

/// Whether the beam solve at the start z of a drive fit succeeds.
bool start_solves(DriveMisfitCost& f, const GlottisMisfit& m, const std::array<double, 3>& z) {
  std::vector<double> r0(static_cast<std::size_t>(m.data_residuals()));
  const double* pz = z.data();
  return f.Evaluate(&pz, r0.data(), nullptr);
}

/// A local fit in the drive from z0 within [lo, hi] (Ceres' bounds).
DriveLocal drive_local_fit(GlottisMisfit& m, const Eigen::Vector3d& z0, const Eigen::Vector3d& lo,
                           const Eigen::Vector3d& hi, const FitOptions& o) {
  DriveMisfitCost f(m);
  std::array<double, 3> z{z0[0], z0[1], z0[2]};
  if (!start_solves(f, m, z)) return DriveLocal{};  // nothing to fit (and no message from Ceres)
  ceres::Problem::Options po;
  po.cost_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  ceres::Problem problem(po);
  problem.AddResidualBlock(&f, nullptr, z.data());
  for (int j = 0; j < 3; ++j) {
    problem.SetParameterLowerBound(z.data(), j, lo[j]);
    problem.SetParameterUpperBound(z.data(), j, hi[j]);
  }
  ceres::Solver::Options so;
  so.linear_solver_type = ceres::DENSE_QR;
  so.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  // A start for the coupled polish, which refines it: the cost to 1e-7 relative is enough.
  so.max_num_iterations = std::min(o.max_iterations, kDriveIterations);
  so.function_tolerance = 1e-7;
  so.gradient_tolerance = 1e-12;
  so.parameter_tolerance = 1e-10;
  so.logging_type = ceres::SILENT;
  so.num_threads = 1;
  ceres::Solver::Summary summary;
  ceres::Solve(so, &problem, &summary);
  DriveLocal d;
  d.z = {z[0], z[1], z[2]};
  d.converged = summary.termination_type == ceres::CONVERGENCE && summary.IsSolutionUsable();
  DriveMisfitCost fc(m, true);
  std::vector<double> r(static_cast<std::size_t>(m.data_residuals()));
  std::vector<double> J(r.size() * 3);
  const double* pz = z.data();
  double* pj = J.data();
  if (summary.IsSolutionUsable() && fc.Evaluate(&pz, r.data(), &pj)) {
    d.r = Eigen::Map<Eigen::VectorXd>(r.data(), static_cast<Eigen::Index>(r.size()));
    d.J3 = Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>>(J.data(), static_cast<Eigen::Index>(r.size()), 3);
    d.cost = 0.5 * d.r.squaredNorm();
  } else {
    d.converged = false;
  }
  return d;
}

/// χ², its degrees of freedom and probability from the data residuals `rd` and the singular
/// values of their sensitivities (s.identifiability); a warning when the misfit is too large
/// for the stated noise.
void set_goodness_of_fit(FitSolution& s, const Eigen::VectorXd& rd, double noise_m) {
  const std::vector<double> sv = s.identifiability.singular_values();
  const double largest = sv.empty() ? 0.0 : *std::max_element(sv.begin(), sv.end());
  const auto rank = std::count_if(sv.begin(), sv.end(), [&](double v) { return v > kSensitivityRankTolerance * largest; });
  s.chi2 = rd.squaredNorm();
  s.degrees_of_freedom = static_cast<int>(rd.size() - rank);
  if (s.degrees_of_freedom <= 0 || !std::isfinite(s.chi2)) {
    s.chi2_per_dof = s.fit_probability = std::numeric_limits<double>::quiet_NaN();
    return;
  }
  const double nu = s.degrees_of_freedom;
  s.chi2_per_dof = s.chi2 / nu;
  s.fit_probability = boost::math::gamma_q(0.5 * nu, 0.5 * s.chi2);
  if (s.fit_probability < kFitProbabilityWarning)
    s.warnings.push_back("the misfit is too large for the stated noise: chi2 per degree of freedom " +
                         format_value(s.chi2_per_dof) + " (" + std::to_string(s.degrees_of_freedom) +
                         " degrees of freedom), a probability of " + format_value(s.fit_probability) +
                         " were the noise " + format_value(noise_m) +
                         " m; the usual causes: values in another unit than metres, the columns swapped (x1 is the "
                         "position along the fold, x2 the half-gap), the full width between the folds given for the "
                         "half-gap, or a noise larger than stated");
}

/// The reported minimum at p: residuals, sensitivities, identifiability, intervals, band.
/// The reduced search's intervals and family for a described minimum: (solution, its
/// residuals' sensitivities J and residuals r at the minimum, the profile threshold, whether
/// to profile); true when it set them.
using DriveProfiler = std::function<bool(FitSolution&, const Eigen::MatrixXd&, const Eigen::VectorXd&, double, bool)>;

FitSolution describe(GlottisMisfit& misfit, const GlottisMisfit& pristine, const LocalSolution& ls, int starts,
                     const FitOptions& o, double best_cost, bool best, bool profiles, const DriveProfiler& drive = {}) {
  FitSolution s;
  const std::vector<int>& free = misfit.free_muscles();
  const int k = misfit.parameters();
  Eigen::VectorXd r;
  Eigen::MatrixXd J;
  s.activations = misfit.activations(ls.p.data());
  s.starts = starts;
  if (!misfit.evaluate(ls.p.data(), r, &J)) {
    // No sensitivities: the intervals are the bounds, the rest from the point solve if any.
    s.cost = ls.cost;
    s.rms_m = std::numeric_limits<double>::quiet_NaN();
    for (int m = 0; m < 5; ++m) {
      const auto mu = static_cast<std::size_t>(m);
      const double v = s.activations.muscle(m);
      s.intervals[mu] = s.linearised_intervals[mu] =
          misfit_is_free(free, m) ? ActivationInterval{o.lower[mu], o.upper[mu]} : ActivationInterval{v, v};
    }
    if (misfit.evaluate(ls.p.data(), r, nullptr)) {
      s.solution = misfit.solution();
      s.pattern = s.solution.shape.pattern;
      s.cost = 0.5 * r.squaredNorm();
      s.rms_m = misfit.rms_m(r);
    }
    s.warnings.push_back("the sensitivities could not be evaluated at this minimum: its intervals are the bounds");
    return s;
  }
  s.solution = misfit.solution();
  s.solution.shape.discretisation_error_m = discretisation_error_m(misfit.settings(), s.solution.load, s.solution.beam.u);
  s.cost = 0.5 * r.squaredNorm();
  s.rms_m = misfit.rms_m(r);
  s.pattern = s.solution.shape.pattern;
  s.identifiability = analyse_identifiability(J.topRows(misfit.data_residuals()), free);
  set_goodness_of_fit(s, r.head(misfit.data_residuals()), misfit.observation().noise_m);
  const Eigen::MatrixXd C = linearised_covariance(J);
  for (int m = 0; m < 5; ++m) {  // a fixed muscle's intervals are its value
    const double v = s.activations.muscle(m);
    s.linearised_intervals[static_cast<std::size_t>(m)] = {v, v};
  }
  for (int j = 0; j < k; ++j) {
    const auto m = static_cast<std::size_t>(free[static_cast<std::size_t>(j)]);
    const double v = ls.p[static_cast<std::size_t>(j)], hw = kNormalQuantile95 * std::sqrt(C(j, j));
    s.linearised_intervals[m] = std::isfinite(hw) ? ActivationInterval{std::max(o.lower[m], v - hw), std::min(o.upper[m], v + hw)}
                                                  : ActivationInterval{o.lower[m], o.upper[m]};
    s.at_bound[m] = v - o.lower[m] < 1e-6 || o.upper[m] - v < 1e-6;
  }
  s.intervals = s.linearised_intervals;
  const double threshold = std::min(best_cost, s.cost) + kProfileThreshold95;
  if (drive && drive(s, J, r, threshold, o.profile_intervals && profiles && (best || s.cost <= threshold))) {
    // the reduced search's profiles and family (docs/inverse.md §10)
  } else if (o.profile_intervals && profiles && (best || s.cost <= threshold)) {
    LocalSolution at = ls;
    at.cost = s.cost;
    // The 2k interval ends are independent: spread over the threads, each with its own misfit.
    std::vector<double> ends(static_cast<std::size_t>(2 * k));
    for_each_task(misfit, pristine, thread_count(o), 2 * k, [&](int e, GlottisMisfit& own) {
      ends[static_cast<std::size_t>(e)] = profile_end(own, at, e / 2, e % 2 == 0 ? -1 : +1, threshold, o, o.profile_bisections);
    });
    for (int j = 0; j < k; ++j)
      s.intervals[static_cast<std::size_t>(free[static_cast<std::size_t>(j)])] = {ends[static_cast<std::size_t>(2 * j)],
                                                                                 ends[static_cast<std::size_t>(2 * j + 1)]};
    s.interval_method = IntervalMethod::profile;  // (the profiles ran on copies: misfit is still at the minimum)
  }
  // The band along the fitted fold.
  const double end = misfit.fold_end_x1_m();
  s.band_x1_m.resize(static_cast<std::size_t>(o.band_points));
  for (int i = 0; i < o.band_points; ++i) s.band_x1_m[static_cast<std::size_t>(i)] = end * i / (o.band_points - 1);
  Eigen::VectorXd gap;
  Eigen::MatrixXd D;
  misfit.half_gaps(s.band_x1_m, gap, D);
  s.band_gap_m.assign(gap.data(), gap.data() + gap.size());
  s.band_sigma_m.resize(s.band_x1_m.size());
  // The predicted half-gap's variance g C⁺ gᵀ: the undetermined directions do not move the
  // shape (g is orthogonal to them), so the pseudo-inverse's covariance is the one that counts.
  const Eigen::MatrixXd Cd = determined_covariance(J, kSensitivityRankTolerance);
  for (Eigen::Index i = 0; i < gap.size(); ++i) {
    const double var = D.row(i) * Cd * D.row(i).transpose();
    s.band_sigma_m[static_cast<std::size_t>(i)] = std::isfinite(var) && var >= 0 ? std::sqrt(var) : NAN;
  }
  // Points well past the fitted fold's end (2 % of its length: more than where a fit's end
  // lands when the observation ends at the vocal process) are compared with its tangent.
  const auto beyond = std::count_if(misfit.observation().x1_m.begin(), misfit.observation().x1_m.end(),
                                    [&](double x1) { return x1 > 1.02 * end; });
  if (beyond > 0)
    s.warnings.push_back(std::to_string(beyond) + " observed points lie more than 2 % of the fold's length posterior to "
                         "the fitted fold's vocal process (x1 = " + format_value(end) +
                         " m); they are compared with the fold's end tangent, extended");
  for (int m : free)
    if (s.at_bound[static_cast<std::size_t>(m)])
      s.warnings.push_back(std::string("a_") + kMuscleNames[m] + " sits on a bound: its interval ends there (" +
                           (s.interval_method == IntervalMethod::profile ? "the profile likelihood's" : "the linearised one, clipped") + ")");
  for (const std::string& w : s.solution.warnings()) s.warnings.push_back(w);
  return s;
}

/// A level set's edge is where ½|ρ|² rises this much above its value at the minimum [-]: the
/// family of a minimum, the activations whose drive is the minimum's (docs/inverse.md §10).
constexpr double kFamilyCost = 1e-3;
/// The reduced search screens starts × screening × this Halton points of the drive's box (1024
/// at the defaults) and runs starts × kDriveStartsPerStart local fits in the drive (64): a
/// valley of the drive's cost can be narrow in θ_G (the README's hourglass has one at
/// θ_G ≈ 0.025 rad beside another at 0.12), and beam solves are cheap.
constexpr int kDriveSamplesPerCandidate = 16;
/// Relaxations allowed to the posture map of one representative's search (R4), near the vocal
/// processes' collision; the profiles' maps refuse such points instead.
constexpr int kMapRelaxations = 5;
constexpr int kDriveStartsPerStart = 4;
/// Drive minima whose mapped activations cost more than this above the lowest mapped one are
/// not polished (nor reported): five times the 95 % threshold, far beyond any interval [-].
constexpr double kPolishMargin = 5 * kProfileThreshold95;
/// The weight of the rows that pull the representative of a level set toward the box's centre.
constexpr double kCentreWeight = 1e-2;

std::array<double, 5> as_array(const Activations& a) { return {a.lca, a.ia, a.pca, a.ct, a.ta}; }

/// The drive's search box (docs/inverse.md §10): the reachable drive's bounding box, widened.
struct DriveBox {
  Eigen::Vector3d lo = Eigen::Vector3d::Zero(), hi = Eigen::Vector3d::Ones();
};

/// A local fit in the drive with coordinate `held` fixed at its value in z0 (the exact profile
/// of the drive's cost in that coordinate), within the box; stops once the cost is ≤ stop_at.
DriveLocal drive_held_fit(GlottisMisfit& m, const Eigen::Vector3d& z0, int held, const DriveBox& box, const FitOptions& o,
                          double stop_at) {
  DriveMisfitCost f(m);
  std::array<double, 3> z{z0[0], z0[1], z0[2]};
  if (!start_solves(f, m, z)) return DriveLocal{};  // nothing to fit (and no message from Ceres)
  ceres::Problem::Options po;
  po.cost_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  po.manifold_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  ceres::Problem problem(po);
  problem.AddResidualBlock(&f, nullptr, z.data());
  ceres::SubsetManifold hold(3, {held});
  problem.SetManifold(z.data(), &hold);
  for (int j = 0; j < 3; ++j) {
    if (j == held) continue;
    problem.SetParameterLowerBound(z.data(), j, box.lo[j]);
    problem.SetParameterUpperBound(z.data(), j, box.hi[j]);
  }
  ceres::Solver::Options so;
  so.linear_solver_type = ceres::DENSE_QR;
  so.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  so.max_num_iterations = std::min(o.max_iterations, kDriveIterations);
  so.function_tolerance = 1e-6;  // the profile's decision: its cost against the threshold
  so.gradient_tolerance = 1e-12;
  so.parameter_tolerance = 1e-10;
  so.logging_type = ceres::SILENT;
  so.num_threads = 1;
  CostBelow below(stop_at);  // a point of the region is all a node needs
  so.callbacks.push_back(&below);
  ceres::Solver::Summary summary;
  ceres::Solve(so, &problem, &summary);
  DriveLocal d;
  d.z = {z[0], z[1], z[2]};
  d.converged = summary.termination_type == ceres::CONVERGENCE && summary.IsSolutionUsable();
  d.cost = summary.IsSolutionUsable() ? summary.final_cost : std::numeric_limits<double>::infinity();
  return d;
}

/// Points of the drive's 95 % region {z : ½|ρ(z)|² ≤ threshold} along its extent in drive
/// coordinate j toward `side`: the exact profile in z_j (drive_held_fit at each value) bisected
/// as profile_end, returning the farthest profile point inside and the one nearest half way.
std::vector<Eigen::Vector3d> drive_region_nodes(GlottisMisfit& m, const Eigen::Vector3d& zc, int j, int side,
                                                double threshold, const DriveBox& box, const FitOptions& o) {
  const double bound = side > 0 ? box.hi[j] : box.lo[j];
  double in = zc[j], out = bound;
  if (std::abs(bound - in) < 1e-12) return {};
  Eigen::Vector3d inside = zc;
  std::vector<Eigen::Vector3d> accepted;
  auto profile = [&](double w) {
    Eigen::Vector3d start = inside;
    start[j] = w;
    return drive_held_fit(m, start, j, box, o, threshold);
  };
  const DriveLocal at_bound = profile(bound);
  if (at_bound.cost <= threshold) {
    accepted.push_back(at_bound.z);
  } else {
    for (int it = 0; it < o.profile_bisections; ++it) {
      const double mid = 0.5 * (in + out);
      const DriveLocal l = profile(mid);
      if (l.cost <= threshold) {
        in = mid;
        inside = l.z;
        accepted.push_back(l.z);
      } else {
        out = mid;
      }
    }
  }
  if (accepted.empty()) return {};
  std::vector<Eigen::Vector3d> nodes{accepted.back()};
  const double half = 0.5 * (zc[j] + accepted.back()[j]);
  const auto mid = std::min_element(accepted.begin(), accepted.end(), [&](const Eigen::Vector3d& x, const Eigen::Vector3d& y) {
    return std::abs(x[j] - half) < std::abs(y[j] - half);
  });
  if (mid != accepted.end() - 1) nodes.push_back(*mid);
  return nodes;
}

/// The reduced search's intervals and family of a described minimum at activations s.activations
/// (docs/inverse.md §10, eqs. R3–R6): J₃ = J_d Z⁺ from the coupled sensitivities J_d and the
/// posture's dz/da = Z; the family and a profile by drive_profile_end on the linearisation
/// there; with profiles, the same about nodes along the drive's 95 % region (its exact profiles
/// in each drive coordinate, beam solves), each linearised there, the intervals being the union.
/// False when the posture map fails at the minimum.
bool drive_intervals(GlottisMisfit& main, const GlottisMisfit& pristine, const CoupledSettings& st, const FitOptions& o,
                     const DriveBox& box, FitSolution& s, const Eigen::MatrixXd& J, const Eigen::VectorXd& r,
                     double threshold, bool profile, std::atomic<int>& posture_solves) {
  const int data_rows = main.data_residuals();
  const JointState<double>* seed = s.solution.posture.status == SolverStatus::converged ? &s.solution.posture.q : nullptr;
  PostureMap pm(st, seed);
  const std::array<double, 5> ac = as_array(s.activations);
  Eigen::Vector3d zc;
  Eigen::Matrix<double, 3, 5> Z;
  const bool mapped = pm.map(ac, zc, &Z);
  posture_solves += pm.solves;
  if (!mapped) return false;
  const Eigen::MatrixXd Jd = J.topRows(data_rows);
  const Eigen::Matrix3d ZZ = Z * Z.transpose();
  const Eigen::MatrixXd J3 = (ZZ.ldlt().solve(Z * Jd.transpose())).transpose();  // J_d Zᵀ (Z Zᵀ)⁻¹
  if (!J3.allFinite()) return false;
  const int threads = thread_count(o);
  // The nodes: the minimum itself, and with profiles points along the drive's 95 % region.
  std::vector<DriveModel> models{drive_model(r.head(data_rows), J3, zc)};
  std::vector<std::array<double, 5>> starts{ac};
  std::vector<double> targets{0.5 * models[0].b.squaredNorm() + std::max(0.0, threshold - s.cost)};
  if (profile) {
    std::vector<std::vector<Eigen::Vector3d>> found(6);
    for_each_task(main, pristine, threads, 6, [&](int e, GlottisMisfit& own) {
      found[static_cast<std::size_t>(e)] = drive_region_nodes(own, zc, e / 2, e % 2 == 0 ? -1 : +1, threshold, box, o);
    });
    std::vector<Eigen::Vector3d> nodes;
    for (const auto& f : found) nodes.insert(nodes.end(), f.begin(), f.end());
    const int n = static_cast<int>(nodes.size());
    std::vector<DriveModel> nm(static_cast<std::size_t>(n));
    std::vector<std::array<double, 5>> na(static_cast<std::size_t>(n));
    std::vector<char> usable(static_cast<std::size_t>(n), 0);
    std::array<double, 5> centre{};
    for (std::size_t m = 0; m < 5; ++m) centre[m] = 0.5 * (o.lower[m] + o.upper[m]);
    for_each_task(main, pristine, threads, n, [&](int i, GlottisMisfit& own) {
      const auto iu = static_cast<std::size_t>(i);
      DriveMisfitCost f(own, true);
      std::vector<double> rv(static_cast<std::size_t>(data_rows)), jv(rv.size() * 3);
      const double* pz = nodes[iu].data();
      double* pj = jv.data();
      if (!f.Evaluate(&pz, rv.data(), &pj)) return;
      const Eigen::VectorXd rn = Eigen::Map<Eigen::VectorXd>(rv.data(), data_rows);
      const Eigen::MatrixXd Jn = Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>>(jv.data(), data_rows, 3);
      nm[iu] = drive_model(rn, Jn, nodes[iu]);
      PostureMap own_pm(st, seed, kMapRelaxations);
      double reached = 0;
      na[iu] = drive_fit(own_pm, nm[iu], ac, o, -1, kCentreWeight, centre, -1.0, reached);
      posture_solves += own_pm.solves;
      usable[iu] = 1;
    });
    for (int i = 0; i < n; ++i) {
      const auto iu = static_cast<std::size_t>(i);
      if (!usable[iu]) continue;
      models.push_back(nm[iu]);
      starts.push_back(na[iu]);
      targets.push_back(threshold - nm[iu].c_floor);  // ½|b + R(z − z_n)|² ≤ threshold − c₀
    }
  }
  const int nodes = static_cast<int>(models.size());
  const double family_target = 0.5 * models[0].b.squaredNorm() + kFamilyCost;
  // Tasks: the family's 10 ends at the minimum, then 10 profile ends per node.
  const int tasks = 10 + (profile ? 10 * nodes : 0);
  std::vector<double> ends(static_cast<std::size_t>(tasks), std::numeric_limits<double>::quiet_NaN());
  for_each_index(threads, tasks, [&](int e) {
    const int node = e < 10 ? 0 : (e - 10) / 10;
    const auto nu = static_cast<std::size_t>(node);
    const int j = (e % 10) / 2, side = e % 2 == 0 ? -1 : +1;
    const double target = e < 10 ? family_target : targets[nu];
    PostureMap own(st, seed);
    Eigen::Vector3d z0;
    // A node whose mapped activations do not reach its region (outside the reachable drive)
    // adds nothing.
    if (own.map(starts[nu], z0, nullptr) && 0.5 * (models[nu].b + models[nu].R * (z0 - models[nu].zc)).squaredNorm() <= target)
      ends[static_cast<std::size_t>(e)] = drive_profile_end(own, models[nu], starts[nu], j, side, target, o);
    posture_solves += own.solves;
  });
  for (std::size_t j = 0; j < 5; ++j) {
    s.family[j] = {ends[2 * j], ends[2 * j + 1]};
    if (!profile) continue;
    ActivationInterval iv{s.activations.muscle(static_cast<int>(j)), s.activations.muscle(static_cast<int>(j))};
    for (int node = 0; node < nodes; ++node) {
      const double lo = ends[static_cast<std::size_t>(10 + 10 * node + 2 * static_cast<int>(j))];
      const double hi = ends[static_cast<std::size_t>(10 + 10 * node + 2 * static_cast<int>(j) + 1)];
      if (std::isfinite(lo)) iv.lower = std::min(iv.lower, lo);
      if (std::isfinite(hi)) iv.upper = std::max(iv.upper, hi);
    }
    s.intervals[j] = iv;
  }
  if (profile) s.interval_method = IntervalMethod::profile;
  return true;
}

/// The reduced search's global stage (docs/inverse.md §10): the reachable drive from posture
/// solves at Halton points of the box and its corners; their costs from beam solves; local
/// fits in the drive from the lowest-cost ones that lie apart; each distinct minimum mapped to
/// activations (the member of its level set reached from the nearest sample, pulled toward the
/// box's centre). Returns the mapped activations, best drive first: the starts of the coupled
/// polish.
std::vector<std::vector<double>> drive_search(GlottisMisfit& main, const GlottisMisfit& pristine, const CoupledSettings& st,
                                              const FitOptions& o, FitResult& result, std::atomic<bool>& stop,
                                              std::atomic<int>& posture_solves, DriveBox& box,
                                              const std::function<bool(const std::string&)>& progress) {
  const int threads = thread_count(o);
  std::vector<std::array<double, 5>> a;
  for (int i = 0; i < o.starts * o.screening; ++i) {
    const std::array<double, 5> h = halton_point(i, 5);
    std::array<double, 5> p{};
    for (std::size_t m = 0; m < 5; ++m) p[m] = o.lower[m] + h[m] * (o.upper[m] - o.lower[m]);
    a.push_back(p);
  }
  for (int c = 0; c < 32; ++c) {
    std::array<double, 5> p{};
    for (std::size_t m = 0; m < 5; ++m) p[m] = (c >> m) & 1 ? o.upper[m] : o.lower[m];
    a.push_back(p);
  }
  int n = static_cast<int>(a.size());
  constexpr int kChunk = 16;  // samples per task, whatever the threads (the result must not depend on them)
  const int chunks = (n + kChunk - 1) / kChunk;
  std::vector<Eigen::Vector3d> z(static_cast<std::size_t>(n), Eigen::Vector3d::Zero());
  std::vector<char> ok(static_cast<std::size_t>(n), 0);
  std::vector<JointState<double>> joints(static_cast<std::size_t>(n));
  for_each_index(threads, chunks, [&](int c) {
    PostureMap pm(st);
    for (int i = c * kChunk; i < std::min(n, (c + 1) * kChunk); ++i) {
      const auto iu = static_cast<std::size_t>(i);
      ok[iu] = !stop && pm.map(a[iu], z[iu], nullptr);
      if (ok[iu]) joints[iu] = pm.joints();
    }
    posture_solves += pm.solves;
  });
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (int i = 0; i < n; ++i)
    if (ok[static_cast<std::size_t>(i)]) {
      lo = lo.cwiseMin(z[static_cast<std::size_t>(i)]);
      hi = hi.cwiseMax(z[static_cast<std::size_t>(i)]);
    }
  if (!(lo[0] < hi[0]) || !(lo[1] < hi[1])) return {};
  const Eigen::Vector3d span0 = hi - lo;
  lo.head<2>() -= 0.05 * span0.head<2>();  // a margin: the samples do not reach the set's edge
  hi.head<2>() += 0.05 * span0.head<2>();
  lo[2] = o.lower[4];
  hi[2] = o.upper[4];
  const Eigen::Vector3d span = hi - lo;
  box.lo = lo;
  box.hi = hi;
  // And Halton points of the drive's box itself (reachable or not): the posture's samples
  // crowd where the posture map is flat, and a valley of the drive's cost may lie between them.
  const int reachable = n;
  for (int i = 0; i < o.starts * o.screening * kDriveSamplesPerCandidate; ++i) {
    const std::array<double, 5> h = halton_point(i, 3);
    z.emplace_back(lo[0] + h[0] * span[0], lo[1] + h[1] * span[1], lo[2] + h[2] * span[2]);
    ok.push_back(1);
  }
  n = static_cast<int>(z.size());
  const int all_chunks = (n + kChunk - 1) / kChunk;
  std::vector<double> cost(static_cast<std::size_t>(n), std::numeric_limits<double>::infinity());
  for_each_task(main, pristine, threads, all_chunks, [&](int c, GlottisMisfit& own) {
    for (int i = c * kChunk; i < std::min(n, (c + 1) * kChunk); ++i) {
      if (stop || !ok[static_cast<std::size_t>(i)]) continue;
      const Eigen::Vector3d& zi = z[static_cast<std::size_t>(i)];
      Eigen::VectorXd r;
      if (own.evaluate_drive(BeamLoad{zi[0], zi[1], zi[2]}, r)) cost[static_cast<std::size_t>(i)] = 0.5 * r.squaredNorm();
    }
  });
  if (progress && !stop && !progress("reduced search: " + std::to_string(n) + " drives screened")) stop = true;
  std::vector<int> by_cost;
  for (int i = 0; i < n; ++i)
    if (std::isfinite(cost[static_cast<std::size_t>(i)])) by_cost.push_back(i);
  std::stable_sort(by_cost.begin(), by_cost.end(),
                   [&](int x, int y) { return cost[static_cast<std::size_t>(x)] < cost[static_cast<std::size_t>(y)]; });
  auto distance = [&](const Eigen::Vector3d& p, const Eigen::Vector3d& q) { return (p - q).cwiseAbs().cwiseQuotient(span).maxCoeff(); };
  std::vector<int> start;
  for (int i : by_cost) {
    if (static_cast<int>(start.size()) == o.starts * kDriveStartsPerStart) break;
    if (std::any_of(start.begin(), start.end(), [&](int s) {
          return distance(z[static_cast<std::size_t>(s)], z[static_cast<std::size_t>(i)]) < 0.1;
        }))
      continue;
    start.push_back(i);
  }
  const int ns = static_cast<int>(start.size());
  std::vector<DriveLocal> dl(static_cast<std::size_t>(ns));
  std::mutex mutex;
  int done = 0;
  for_each_task(main, pristine, threads, ns, [&](int i, GlottisMisfit& own) {
    if (stop) return;
    DriveLocal d = drive_local_fit(own, z[static_cast<std::size_t>(start[static_cast<std::size_t>(i)])], lo, hi, o);
    // On a bound of the drive (a_ta = 0 for a bowed glottis) Ceres' projected steps can stall:
    // refit in the other two coordinates with that one held there.
    for (int j = 0; j < 3 && std::isfinite(d.cost); ++j) {
      if (d.z[j] - lo[j] > 1e-9 * span[j] && hi[j] - d.z[j] > 1e-9 * span[j]) continue;
      const DriveLocal h = drive_held_fit(own, d.z, j, box, o, -1.0);
      if (!(h.cost < d.cost)) continue;
      DriveMisfitCost fc(own, true);
      std::vector<double> rv(static_cast<std::size_t>(own.data_residuals())), jv(rv.size() * 3);
      const double* pz = h.z.data();
      double* pj = jv.data();
      if (!fc.Evaluate(&pz, rv.data(), &pj)) continue;
      d.z = h.z;
      d.r = Eigen::Map<Eigen::VectorXd>(rv.data(), static_cast<Eigen::Index>(rv.size()));
      d.J3 = Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>>(jv.data(), static_cast<Eigen::Index>(rv.size()), 3);
      d.cost = 0.5 * d.r.squaredNorm();
    }
    std::lock_guard<std::mutex> lock(mutex);
    ++done;
    if (progress && !stop) {
      const std::string line = "drive start " + std::to_string(done) + "/" + std::to_string(ns) + ": " +
                               (d.converged ? "converged" : "not converged") + ", cost " + format_value(d.cost);
      if (!progress(line)) stop = true;
    }
    dl[static_cast<std::size_t>(i)] = std::move(d);
  });
  result.drive_starts = ns;
  std::vector<int> order;
  for (int i = 0; i < ns; ++i)
    if (std::isfinite(dl[static_cast<std::size_t>(i)].cost)) order.push_back(i);
  std::stable_sort(order.begin(), order.end(), [&](int x, int y) {
    return dl[static_cast<std::size_t>(x)].cost < dl[static_cast<std::size_t>(y)].cost;
  });
  std::vector<int> reps;
  for (int i : order) {
    const DriveLocal& d = dl[static_cast<std::size_t>(i)];
    const bool same = std::any_of(reps.begin(), reps.end(), [&](int q) {
      return distance(dl[static_cast<std::size_t>(q)].z, d.z) <= 1e-3;
    });
    if (!same) reps.push_back(i);
  }
  result.drive_minima = static_cast<int>(reps.size());
  if (reps.empty() && stop) {  // stopped before a drive fit finished: the best reachable sample screened
    const auto first = std::find_if(by_cost.begin(), by_cost.end(), [&](int i) { return i < reachable; });
    if (first == by_cost.end()) return {};
    return {std::vector<double>(a[static_cast<std::size_t>(*first)].begin(), a[static_cast<std::size_t>(*first)].end())};
  }
  // Per drive minimum up to kMapStarts mapped points (slots c · kMapStarts + k): the member of
  // its level set reached nearest, or, for a drive outside the reachable set (none reaches it),
  // every start's end: the reachable set's edge can hold several local minima of the cost.
  constexpr int kMapStarts = 4;
  const std::size_t slots = reps.size() * kMapStarts;
  std::vector<std::vector<double>> mapped(slots);
  std::vector<Eigen::Vector3d> mapped_z(slots, Eigen::Vector3d::Zero());
  std::vector<double> mapped_cost(slots, std::numeric_limits<double>::infinity());
  std::array<double, 5> centre{};
  for (std::size_t m = 0; m < 5; ++m) centre[m] = 0.5 * (o.lower[m] + o.upper[m]);
  std::vector<int> todo;
  auto map_one = [&](int c, GlottisMisfit& own) {
    const auto cu = static_cast<std::size_t>(c);
    const DriveLocal& d = dl[static_cast<std::size_t>(reps[cu])];
    const DriveModel dm = drive_model(d.r, d.J3, d.z);
    // From the samples nearest in the metric of (R3), and the box's centre (a start on the
    // box's corners can stall at the collision).
    std::vector<std::pair<double, int>> near;
    for (int i = 0; i < reachable; ++i)
      if (ok[static_cast<std::size_t>(i)]) near.emplace_back(dm.cost(z[static_cast<std::size_t>(i)]), i);
    const auto nearest = near.begin() + std::min<std::ptrdiff_t>(kMapStarts - 1, static_cast<std::ptrdiff_t>(near.size()));
    std::partial_sort(near.begin(), nearest, near.end());
    near.erase(nearest, near.end());
    near.emplace_back(0.0, -1);  // the centre
    std::vector<std::array<double, 5>> ends;
    std::vector<double> reached_at;
    int posture = 0;
    for (const auto& [unused, i] : near) {
      PostureMap pm(st, i >= 0 ? &joints[static_cast<std::size_t>(i)] : nullptr, kMapRelaxations);
      double reached = std::numeric_limits<double>::infinity();
      ends.push_back(drive_fit(pm, dm, i >= 0 ? a[static_cast<std::size_t>(i)] : centre, o, -1, kCentreWeight, centre, -1.0, reached));
      reached_at.push_back(reached);
      posture += pm.solves;
      if (reached <= kFamilyCost) {  // the drive is reached: its level set, one member is enough
        ends = {ends.back()};
        reached_at = {reached};
        break;
      }
    }
    PostureMap pm(st, nullptr, kMapRelaxations);
    for (std::size_t k = 0; k < ends.size(); ++k) {
      if (!std::isfinite(reached_at[k])) continue;
      const std::size_t slot = cu * kMapStarts + k;
      mapped[slot].assign(ends[k].begin(), ends[k].end());
      // The cost at the mapped activations: exact (one beam solve at their drive).
      Eigen::VectorXd r;
      if (!pm.map(ends[k], mapped_z[slot], nullptr)) continue;
      if (own.evaluate_drive(BeamLoad{mapped_z[slot][0], mapped_z[slot][1], mapped_z[slot][2]}, r))
        mapped_cost[slot] = 0.5 * r.squaredNorm();
      else if (stop)  // no more beam solves: ordered by the drive's cost (each is then solved once, coupled)
        mapped_cost[slot] = d.cost + reached_at[k];
    }
    posture_solves += posture + pm.solves;
  };
  std::vector<char> done_map(reps.size(), 0);
  for (int round = 0; round < 2 && !reps.empty(); ++round) {
    double floor = dl[static_cast<std::size_t>(reps.front())].cost;  // reps are by drive cost
    if (round == 1) {
      floor = std::numeric_limits<double>::infinity();
      for (double c : mapped_cost) floor = std::min(floor, c);
      if (!std::isfinite(floor)) break;
    }
    todo.clear();
    for (std::size_t c = 0; c < reps.size(); ++c)
      if (!done_map[c] && dl[static_cast<std::size_t>(reps[c])].cost <= floor + kPolishMargin) {
        todo.push_back(static_cast<int>(c));
        done_map[c] = 1;
      }
    for_each_task(main, pristine, threads, static_cast<int>(todo.size()),
                  [&](int t, GlottisMisfit& own) { map_one(todo[static_cast<std::size_t>(t)], own); });
  }
  // The polish's starts: the mapped points, lowest cost first, one per drive reached (those
  // whose drives agree to 1e-3 of the box are one), from drive minima within kPolishMargin of
  // the lowest mapped cost.
  std::vector<int> by_mapped;
  for (std::size_t c = 0; c < slots; ++c)
    if (std::isfinite(mapped_cost[c])) by_mapped.push_back(static_cast<int>(c));
  std::stable_sort(by_mapped.begin(), by_mapped.end(), [&](int x, int y) {
    return mapped_cost[static_cast<std::size_t>(x)] < mapped_cost[static_cast<std::size_t>(y)];
  });
  std::vector<std::vector<double>> out;
  std::vector<int> kept;
  for (int c : by_mapped) {
    const auto cu = static_cast<std::size_t>(c);
    // The drive minimum's cost bounds what the polish can reach from its mapped points: a
    // mapping that lands high (outside the reachable set, or short of its drive) is still
    // polished while its drive could beat the lowest mapped cost by kPolishMargin.
    if (dl[static_cast<std::size_t>(reps[cu / kMapStarts])].cost > mapped_cost[static_cast<std::size_t>(by_mapped.front())] + kPolishMargin)
      continue;
    if (std::any_of(kept.begin(), kept.end(), [&](int q) { return distance(mapped_z[static_cast<std::size_t>(q)], mapped_z[cu]) <= 1e-3; }))
      continue;
    kept.push_back(c);
    out.push_back(mapped[cu]);
  }
  result.drive_minima = static_cast<int>(reps.size());
  return out;
}

}  // namespace

FitResult fit_activations(const CoupledSettings& settings, const GlottisObservation& observation,
                          const FitOptions& options, const std::function<bool(const std::string&)>& progress) {
  const auto t0 = std::chrono::steady_clock::now();
  options.validate();
  GlottisMisfit main_misfit(settings, observation, options.parameters);  // validates the rest
  // The stop: asked for by the progress callback (its false) or by options.should_stop. The
  // copies that run the starts, the screening and the profiles refuse new solves once it is;
  // the main misfit, which describes the minima found, does not.
  auto stopped = std::make_shared<std::atomic<bool>>(false);
  std::function<bool()> user_stop = options.should_stop;
  auto stop_requested = [stopped, user_stop] {
    if (stopped->load()) return true;
    if (user_stop && user_stop()) stopped->store(true);
    return stopped->load();
  };
  GlottisMisfit pristine(main_misfit);  // has solved nothing: each task starts from it
  pristine.set_stop(stop_requested);
  // An observed x1 beyond the longest fold the bounds allow is bad input: the fold's end at the
  // corners of the box (the strain is monotone in each activation there), with 2 % margin.
  if (!observation.x1_m.empty()) {
    const int corners = 1 << static_cast<int>(options.parameters.free_muscles().size());
    std::vector<double> end(static_cast<std::size_t>(corners), 0.0);
    const std::vector<int> fm = options.parameters.free_muscles();
    for_each_task(main_misfit, pristine, thread_count(options), corners, [&](int c, GlottisMisfit& own) {
      std::vector<double> p;
      for (std::size_t j = 0; j < fm.size(); ++j) {
        const auto m = static_cast<std::size_t>(fm[j]);
        p.push_back((c >> j) & 1 ? options.upper[m] : options.lower[m]);
      }
      Eigen::VectorXd r;
      if (own.evaluate(p.data(), r, nullptr)) end[static_cast<std::size_t>(c)] = own.fold_end_x1_m();
    });
    const double longest = *std::max_element(end.begin(), end.end());
    for (std::size_t i = 0; i < observation.x1_m.size(); ++i)
      if (longest > 0 && observation.x1_m[i] > 1.02 * longest) {
        std::string field = "x1_m[";
        field += std::to_string(i);
        field += ']';
        throw InvalidInput(field, format_value(observation.x1_m[i]),
                           "[0, " + format_value(1.02 * longest) +
                               "] m (the fold's posterior end at its longest within the bounds, with 2 % margin)");
      }
  }
  FitResult result;
  result.free_muscles = main_misfit.free_muscles();
  const std::vector<int>& free = result.free_muscles;
  const int k = static_cast<int>(free.size());

  std::atomic<bool>& stop = *stopped;  // progress returned false, or should_stop true
  // The reduced search where it applies (docs/inverse.md §10), else the one in the activations.
  std::string note;
  if (!options.reduced_search) note = "the reduced search was switched off (FitOptions::reduced_search)";
  else if (settings.coupling != Coupling::one_way)
    note = "two-way coupling: the fold's load moves the posture, so the shape is not a function of (strain, theta_g, a_ta) alone";
  else if (k != 5) note = "fixed muscles: the reduced search needs all five activations free";
  else if (std::any_of(options.parameters.priors.begin(), options.parameters.priors.end(), [](const auto& p) { return p.has_value(); }))
    note = "priors on activations: the cost is not a function of the drive alone";
  std::atomic<int> posture_solves{0};
  DriveBox drive_box;
  std::vector<std::vector<double>> starts;
  if (note.empty()) {
    starts = drive_search(main_misfit, pristine, settings, options, result, stop, posture_solves, drive_box, progress);
    if (starts.empty() && !stop) note = "the reduced search found no reachable drive with a usable beam solve";
  }
  const bool reduced = note.empty();
  result.search = reduced ? "reduced" : "activations";
  result.search_note = note;
  // Candidates: Halton points in the box; with screening, `screening` per start, of which the
  // starts are the lowest-cost ones that lie apart (∞-distance ≥ 0.1 of the box; the rest by cost).
  const int candidates = reduced ? 0 : options.starts * options.screening;
  std::vector<std::vector<double>> points(static_cast<std::size_t>(candidates));
  for (int i = 0; i < candidates; ++i) {
    const std::array<double, 5> h = halton_point(i, k);
    for (int j = 0; j < k; ++j) {
      const auto m = static_cast<std::size_t>(free[static_cast<std::size_t>(j)]);
      points[static_cast<std::size_t>(i)].push_back(options.lower[m] + h[static_cast<std::size_t>(j)] * (options.upper[m] - options.lower[m]));
    }
  }
  if (reduced) {
    // starts: the drive's minima mapped to activations
  } else if (options.screening == 1 || options.starts >= candidates) {
    starts = points;
  } else {
    std::vector<double> cost(points.size(), std::numeric_limits<double>::infinity());
    std::mutex screen_mutex;
    for_each_task(main_misfit, pristine, thread_count(options), candidates, [&](int i, GlottisMisfit& own) {
      if (stop) return;
      if (progress && i % 256 == 0) {  // a line now and then, and the chance to stop
        std::lock_guard<std::mutex> lock(screen_mutex);
        if (!progress("screening candidate starts: " + std::to_string(i) + "/" + std::to_string(candidates))) stop = true;
      }
      Eigen::VectorXd r;
      if (own.evaluate(points[static_cast<std::size_t>(i)].data(), r, nullptr)) cost[static_cast<std::size_t>(i)] = 0.5 * r.squaredNorm();
    });
    std::vector<int> by_cost(points.size());
    for (std::size_t i = 0; i < by_cost.size(); ++i) by_cost[i] = static_cast<int>(i);
    std::stable_sort(by_cost.begin(), by_cost.end(), [&](int a, int b) { return cost[static_cast<std::size_t>(a)] < cost[static_cast<std::size_t>(b)]; });
    std::vector<bool> taken(points.size(), false);
    for (int i : by_cost) {
      if (static_cast<int>(starts.size()) == options.starts) break;
      const std::vector<double>& c = points[static_cast<std::size_t>(i)];
      auto distance = [&](const std::vector<double>& q) {  // ∞-norm in units of the box
        double d = 0;
        for (int j = 0; j < k; ++j) {
          const auto m = static_cast<std::size_t>(free[static_cast<std::size_t>(j)]);
          d = std::max(d, std::abs(q[static_cast<std::size_t>(j)] - c[static_cast<std::size_t>(j)]) / (options.upper[m] - options.lower[m]));
        }
        return d;
      };
      if (std::any_of(starts.begin(), starts.end(), [&](const std::vector<double>& q) { return distance(q) < 0.1; })) continue;
      starts.push_back(points[static_cast<std::size_t>(i)]);
      taken[static_cast<std::size_t>(i)] = true;
    }
    for (int i : by_cost)
      if (static_cast<int>(starts.size()) < options.starts && !taken[static_cast<std::size_t>(i)]) starts.push_back(points[static_cast<std::size_t>(i)]);
  }
  result.screening_evaluations = main_misfit.point_solves();

  std::vector<LocalSolution> local(starts.size());
  std::vector<bool> ran(starts.size(), false);
  std::mutex mutex;
  int done = 0;
  const int n_starts = static_cast<int>(starts.size());
  for_each_task(main_misfit, pristine, thread_count(options), n_starts, [&](int i, GlottisMisfit& own) {
    if (stop) return;
    LocalSolution s = local_fit(own, starts[static_cast<std::size_t>(i)], options);
    std::lock_guard<std::mutex> lock(mutex);
    local[static_cast<std::size_t>(i)] = std::move(s);
    ran[static_cast<std::size_t>(i)] = true;
    ++done;
    if (progress) {
      const LocalSolution& l = local[static_cast<std::size_t>(i)];
      const std::string line = "start " + std::to_string(done) + "/" + std::to_string(n_starts) +
                               (reduced ? " (a drive minimum, polished)" : "") + ": " +
                               (l.converged ? "converged" : "not converged") + ", cost " + format_value(l.cost) + " (" + l.message + ")";
      if (!progress(line)) stop = true;
    }
  });

  // Stopped in the reduced search: its minima so far are described where they were mapped, one
  // point solve each (no polish).
  int mapped_after_stop = 0;
  if (reduced && stop)
    for (std::size_t i = 0; i < starts.size(); ++i) {
      if (ran[i]) continue;
      LocalSolution l;
      l.p = starts[i];
      Eigen::VectorXd r;
      ++mapped_after_stop;
      if (main_misfit.evaluate(l.p.data(), r, nullptr)) {
        l.cost = 0.5 * r.squaredNorm();
        l.r = r.head(main_misfit.data_residuals());
      }
      l.message = "stopped: the reduced search's minimum as mapped, not polished";
      local[i] = std::move(l);
      ran[i] = true;
    }
  // Cluster the local solutions, lowest cost first.
  std::vector<int> order;
  for (std::size_t i = 0; i < local.size(); ++i) {
    if (!ran[i]) continue;
    ++result.starts;
    if (local[i].converged) ++result.starts_converged;
    if (std::isfinite(local[i].cost)) order.push_back(static_cast<int>(i));
  }
  const bool any_converged = result.starts_converged > 0;
  std::sort(order.begin(), order.end(), [&](int a, int b) { return local[static_cast<std::size_t>(a)].cost < local[static_cast<std::size_t>(b)].cost; });
  constexpr double kSameFit = 0.01;  // RMS difference of the data residuals [σ]
  std::vector<int> reps, counts;
  std::vector<std::vector<ActivationInterval>> families;
  for (int i : order) {
    const LocalSolution& l = local[static_cast<std::size_t>(i)];
    if (any_converged && !l.converged) continue;
    bool merged = false;
    for (std::size_t c = 0; c < reps.size() && !merged; ++c) {
      const LocalSolution& r = local[static_cast<std::size_t>(reps[c])];
      double d = 0;
      for (int j = 0; j < k; ++j) d = std::max(d, std::abs(l.p[static_cast<std::size_t>(j)] - r.p[static_cast<std::size_t>(j)]));
      // The same minimum, or one that explains the observation alike (the same fitted
      // residuals: a valley of undetermined combinations).
      const bool same_fit = l.r.size() > 0 && l.r.size() == r.r.size() &&
                            (l.r - r.r).norm() <= kSameFit * std::sqrt(static_cast<double>(l.r.size()));
      if (d <= options.cluster_tolerance || same_fit) {
        for (int j = 0; j < k; ++j) {
          auto& f = families[c][static_cast<std::size_t>(j)];
          f.lower = std::min(f.lower, l.p[static_cast<std::size_t>(j)]);
          f.upper = std::max(f.upper, l.p[static_cast<std::size_t>(j)]);
        }
        ++counts[c];
        merged = true;
      }
    }
    if (!merged) {
      reps.push_back(i);
      counts.push_back(1);
      std::vector<ActivationInterval> f;
      for (int j = 0; j < k; ++j) f.push_back({l.p[static_cast<std::size_t>(j)], l.p[static_cast<std::size_t>(j)]});
      families.push_back(f);
    }
  }
  const int start_solves = main_misfit.point_solves();
  for (std::size_t c = 0; c < reps.size(); ++c) {
    // Once stopped, the intervals are the linearised ones (the profiles take most of a fit).
    bool drive_family = false;
    DriveProfiler profiler;
    if (reduced)
      profiler = [&](FitSolution& sol, const Eigen::MatrixXd& J, const Eigen::VectorXd& r, double threshold, bool profile) {
        return drive_family = drive_intervals(main_misfit, pristine, settings, options, drive_box, sol, J, r, threshold,
                                              profile, posture_solves);
      };
    FitSolution s = describe(main_misfit, pristine, local[static_cast<std::size_t>(reps[c])], counts[c], options,
                             local[static_cast<std::size_t>(reps.front())].cost, c == 0, !stop, profiler);
    if (!drive_family)
      for (int m = 0; m < 5; ++m) s.family[static_cast<std::size_t>(m)] = {s.activations.muscle(m), s.activations.muscle(m)};
    for (int j = 0; j < k; ++j) {  // with the level set's extent (reduced search), the union
      auto& f = s.family[static_cast<std::size_t>(free[static_cast<std::size_t>(j)])];
      f.lower = std::min(f.lower, families[c][static_cast<std::size_t>(j)].lower);
      f.upper = std::max(f.upper, families[c][static_cast<std::size_t>(j)].upper);
    }
    result.solutions.push_back(std::move(s));
  }
  std::stable_sort(result.solutions.begin(), result.solutions.end(),
                   [](const FitSolution& a, const FitSolution& b) { return a.cost < b.cost; });
  // The 95 % set {cost ≤ best + 1.92} may hold several minima: the best's intervals are the
  // union of their profile intervals, and it says so.
  if (result.solutions.size() > 1 && result.solutions.front().interval_method == IntervalMethod::profile) {
    FitSolution& b = result.solutions.front();
    int others = 0;
    std::string which;
    for (std::size_t i = 1; i < result.solutions.size(); ++i) {
      const FitSolution& o = result.solutions[i];
      if (o.interval_method != IntervalMethod::profile || o.cost > b.cost + kProfileThreshold95) continue;
      ++others;
      which += (which.empty() ? "" : "; ") + std::string("#") + std::to_string(i + 1) + " (cost " + format_value(o.cost) +
               ", " + to_string(o.pattern) + ")";
      for (int m : free) {
        auto& iv = b.intervals[static_cast<std::size_t>(m)];
        iv.lower = std::min(iv.lower, o.intervals[static_cast<std::size_t>(m)].lower);
        iv.upper = std::max(iv.upper, o.intervals[static_cast<std::size_t>(m)].upper);
      }
    }
    if (others > 0)
      b.warnings.push_back(std::to_string(others) + " other minim" + (others == 1 ? "um lies" : "a lie") +
                           " within the 95 % threshold (cost + 1.92) of this one: " + which +
                           "; the intervals are the union of their profiles, and the identifiability is local to each");
  }

  result.evaluations = main_misfit.point_solves();
  result.beam_solves = main_misfit.beam_solves();
  result.posture_solves = posture_solves;
  result.interval_evaluations = result.evaluations - start_solves;
  result.sensitivity_evaluations = main_misfit.sensitivity_evaluations();
  result.solve_seconds = main_misfit.solve_seconds();
  result.sensitivity_seconds = main_misfit.sensitivity_seconds();
  // Once stopped, the solves of the running tasks and those describing the minima found.
  result.evaluations_after_stop = main_misfit.solves_after_stop() + (stop ? result.interval_evaluations + mapped_after_stop : 0);
  if (stop) {
    result.status = SolverStatus::interrupted;
    result.message = "stopped after " + std::to_string(result.starts) + " of " + std::to_string(n_starts) + " starts";
  } else if (any_converged) {
    result.status = SolverStatus::converged;
    result.message = std::to_string(result.starts_converged) + " of " + std::to_string(result.starts) +
                     " starts converged to " + std::to_string(result.solutions.size()) + " distinct minim" +
                     (result.solutions.size() == 1 ? "um" : "a");
  } else {
    result.status = SolverStatus::max_iterations;
    result.message = "no start converged (" + std::to_string(result.starts) + " starts); " +
                     (result.solutions.empty() ? "no usable point" : "the best points reached are reported") +
                     (order.empty() ? "" : ": " + local[static_cast<std::size_t>(order.front())].message);
  }
  result.seconds = seconds_since(t0);
  return result;
}

}  // namespace vfbeam
