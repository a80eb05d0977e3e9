#include "drive_search.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <mutex>
#include <utility>

#include "drive_level_set.hpp"
#include "fit_tasks.hpp"
#include "posture_map.hpp"
#include "vfbeam/core/invalid_input.hpp"

namespace vfbeam::fit_detail {

namespace {

/// The reduced search screens starts × screening × this Halton points of the drive's box (1024
/// at the defaults) and runs starts × kDriveStartsPerStart local fits in the drive (64): a
/// valley of the drive's cost can be narrow in θ_G (the README's hourglass has one at
/// θ_G ≈ 0.025 rad beside another at 0.12), and beam solves are cheap.
constexpr int kDriveSamplesPerCandidate = 16;
/// Relaxations allowed to the posture map of one representative's search (R4), near the vocal
/// processes' collision; the profiles' maps refuse such points instead.
constexpr int kDriveStartsPerStart = 4;
/// Drive minima whose mapped activations cost more than this above the lowest mapped one are
/// not polished (nor reported): five times the 95 % threshold, far beyond any interval [-].
constexpr double kPolishMargin = 5 * kProfileThreshold95;

}  // namespace

/// The reduced search's global stage (docs/inverse.md §10): the reachable drive from posture
/// solves at Halton points of the box and its corners; their costs from beam solves; local
/// fits in the drive from the lowest-cost ones that lie apart; each distinct minimum mapped to
/// activations (the member of its level set reached from the nearest sample, pulled toward the
/// box's centre). Returns the mapped activations, best drive first: the starts of the coupled
/// polish.
std::vector<std::vector<double>> drive_search(GlottisMisfit& main, const GlottisMisfit& pristine, const CoupledSettings& st,
                                              const FitOptions& o, FitResult& result, std::atomic<bool>& stop,
                                              PostureCounts& posture_solves, DriveBox& box,
                                              const ProgressCallback& progress) {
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
    posture_solves += pm;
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
  if (progress && !stop &&
      !progress(Progress{static_cast<std::size_t>(n), static_cast<std::size_t>(n), std::nan(""),
                         "reduced search: " + std::to_string(n) + " drives screened"}))
    stop = true;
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
      if (!progress(Progress{static_cast<std::size_t>(done), static_cast<std::size_t>(ns), std::nan(""), line})) stop = true;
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
    for (const auto& [unused, i] : near) {
      PostureMap pm(st, i >= 0 ? &joints[static_cast<std::size_t>(i)] : nullptr, kMapRelaxations);
      double reached = std::numeric_limits<double>::infinity();
      ends.push_back(drive_fit(pm, dm, i >= 0 ? a[static_cast<std::size_t>(i)] : centre, o, -1, kCentreWeight, centre, -1.0, reached));
      reached_at.push_back(reached);
      posture_solves += pm;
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
    posture_solves += pm;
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

}  // namespace vfbeam::fit_detail
