#include "vfbeam/solvers/beam/beam_solution.hpp"

#include <algorithm>
#include <cmath>

#include "vfbeam/core/invalid_input.hpp"
#include "vfbeam/core/plausible_strain.hpp"
#include "vfbeam/solvers/beam/cubic.hpp"

namespace vfbeam {
namespace {

struct Local {
  double w, dw, d2w;
};

/// The Hermite interpolant on one element (HermiteBeam::deflection_cubic) with its first two
/// derivatives in x: w' = dw/dξ / h, w'' = d²w/dξ² / h².
struct ElementCubic {
  Cubic w;
  double inv_h;
  ElementCubic(const HermiteBeam& beam, const Eigen::VectorXd& u, int e)
      : w(beam.deflection_cubic(beam.element_dofs(u, e))), inv_h(1.0 / beam.element_size_m()) {}
  Local at(double xi) const {
    return {w(xi), w.derivative(xi) * inv_h, (2.0 * w.c2 + 6.0 * xi * w.c3) * inv_h * inv_h};
  }
};

/// cos θ_G and sin θ_G of a beam, computed once per post-processing.
struct Frame {
  double t, c, sn;
  explicit Frame(const HermiteBeam& beam) : t(beam.tan_theta_g()) {
    const double th = std::atan(t);
    c = std::cos(th);
    sn = std::sin(th);
  }
};

BeamPoint make_point(const HermiteBeam& beam, const Frame& f, const SectionProperties& s, double x, Local l) {
  const double t = f.t, c = f.c, sn = f.sn;
  BeamPoint p;
  p.x_m = x;
  p.w_m = l.w;
  p.dw = l.dw;
  p.d2w_per_m = l.d2w;
  p.Mc_N_m = s.mu_c_N_m2 * l.d2w + s.Mc0_N_m;
  const double g = l.w - x * t;
  p.q_N_per_m = g > 0 ? beam.contact_stiffness() * g : 0.0;
  p.x1_m = x * c + l.w * sn;
  p.x2_m = x * sn - l.w * c;
  return p;
}

}  // namespace

double curvature_tolerance_per_m(double length_m) { return 8.0 * 1e-7 / (length_m * length_m); }

namespace {
BeamPoint evaluate_in_frame(const HermiteBeam& beam, const Frame& f, const SectionProperties& s,
                            const Eigen::VectorXd& u, double x) {
  const double h = beam.element_size_m();
  int e = static_cast<int>(std::floor(x / h));
  e = std::clamp(e, 0, beam.elements() - 1);
  const double xi = std::clamp(x / h - e, 0.0, 1.0);
  return make_point(beam, f, s, x, ElementCubic(beam, u, e).at(xi));
}
}  // namespace

void NodalFields::resize(Eigen::Index n) {
  for (Eigen::VectorXd* c : {&x_m, &w_m, &dw, &d2w_per_m, &Mc_N_m, &q_N_per_m, &x1_m, &x2_m}) c->resize(n);
}

BeamPoint NodalFields::at(Eigen::Index k) const {
  return {x_m[k], w_m[k], dw[k], d2w_per_m[k], Mc_N_m[k], q_N_per_m[k], x1_m[k], x2_m[k]};
}

void NodalFields::set(Eigen::Index k, const BeamPoint& p) {
  x_m[k] = p.x_m;
  w_m[k] = p.w_m;
  dw[k] = p.dw;
  d2w_per_m[k] = p.d2w_per_m;
  Mc_N_m[k] = p.Mc_N_m;
  q_N_per_m[k] = p.q_N_per_m;
  x1_m[k] = p.x1_m;
  x2_m[k] = p.x2_m;
}

BeamPoint evaluate_at(const HermiteBeam& beam, const SectionProperties& s, const Eigen::VectorXd& u,
                      double x) {
  return evaluate_in_frame(beam, Frame(beam), s, u, x);
}

BeamSolution postprocess(const HermiteBeam& beam, const SectionProperties& s,
                         const Eigen::VectorXd& u, const PatternOptions& po, int profile_points) {
  BeamSolution sol;
  const int N = beam.elements();
  const double h = beam.element_size_m(), L = beam.length_m();
  sol.contact = beam.contact_measures(u);
  const HermiteBeam::SupportReactions reactions = beam.support_reactions(u);
  sol.anterior_reaction_N = reactions.anterior_N;
  sol.posterior_reaction_N = reactions.posterior_N;
  const Frame frame(beam);

  std::vector<ElementCubic> cubic;
  cubic.reserve(N);
  for (int e = 0; e < N; ++e) cubic.emplace_back(beam, u, e);

  // Nodes: w'' is the mean of the two element limits, and so is w' for Timoshenko (where the
  // nodal unknown is the rotation φ and w' jumps by the elements' shear strains).
  const bool rotation_is_slope = beam.theory() == BeamTheory::euler_bernoulli;
  sol.nodes.resize(N + 1);
  for (int k = 0; k <= N; ++k) {
    const double x = (k == N) ? L : k * h;
    double d1 = 0.0, d2 = 0.0;
    int cnt = 0;
    if (k > 0) { const Local l = cubic[k - 1].at(1.0); d1 += l.dw; d2 += l.d2w; ++cnt; }
    if (k < N) { const Local l = cubic[k].at(0.0); d1 += l.dw; d2 += l.d2w; ++cnt; }
    const Local l{beam.nodal_w(u, k), rotation_is_slope ? beam.nodal_slope(u, k) : d1 / cnt, d2 / cnt};
    sol.nodes.set(k, make_point(beam, frame, s, x, l));
  }
  sol.anterior_slope = sol.nodes.dw[0];
  sol.max_abs_slope = sol.nodes.dw.cwiseAbs().maxCoeff();
  if (sol.max_abs_slope > kSmallDeflectionSlopeBound)
    sol.warnings.push_back("the largest slope |w'| = " + format_value(sol.max_abs_slope) + " exceeds " +
                           format_value(kSmallDeflectionSlopeBound) +
                           ": the small-deflection assumption of the model (the paper's assumption 6) does not hold, "
                           "so the shape is outside the model's validity");
  if (std::string w = implausible_strain_warning(s.strain); !w.empty()) sol.warnings.push_back(std::move(w));
  sol.posterior_gap_m = sol.nodes.x2_m[N];

  // Pattern samples: nodes and element midpoints; curvature samples: element ends + midpoint.
  std::vector<double> ss, gg, d2;
  std::vector<bool> contact_flags;
  ss.reserve(2 * N + 1);
  gg.reserve(2 * N + 1);
  d2.reserve(3 * N);
  contact_flags.reserve(3 * N);
  for (int e = 0; e < N; ++e) {
    for (double xi : {0.0, 0.5, 1.0}) {
      const Local l = cubic[e].at(xi);
      const double x = (e + xi) * h;
      const double x2 = x * frame.sn - l.w * frame.c;  // as make_point
      if (xi < 1.0 || e == N - 1) {
        ss.push_back((e + xi) / N);
        gg.push_back(x2);
      }
      d2.push_back(l.d2w);
      contact_flags.push_back(x2 <= po.closure_threshold_m);  // closed counts as contact
    }
  }
  ss.back() = 1.0;
  sol.max_gap_m = *std::max_element(gg.begin(), gg.end());
  sol.pattern = classify_pattern(ss, gg, po);
  sol.pattern_s = std::move(ss);
  sol.pattern_gap_m = std::move(gg);
  sol.curvature = classify_curvature(d2, contact_flags, curvature_tolerance_per_m(L));

  // Gap area between the two folds, projected on the medial plane: 2 ∫ max(x2, 0) max(dx1, 0)
  // with dx1 = (cos θ + w' sin θ) dx and x2 = −cos θ (w − x tan θ): exact (Gauss on the pieces
  // where w − x tan θ < 0) whenever the fold is a graph over x1 (dx1 > 0, small deflections).
  const double c = frame.c, sn = frame.sn;
  double area = 0.0;
  for (int e = 0; e < N; ++e) {
    const ElementCubic& we = cubic[e];
    const Cubic g = beam.overlap_cubic(we.w, e);  // w − x tan θ_G on the element
    const SignPieces pc = sign_pieces(g);
    for (int k = 0; k + 1 < pc.count; ++k) {
      const double a = pc.t[k], b = pc.t[k + 1];
      if (b <= a || g(0.5 * (a + b)) >= 0.0) continue;
      double sum = 0.0;
      for (int q = 0; q < 4; ++q) {
        const double xi = a + (b - a) * Gauss4::x[q];
        const double dw = we.at(xi).dw;
        sum += Gauss4::w[q] * (-c * g(xi)) * std::max(0.0, c + dw * sn);
      }
      area += sum * (b - a) * h;
    }
  }
  sol.gap_area_m2 = 2.0 * area;

  // Gap profile at s = 0, 1/(n−1), …, 1.
  const int np = std::max(2, profile_points);
  sol.profile_s.resize(np);
  sol.profile_gap_m.resize(np);
  for (int i = 0; i < np; ++i) {
    const double sv = static_cast<double>(i) / (np - 1);
    sol.profile_s[i] = sv;
    sol.profile_gap_m[i] = evaluate_in_frame(beam, frame, s, u, sv * L).x2_m;
  }
  return sol;
}

}  // namespace vfbeam
