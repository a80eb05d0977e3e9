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

/// The cubic's Bernstein coefficients on [0, 1]: its values there lie within their range, and
/// those of a convex combination of cubics are the same combination of theirs.
inline std::array<double, 4> bernstein(const Cubic& c) {
  const double b0 = c.c0, b1 = c.c0 + c.c1 / 3.0, b3 = c.c0 + c.c1 + c.c2 + c.c3;
  const double b2 = b3 - (c.c1 + 2.0 * c.c2 + 3.0 * c.c3) / 3.0;
  return {b0, b1, b2, b3};
}
/// Every Bernstein coefficient ≤ 0: the cubic is ≤ 0 on [0, 1] (a cheap, sufficient test).
inline bool bernstein_nonpositive(const std::array<double, 4>& b) {
  return b[0] <= 0.0 && b[1] <= 0.0 && b[2] <= 0.0 && b[3] <= 0.0;
}

/// Calls visit(a, b) for each piece (a, b) of [0, 1] on which the cubic is positive: none when
/// its Bernstein coefficients are all ≤ 0, the whole interval when all are > 0 (what
/// sign_pieces would give), otherwise the positive pieces of sign_pieces.
template <class Visit>
void for_each_positive_piece(const Cubic& g, Visit&& visit) {
  const std::array<double, 4> b = bernstein(g);
  if (bernstein_nonpositive(b)) return;
  if (b[0] > 0.0 && b[1] > 0.0 && b[2] > 0.0 && b[3] > 0.0) {
    visit(0.0, 1.0);
    return;
  }
  const SignPieces p = sign_pieces(g);
  for (int k = 0; k + 1 < p.count; ++k) {
    const double pa = p.t[k], pb = p.t[k + 1];
    if (pb <= pa || g(0.5 * (pa + pb)) <= 0.0) continue;
    visit(pa, pb);
  }
}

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
