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

}  // namespace

ProfileGlottis::ProfileGlottis(std::vector<double> z, std::vector<double> g, double xi_c, AreaRule rule)
    : z_(std::move(z)), g_(std::move(g)), xi_c_(xi_c), rule_(rule) {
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
}

ProfileGeometry ProfileGlottis::evaluate(const BodyCoverParameters& p, double x_u, double x_l, double eta) const {
  const double L = length_m();
  const double s_u = x_u - mean_u_, s_l = x_l - mean_l_;
  const double c = xi_c_ / L;  // slope of the lower profile's extra convergence
  double pos_u = 0, pos_l = 0, con_u = 0, con_l = 0, spr_u = 0, spr_l = 0, pos_min = 0;
  for (std::size_t k = 0; k + 1 < z_.size(); ++k) {
    const double h = z_[k + 1] - z_[k];
    const double u0 = s_u + g_[k], u1 = s_u + g_[k + 1];
    const double l0 = s_l + g_[k] + c * z_[k], l1 = s_l + g_[k + 1] + c * z_[k + 1];
    const SegmentIntegrals iu = segment(u0, u1, h, eta), il = segment(l0, l1, h, eta);
    pos_u += iu.positive;
    pos_l += il.positive;
    con_u += iu.contact;
    con_l += il.contact;
    spr_u += iu.spring;
    spr_l += il.spring;
    if (rule_ == AreaRule::pointwise_minimum) {
      // min(w_u, w_l) is linear on each side of the point where the two profiles cross.
      const double d0 = u0 - l0, d1 = u1 - l1;
      if ((d0 <= 0) == (d1 <= 0) || d0 == d1) {
        pos_min += positive_part(std::min(u0, l0), std::min(u1, l1), h);
      } else {
        const double t = d0 / (d0 - d1);
        const double wm = u0 + t * (u1 - u0);  // both profiles meet there
        pos_min += positive_part(std::min(u0, l0), wm, t * h) + positive_part(wm, std::min(u1, l1), (1 - t) * h);
      }
    }
  }
  ProfileGeometry r;
  TbcmGeometry& g = r.geometry;
  g.delta_u_m = g_.back() - g_.front();
  g.delta_l_m = g.delta_u_m + xi_c_;
  g.alpha_u = std::clamp(con_u / L, 0.0, 1.0);
  g.alpha_l = std::clamp(con_l / L, 0.0, 1.0);
  g.a_u_m2 = 2.0 * pos_u;
  g.a_l_m2 = 2.0 * pos_l;
  g.a_m_m2 = rule_ == AreaRule::pointwise_minimum ? 2.0 * pos_min : std::max(0.0, std::min(g.a_u_m2, g.a_l_m2));
  g.contact_area_m2 = p.L_g_m * (p.T_u_m * g.alpha_u + p.T_l_m * g.alpha_l);
  r.collision_u_m = spr_u / L;
  r.collision_l_m = spr_l / L;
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
