#pragma once
/// \file interval_end_check.hpp
/// (private to solvers/inverse) The coupled check of a reduced-search profile interval's end
/// (docs/inverse.md §10, "Checked ends"): the end found on the drive's linearised cost (R5, R6)
/// is tried by coupled constrained fits (that activation held there, the other four fitted),
/// and moved back toward the minimum only as far as such fits show the cost above the
/// threshold.
#include <array>
#include <atomic>

#include "drive_level_set.hpp"
#include "posture_map.hpp"
#include "vfbeam/solvers/inverse/glottis_fit.hpp"

namespace vfbeam::fit_detail {

/// Bisections between the last point found inside and the first found outside when an end moves.
constexpr int kEndBisections = 4;
/// Points tried from the old end toward the minimum, at 1/4, 2/4, 3/4 of the way, before the
/// bisections: the end moves to the outermost crossing found on that grid.
constexpr int kEndWalk = 3;
/// Steps a verified end (inside) short of its bound takes outward to the first point shown
/// outside: ½, 1, 2, 4, 8, 16 times its distance from the minimum.
constexpr int kEndOutwardSteps = 6;
/// Halton points of the other four activations screened for a third start where the first two fail.
constexpr int kEndSamples = 16;
/// A point counts as outside an interval only where every constrained fit there stays above
/// the threshold by more than this (½ χ²₁(0.95) again): a local fit's cost is an upper bound of
/// the constrained minimum and can stop well above it (on a draw of the adductors' end point,
/// 0.4 above it, crawling along a curved valley), and an end moved inward past a point within
/// the threshold would exclude it.
constexpr double kOutsideMargin = kProfileThreshold95;

struct EndCheck {
  double end = 0;         ///< the end after the check [-]
  bool verified = false;  ///< a constrained coupled fit at the old end reached the threshold
  int fits = 0;           ///< constrained coupled fits run
};

/// The check of the end `end` of activation j on `side` (−1 lower, +1 upper) of a minimum at
/// activations `ac` (all five free): whether the least coupled cost with a_j held at v, the
/// others fitted, is within `threshold` + kOutsideMargin ("inside" below; local_fit, stopped
/// once there), from two starts: the minimiser of the
/// linearised drive cost `model` (R5 about the node that gave the end) with a_j held at v
/// reached from `representative` (that node's representative), and the nearest point found
/// inside with a_j set to v (first the minimum itself); where both stay above the
/// margin, a third from the best drive among kEndSamples Halton points and the 16
/// corners of the other four activations' box (posture and beam solves). At the old end inside:
/// verified. Else the bound is tried from the screened start alone (the end
/// moving there when it is inside: the profile need not rise monotonically toward it), then the points 1/4, 2/4, 3/4 of the way
/// back to ac_j until one is inside, then kEndBisections bisections; the end becomes the innermost
/// point shown outside (never inside `keep`, the extent the end must hold: the family). A
/// verified end short of its bound is tried at the bound (the end moving there when it is
/// inside), else the end becomes the first point shown outside at kEndOutwardSteps steps of
/// ½, 1, 2, … times its distance from the minimum beyond it (the linearised profile can stop short where the drive's cost is far
/// from linear, as at the vocal processes' collision, and an end inside is not the end).
EndCheck check_interval_end(GlottisMisfit& m, const CoupledSettings& st, const JointState<double>* seed,
                            const FitOptions& o, const std::array<double, 5>& ac, int j, int side, double end,
                            const DriveModel& model, const std::array<double, 5>& representative, double threshold,
                            const ActivationInterval& keep, PostureCounts& posture_solves);

}  // namespace vfbeam::fit_detail
