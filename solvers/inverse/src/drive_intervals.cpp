#include "drive_intervals.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include <Eigen/Cholesky>

#include "drive_level_set.hpp"
#include "fit_tasks.hpp"
#include "interval_end_check.hpp"
#include "posture_map.hpp"

namespace vfbeam::fit_detail {

namespace {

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

}  // namespace

/// The reduced search's intervals and family of a described minimum at activations s.activations
/// (docs/inverse.md §10, eqs. R3–R6): J₃ = J_d Z⁺ from the coupled sensitivities J_d and the
/// posture's dz/da = Z; the family and a profile by drive_profile_end on the linearisation
/// there; with profiles, the same about nodes along the drive's 95 % region (its exact profiles
/// in each drive coordinate, beam solves), each linearised there, the intervals being the union.
/// False when the posture map fails at the minimum.
bool drive_intervals(GlottisMisfit& main, const GlottisMisfit& pristine, const CoupledSettings& st, const FitOptions& o,
                     const DriveBox& box, FitSolution& s, const Eigen::MatrixXd& J, const Eigen::VectorXd& r,
                     double threshold, bool profile, PostureCounts& posture_solves, EndCheckCounts& checks,
                     const ReachWhenReady& reach_when_ready, const std::array<ActivationInterval, 5>* merged,
                     const GateLane* lane) {
  const int data_rows = main.data_residuals();
  const JointState<double>* seed = s.solution.posture.status == SolverStatus::converged ? &s.solution.posture.q : nullptr;
  PostureMap pm(st, seed);
  const std::array<double, 5> ac = as_array(s.activations);
  Eigen::Vector3d zc;
  Eigen::Matrix<double, 3, 5> Z;
  bool mapped = false;
  {
    GateSlot slot(lane);
    mapped = pm.map(ac, zc, &Z);
  }
  posture_solves += pm;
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
    }, lane);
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
      posture_solves += own_pm;
      usable[iu] = 1;
    }, lane);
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
  // Tasks: the family's 10 ends at the minimum, then with profiles one per end of the union
  // (activation j, side): the nodes' profiles in turn, the node whose representative lies
  // farthest toward the side first, each node's end sought only beyond the farthest end so far
  // (the bound tried first, as for a single profile; where the profile is inside neither there
  // nor at the bound, the node cannot widen the union unless its set in a_j has a gap there).
  const int tasks = 10 + (profile ? 10 : 0);
  std::vector<double> ends(static_cast<std::size_t>(tasks), std::numeric_limits<double>::quiet_NaN());
  std::array<int, 10> from{};  // the node whose profile gave each end (−1: the minimum's own value)
  from.fill(-1);
  // A node whose mapped activations do not reach its region (outside the reachable drive) adds
  // nothing.
  auto reaches = [&](PostureMap& pm, std::size_t nu, double target) {
    Eigen::Vector3d z0;
    return pm.map(starts[nu], z0, nullptr) && 0.5 * (models[nu].b + models[nu].R * (z0 - models[nu].zc)).squaredNorm() <= target;
  };
  for_each_index(threads, tasks, [&](int e) {
    const int j = (e % 10) / 2, side = e % 2 == 0 ? -1 : +1;
    const auto ju = static_cast<std::size_t>(j), eu = static_cast<std::size_t>(e);
    if (e < 10) {
      PostureMap own(st, seed);
      if (reaches(own, 0, family_target)) ends[eu] = drive_profile_end(own, models[0], starts[0], j, side, family_target, o);
      posture_solves += own;
      return;
    }
    std::vector<int> order;
    for (int n = 0; n < nodes; ++n)
      if (std::isfinite(starts[static_cast<std::size_t>(n)][ju])) order.push_back(n);
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
      return side * starts[static_cast<std::size_t>(a)][ju] > side * starts[static_cast<std::size_t>(b)][ju];
    });
    double farthest = ac[ju];
    const double bound = side > 0 ? o.upper[ju] : o.lower[ju];
    for (int node : order) {
      if (std::abs(bound - farthest) < 1e-9) break;  // at the bound: no node can widen it
      const auto nu = static_cast<std::size_t>(node);
      PostureMap own(st, seed);
      if (reaches(own, nu, targets[nu])) {
        const bool beyond = side * (farthest - starts[nu][ju]) > 0;
        const double end = drive_profile_end(own, models[nu], starts[nu], j, side, targets[nu], o, nullptr,
                                             beyond ? &farthest : nullptr);
        if (std::isfinite(end) && side * (end - farthest) > 0) {
          farthest = end;
          from[static_cast<std::size_t>(e - 10)] = node;
        }
      }
      posture_solves += own;
    }
    ends[eu] = farthest;
  }, lane);
  for (std::size_t j = 0; j < 5; ++j) {
    s.family[j] = {ends[2 * j], ends[2 * j + 1]};
    if (profile) s.intervals[j] = {ends[10 + 2 * j], ends[10 + 2 * j + 1]};
  }
  if (profile) s.interval_method = IntervalMethod::profile;
  if (profile && o.check_interval_ends) {
    // Each end by coupled constrained fits (docs/inverse.md §10, "Checked ends"), one task per
    // end on its own copy of the misfit.
    const std::array<ActivationInterval, 5>* reach = reach_when_ready ? reach_when_ready() : nullptr;
    std::vector<int> todo;
    for (int e = 0; e < 10; ++e) {
      const ActivationInterval& iv = s.intervals[static_cast<std::size_t>(e / 2)];
      const bool within_reach = reach && (e % 2 == 0 ? iv.lower >= (*reach)[static_cast<std::size_t>(e / 2)].lower
                                                     : iv.upper <= (*reach)[static_cast<std::size_t>(e / 2)].upper);
      if (from[static_cast<std::size_t>(e)] >= 0 && !within_reach) todo.push_back(e);
    }
    std::vector<EndCheck> checked(todo.size());
    for_each_task(main, pristine, threads, static_cast<int>(todo.size()), [&](int t, GlottisMisfit& own) {
      const int e = todo[static_cast<std::size_t>(t)], j = e / 2, side = e % 2 == 0 ? -1 : +1;
      const auto ju = static_cast<std::size_t>(j), nu = static_cast<std::size_t>(from[static_cast<std::size_t>(e)]);
      const double end = side < 0 ? s.intervals[ju].lower : s.intervals[ju].upper;
      ActivationInterval keep = s.family[ju];  // what the end must hold: the family, the merged fits
      if (merged) keep = {std::min(keep.lower, (*merged)[ju].lower), std::max(keep.upper, (*merged)[ju].upper)};
      checked[static_cast<std::size_t>(t)] =
          check_interval_end(own, st, seed, o, ac, j, side, end, models[nu], starts[nu], threshold, keep, posture_solves);
    }, lane);
    for (std::size_t t = 0; t < todo.size(); ++t) {
      const int e = todo[t];
      auto& iv = s.intervals[static_cast<std::size_t>(e / 2)];
      double& end = e % 2 == 0 ? iv.lower : iv.upper;
      ++checks.checked;
      checks.moved += checked[t].end != end ? 1 : 0;
      end = checked[t].end;
      checks.fits += checked[t].fits;
    }
  }
  return true;
}

}  // namespace vfbeam::fit_detail
