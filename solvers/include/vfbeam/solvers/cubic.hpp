#pragma once
/// \file cubic.hpp
/// Helpers for the exact contact integral: a cubic on the reference element ξ ∈ [0, 1] and
/// its sign pieces.
#include <array>

namespace vfbeam {

/// c0 + c1 ξ + c2 ξ² + c3 ξ³.
struct Cubic {
  double c0 = 0, c1 = 0, c2 = 0, c3 = 0;
  double operator()(double x) const { return c0 + x * (c1 + x * (c2 + x * c3)); }
  double derivative(double x) const { return c1 + x * (2.0 * c2 + 3.0 * x * c3); }
};

/// Breakpoints 0 = t_0 < t_1 < … < t_m = 1 such that the cubic has one sign on each
/// (t_k, t_{k+1}): the real zeros in (0, 1), found on monotone sub-intervals (between the
/// critical points) by safeguarded Newton–bisection to machine precision. Returns m + 1.
struct SignPieces {
  std::array<double, 5> t{};
  int count = 0;  ///< number of breakpoints (pieces = count − 1)
};
SignPieces sign_pieces(const Cubic& c);

/// Largest value of the cubic on [0, 1] (at an end point or a critical point).
double max_on_unit_interval(const Cubic& c);

/// Gauss–Legendre rule with 4 points on [0, 1] (exact for degree ≤ 7).
struct Gauss4 {
  static constexpr std::array<double, 4> x{0.0694318442029737, 0.3300094782075719,
                                           0.6699905217924281, 0.9305681557970263};
  static constexpr std::array<double, 4> w{0.1739274225687269, 0.3260725774312731,
                                           0.3260725774312731, 0.1739274225687269};
};

}  // namespace vfbeam
