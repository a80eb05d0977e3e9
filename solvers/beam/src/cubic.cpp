#include "vfbeam/solvers/beam/cubic.hpp"

#include <algorithm>
#include <cmath>

namespace vfbeam {
namespace {

/// Critical points of the cubic inside (0, 1), ascending; returns how many (0–2).
int critical_points(const Cubic& c, double out[2]) {
  // c'(x) = c1 + 2 c2 x + 3 c3 x²
  const double a = 3.0 * c.c3, b = 2.0 * c.c2, k = c.c1;
  int n = 0;
  double r[2];
  const double scale = std::abs(a) + std::abs(b) + std::abs(k);
  if (scale == 0.0) return 0;
  if (std::abs(a) <= 1e-14 * scale) {
    if (b != 0.0) r[n++] = -k / b;
  } else {
    const double disc = b * b - 4.0 * a * k;
    if (disc > 0.0) {
      const double q = -0.5 * (b + std::copysign(std::sqrt(disc), b));
      r[n++] = q / a;
      if (q != 0.0) r[n++] = k / q;
    } else if (disc == 0.0) {
      r[n++] = -b / (2.0 * a);
    }
  }
  int m = 0;
  for (int i = 0; i < n; ++i)
    if (r[i] > 0.0 && r[i] < 1.0) out[m++] = r[i];
  if (m == 2 && out[0] > out[1]) std::swap(out[0], out[1]);
  if (m == 2 && out[0] == out[1]) m = 1;
  return m;
}

/// Zero of a monotone cubic on [lo, hi] with f(lo), f(hi) of opposite signs.
double bracketed_zero(const Cubic& c, double lo, double hi, double flo) {
  double x = 0.5 * (lo + hi);
  for (int it = 0; it < 100; ++it) {
    const double fx = c(x);
    if (fx == 0.0) return x;
    if ((fx < 0.0) == (flo < 0.0)) { lo = x; flo = fx; } else { hi = x; }
    const double d = c.derivative(x);
    double next = (d != 0.0) ? x - fx / d : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (std::abs(next - x) <= 4e-16 * std::max(1.0, std::abs(x)) || hi - lo <= 4e-16) return next;
    x = next;
  }
  return x;
}

}  // namespace

SignPieces sign_pieces(const Cubic& c) {
  double crit[2];
  const int nc = critical_points(c, crit);
  double knots[4];
  int nk = 0;
  knots[nk++] = 0.0;
  for (int i = 0; i < nc; ++i) knots[nk++] = crit[i];
  knots[nk++] = 1.0;

  SignPieces p;
  p.t[p.count++] = 0.0;
  double fa = c(knots[0]);
  for (int i = 0; i + 1 < nk; ++i) {
    const double fb = c(knots[i + 1]);
    if ((fa < 0.0 && fb > 0.0) || (fa > 0.0 && fb < 0.0)) {
      const double z = bracketed_zero(c, knots[i], knots[i + 1], fa);
      if (z > p.t[p.count - 1] && z < 1.0) p.t[p.count++] = z;
    }
    fa = fb;
  }
  p.t[p.count++] = 1.0;
  return p;
}

double max_on_unit_interval(const Cubic& c) {
  double crit[2];
  const int nc = critical_points(c, crit);
  double m = std::max(c(0.0), c(1.0));
  for (int i = 0; i < nc; ++i) m = std::max(m, c(crit[i]));
  return m;
}

}  // namespace vfbeam
