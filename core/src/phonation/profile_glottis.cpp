#include "vfbeam/core/phonation/profile_glottis.hpp"

#include <algorithm>
#include <cmath>

#include "vfbeam/core/invalid_input.hpp"

namespace vfbeam::phonation {

namespace {

/// Integrals over one linear segment of length h with end values w0, w1.
struct SegmentIntegrals {
  double positive = 0;   ///< ∫ max(0, w) dz
  double contact = 0;    ///< length where w < 0
  double spring = 0;     ///< ∫_{w<0} (w + η w³) dz
};

/// ∫ (w + η w³) over a piece of length l where w runs linearly from a to b (both ≤ 0).
inline double spring_piece(double a, double b, double l, double eta) {
  return l * (0.5 * (a + b) + eta * 0.25 * (a + b) * (a * a + b * b));
}

inline SegmentIntegrals segment(double w0, double w1, double h, double eta) {
  SegmentIntegrals r;
  if (w0 >= 0 && w1 >= 0) {
    r.positive = 0.5 * (w0 + w1) * h;
  } else if (w0 <= 0 && w1 <= 0) {
    if (w0 < 0 || w1 < 0) {
      r.contact = h;
      r.spring = spring_piece(w0, w1, h, eta);
    }
  } else {
    const double t = w0 / (w0 - w1);  // the zero crossing, as a fraction of the segment
    if (w0 > 0) {
      r.positive = 0.5 * w0 * t * h;
      r.contact = (1 - t) * h;
      r.spring = spring_piece(0.0, w1, (1 - t) * h, eta);
    } else {
      r.positive = 0.5 * w1 * (1 - t) * h;
      r.contact = t * h;
      r.spring = spring_piece(w0, 0.0, t * h, eta);
    }
  }
  return r;
}

/// ∫ max(0, w) over a segment (the positive part only).
inline double positive_part(double w0, double w1, double h) {
  if (w0 >= 0 && w1 >= 0) return 0.5 * (w0 + w1) * h;
  if (w0 <= 0 && w1 <= 0) return 0.0;
  const double t = w0 / (w0 - w1);
  return w0 > 0 ? 0.5 * w0 * t * h : 0.5 * w1 * (1 - t) * h;
}

/// Chebyshev points of the first kind on (−1, 1), cos((2j + 1)π/10), and their barycentric
/// weights (−1)^j sin((2j + 1)π/10). They are interior: a flat segment (g equal at both ends)
/// makes the contact length jump at the interval's end s = −g, where a sample would be wrong
/// for the whole interval.
constexpr std::array<double, 5> kNodes{0.95105651629515357, 0.58778525229247313, 0.0, -0.58778525229247313,
                                       -0.95105651629515357};
constexpr std::array<double, 5> kWeights{0.30901699437494742, -0.80901699437494742, 1.0, -0.80901699437494742,
                                         0.30901699437494742};

/// The three integrals of one mass at shift s by the sweep over the segments.
void sweep(const std::vector<double>& z, const std::vector<double>& g, double s, double eta, double& pos,
           double& con, double& spr) {
  pos = con = spr = 0;
  for (std::size_t k = 0; k + 1 < z.size(); ++k) {
    const SegmentIntegrals r = segment(s + g[k], s + g[k + 1], z[k + 1] - z[k], eta);
    pos += r.positive;
    con += r.contact;
    spr += r.spring;
  }
}

}  // namespace

ProfileGlottis::ShiftTable::ShiftTable(const std::vector<double>& z, const std::vector<double>& g, double eta) {
  breaks_.reserve(g.size());
  for (double v : g) breaks_.push_back(-v);
  std::sort(breaks_.begin(), breaks_.end());
  breaks_.erase(std::unique(breaks_.begin(), breaks_.end()), breaks_.end());
  const double span = std::max(1e-3, breaks_.back() - breaks_.front());
  intervals_.resize(breaks_.size() + 1);
  for (std::size_t j = 0; j < intervals_.size(); ++j) {
    // The unbounded ends: the topology (all closed, all open) holds to ±∞, so any interval
    // there represents the polynomial; it is taken one profile span wide.
    const double lo = j == 0 ? breaks_.front() - span : breaks_[j - 1];
    const double hi = j == breaks_.size() ? breaks_.back() + span : breaks_[j];
    Interval& iv = intervals_[j];
    iv.mid = 0.5 * (lo + hi);
    iv.half = 0.5 * (hi - lo);
    for (std::size_t n = 0; n < 5; ++n)
      sweep(z, g, iv.mid + iv.half * kNodes[n], eta, iv.positive[n], iv.contact[n], iv.spring[n]);
  }
}

void ProfileGlottis::ShiftTable::evaluate(double s, double& pos, double& con, double& spr) const {
  const auto j = static_cast<std::size_t>(std::upper_bound(breaks_.begin(), breaks_.end(), s) - breaks_.begin());
  const Interval& iv = intervals_[j];
  const double t = (s - iv.mid) / iv.half;
  double num_p = 0, num_c = 0, num_s = 0, den = 0;
  for (std::size_t n = 0; n < 5; ++n) {
    const double d = t - kNodes[n];
    if (d == 0.0) {
      pos = iv.positive[n];
      con = iv.contact[n];
      spr = iv.spring[n];
      return;
    }
    const double w = kWeights[n] / d;
    num_p += w * iv.positive[n];
    num_c += w * iv.contact[n];
    num_s += w * iv.spring[n];
    den += w;
  }
  pos = num_p / den;
  con = num_c / den;
  spr = num_s / den;
}

ProfileGlottis::ProfileGlottis(std::vector<double> z, std::vector<double> g, double xi_c, AreaRule rule, double eta,
                               bool tabulate)
    : z_(std::move(z)), g_(std::move(g)), xi_c_(xi_c), rule_(rule), eta_(eta), tabulated_(tabulate) {
  if (z_.size() < 2 || z_.size() != g_.size())
    throw InvalidInput("profile", "needs at least 2 points and as many half-gaps as grid points");
  if (z_.front() != 0.0) throw InvalidInput("profile", "the grid must start at z = 0 (the anterior commissure)");
  for (std::size_t k = 0; k < z_.size(); ++k) {
    if (!std::isfinite(z_[k]) || !std::isfinite(g_[k])) throw InvalidInput("profile", "non-finite value at point " + std::to_string(k));
    if (k > 0 && !(z_[k] > z_[k - 1])) throw InvalidInput("profile", "the grid must increase strictly");
  }
  if (!std::isfinite(xi_c_)) throw InvalidInput("profile", "non-finite xi_c");
  double s = 0;
  for (std::size_t k = 0; k + 1 < z_.size(); ++k) s += 0.5 * (g_[k] + g_[k + 1]) * (z_[k + 1] - z_[k]);
  mean_u_ = s / length_m();
  mean_l_ = mean_u_ + 0.5 * xi_c_;
  if (!std::isfinite(eta_) || eta_ < 0) throw InvalidInput("profile", "eta_col must be finite and >= 0");
  g_lower_.resize(g_.size());
  for (std::size_t k = 0; k < g_.size(); ++k) g_lower_[k] = g_[k] + xi_c_ * z_[k] / length_m();
  if (tabulated_) {
    upper_ = ShiftTable(z_, g_, eta_);
    lower_ = ShiftTable(z_, g_lower_, eta_);
  }
}

double ProfileGlottis::pointwise_min_area(double s_u, double s_l) const {
  const double c = xi_c_ / length_m();
  double pos_min = 0;
  for (std::size_t k = 0; k + 1 < z_.size(); ++k) {
    const double h = z_[k + 1] - z_[k];
    const double u0 = s_u + g_[k], u1 = s_u + g_[k + 1];
    const double l0 = s_l + g_[k] + c * z_[k], l1 = s_l + g_[k + 1] + c * z_[k + 1];
    const double d0 = u0 - l0, d1 = u1 - l1;
    if ((d0 <= 0) == (d1 <= 0) || d0 == d1) {
      pos_min += positive_part(std::min(u0, l0), std::min(u1, l1), h);
    } else {
      const double t = d0 / (d0 - d1);
      const double wm = u0 + t * (u1 - u0);
      pos_min += positive_part(std::min(u0, l0), wm, t * h) + positive_part(wm, std::min(u1, l1), (1 - t) * h);
    }
  }
  return 2.0 * pos_min;
}

ProfileGeometry ProfileGlottis::evaluate(const BodyCoverParameters& p, double x_u, double x_l, double eta) const {
  if (!tabulated_ || eta != eta_) return evaluate_exact(p, x_u, x_l, eta);
  const double s_u = x_u - mean_u_, s_l = x_l - mean_l_;
  MassIntegrals u, l;
  upper_.evaluate(s_u, u.positive, u.contact, u.spring);
  lower_.evaluate(s_l, l.positive, l.contact, l.spring);
  // Outside the band 0 < s_u − s_l < ξ_c one profile lies inside the other: a_m = min(a_u, a_l).
  return assemble(p, s_u, s_l, u, l, s_u - s_l > 0.0 && s_u - s_l < xi_c_);
}

ProfileGeometry ProfileGlottis::evaluate_exact(const BodyCoverParameters& p, double x_u, double x_l, double eta) const {
  const double s_u = x_u - mean_u_, s_l = x_l - mean_l_;
  MassIntegrals u, l;
  sweep(z_, g_, s_u, eta, u.positive, u.contact, u.spring);
  sweep(z_, g_lower_, s_l, eta, l.positive, l.contact, l.spring);
  return assemble(p, s_u, s_l, u, l, true);
}

ProfileGeometry ProfileGlottis::assemble(const BodyCoverParameters& p, double s_u, double s_l, const MassIntegrals& u,
                                         const MassIntegrals& l, bool sweep_minimum) const {
  const double L = length_m();
  ProfileGeometry r;
  TbcmGeometry& g = r.geometry;
  g.delta_u_m = g_.back() - g_.front();
  g.delta_l_m = g.delta_u_m + xi_c_;
  g.alpha_u = std::clamp(u.contact / L, 0.0, 1.0);
  g.alpha_l = std::clamp(l.contact / L, 0.0, 1.0);
  g.a_u_m2 = std::max(0.0, 2.0 * u.positive);
  g.a_l_m2 = std::max(0.0, 2.0 * l.positive);
  if (rule_ == AreaRule::pointwise_minimum && sweep_minimum)
    g.a_m_m2 = pointwise_min_area(s_u, s_l);
  else
    g.a_m_m2 = std::max(0.0, std::min(g.a_u_m2, g.a_l_m2));
  g.contact_area_m2 = p.L_g_m * (p.T_u_m * g.alpha_u + p.T_l_m * g.alpha_l);
  r.collision_u_m = std::min(0.0, u.spring / L);
  r.collision_l_m = std::min(0.0, l.spring / L);
  return r;
}

ProfileGlottis straight_profile(const BodyCoverParameters& p, int points, AreaRule rule) {
  std::vector<double> z(static_cast<std::size_t>(points)), g(z.size());
  for (int k = 0; k < points; ++k) {
    const double f = static_cast<double>(k) / (points - 1);
    z[static_cast<std::size_t>(k)] = p.L_g_m * f;
    g[static_cast<std::size_t>(k)] = std::max(0.0, p.xi02_m) * f;
  }
  return ProfileGlottis(z, g, tbcm_delta_lower(p) - tbcm_delta_upper(p), rule);
}

}  // namespace vfbeam::phonation
