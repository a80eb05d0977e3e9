#include "interval_end_check.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "coupled_local_fit.hpp"
#include "posture_map.hpp"

namespace vfbeam::fit_detail {

namespace {

/// The activations with a_j = v whose drive fits best among kEndSamples Halton points of the
/// other four activations' box and its 16 corners: each a posture solve (the relaxation allowed
/// kMapRelaxations times) and a beam solve at its drive. Empty when none could be evaluated.
std::vector<double> screened_start(GlottisMisfit& m, const CoupledSettings& st, const JointState<double>* seed,
                                   const FitOptions& o, int j, double v, PostureCounts& posture_solves) {
  const auto ju = static_cast<std::size_t>(j);
  PostureMap pm(st, seed, kMapRelaxations);
  std::vector<double> best;
  double best_cost = std::numeric_limits<double>::infinity();
  for (int i = 0; i < kEndSamples + 16; ++i) {
    const std::array<double, 5> h = halton_point(i, 4);
    std::array<double, 5> a{};
    for (std::size_t k = 0, d = 0; k < 5; ++k) {
      if (k == ju) {
        a[k] = v;
        continue;
      }
      const double f = i < kEndSamples ? h[d] : (((i - kEndSamples) >> d) & 1 ? 1.0 : 0.0);
      a[k] = o.lower[k] + f * (o.upper[k] - o.lower[k]);
      ++d;
    }
    Eigen::Vector3d z;
    Eigen::VectorXd r;
    if (!pm.map(a, z, nullptr) || !m.evaluate_drive(BeamLoad{z[0], z[1], z[2]}, r)) continue;
    if (0.5 * r.squaredNorm() < best_cost) {
      best_cost = 0.5 * r.squaredNorm();
      best.assign(a.begin(), a.end());
    }
  }
  posture_solves += pm;
  return best;
}

}  // namespace

EndCheck check_interval_end(GlottisMisfit& m, const CoupledSettings& st, const JointState<double>* seed,
                            const FitOptions& o, const std::array<double, 5>& ac, int j, int side, double end,
                            const DriveModel& model, const std::array<double, 5>& representative, double threshold,
                            const ActivationInterval& keep, PostureCounts& posture_solves) {
  const auto ju = static_cast<std::size_t>(j);
  EndCheck out;
  out.end = end;
  PostureMap pm(st, seed, kMapRelaxations);
  const double bound = side > 0 ? o.upper[ju] : o.lower[ju];
  // Inside: a constrained fit within the threshold plus the margin (not shown outside).
  const double inside_cost = threshold + kOutsideMargin;
  std::vector<double> inside(ac.begin(), ac.end());  // the nearest point found inside
  // One constrained fit from start p (empty: no start): inside when it reaches inside_cost.
  auto fit_from = [&](const std::vector<double>& p) {
    if (p.empty()) return false;
    ++out.fits;
    const LocalSolution l = local_fit(m, p, o, j, inside_cost);
    if (!(l.cost <= inside_cost)) return false;
    inside = l.p;
    return true;
  };
  auto screened = [&](double v) { return screened_start(m, st, seed, o, j, v, posture_solves); };
  // Whether the least coupled cost with a_j held at v is inside (the point reached then becomes
  // `inside`); `screened_only`: from the screened start alone (a second valley, away from the
  // region's).
  auto within = [&](double v, bool screened_only = false) {
    if (screened_only) return fit_from(screened(v));
    // First the point the linearised cost puts lowest (most often inside already: one solve).
    std::array<double, 5> a0 = representative;
    a0[ju] = v;
    double reached = 0;
    const std::array<double, 5> a = drive_fit(pm, model, a0, o, j, 0.0, {}, -1.0, reached);
    if (std::isfinite(reached) && fit_from(std::vector<double>(a.begin(), a.end()))) return true;
    std::vector<double> near = inside;
    near[ju] = v;
    if (fit_from(near)) return true;
    // Both failed at the bound: a third start, the best of the others' box screened on the
    // drive (at the vocal processes' collision the local fits from the first two stall).
    return std::abs(v - bound) <= 1e-12 && fit_from(screened(v));
  };
  const double centre = ac[ju];
  // An end short of `keep` (the family, the merged fits: all within the threshold) starts from
  // keep's end, inside by construction.
  const bool short_of_keep = side > 0 ? end < keep.upper : end > keep.lower;
  if (short_of_keep) end = side > 0 ? keep.upper : keep.lower;
  out.end = end;
  if (short_of_keep || std::abs(end - centre) < 1e-9 || within(end)) {
    out.verified = true;
    // Further out: the bound (the linearised profile may stop short where the drive's cost
    // is far from linear, as at the vocal processes' collision); else the end, inside, is not
    // where the interval ends: it becomes the first point shown outside at steps of ½, 1, 2, 4,
    // … times its distance from the minimum beyond it (the bound, shown outside, when all
    // kEndOutwardSteps are inside or the steps reach it).
    if (std::abs(bound - end) > 1e-9) {
      if (within(bound)) {
        out.end = bound;
      } else {
        out.end = bound;
        const double unit = std::max(std::abs(end - centre), 1e-3 * std::abs(o.upper[ju] - o.lower[ju]));
        double step = 0.5 * unit;
        for (int k = 0; k < kEndOutwardSteps; ++k, step *= 2.0) {
          const double v = end + (side > 0 ? step : -step);
          if (side > 0 ? v >= bound : v <= bound) break;
          if (!within(v)) {
            out.end = v;
            break;
          }
        }
      }
    }
    posture_solves += pm;
    return out;
  }
  // The bound first, from the screened start (the others' fits stayed above the threshold at
  // the end already): the profile need not rise monotonically toward it (a second valley of
  // the cost at a corner of the box), and an end that reaches it holds everything.
  if (std::abs(bound - end) > 1e-9 && within(bound, true)) {
    out.end = bound;
    posture_solves += pm;
    return out;
  }
  double in = centre, outside = end;
  for (int i = 1; i <= kEndWalk; ++i) {
    const double v = end + (centre - end) * i / (kEndWalk + 1);
    if (within(v)) {
      in = v;
      break;
    }
    outside = v;
  }
  for (int it = 0; it < kEndBisections; ++it) {
    const double mid = 0.5 * (in + outside);
    if (within(mid)) in = mid;
    else outside = mid;
  }
  // The family's members share the minimum's drive (to kFamilyCost): the end never moves inside it.
  out.end = side > 0 ? std::max(outside, keep.upper) : std::min(outside, keep.lower);
  posture_solves += pm;
  return out;
}

}  // namespace vfbeam::fit_detail
