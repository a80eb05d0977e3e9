#pragma once
/// \file glottal_frame.hpp
/// The observation operator of the coupled model: the fold's material points in the paper's
/// glottal frame (x1 along the glottis from the anterior commissure, x2 the half-gap, both in
/// metres; docs/beam.md §9) and the half-gap at given x1 (docs/inverse.md §3), with their exact gradients with
/// respect to a CoupledProblem's state. The fit's misfit and the boundaries' indicator
/// derivatives use it.
#include <vector>

#include <Eigen/Core>

namespace vfbeam {

class CoupledProblem;

/// A material point of the fold in the glottal frame: its coordinates x1, x2 [m], their
/// derivatives along the fold dx1/dx, dx2/dx [-], and (when asked) their gradients with respect
/// to the state [m per unit of each unknown].
struct GlottalFramePoint {
  double x1_m = 0, x2_m = 0, dx1_dx = 0, dx2_dx = 0;
  Eigen::VectorXd grad_x1, grad_x2;
};

/// The glottal frame of a CoupledProblem's states. It holds a reference to the problem (whose
/// beam it sets up for the state's load, as the problem's own calls do): one at a time, on the
/// problem's thread.
class GlottalFrame {
public:
  explicit GlottalFrame(CoupledProblem& problem) : p_(problem) {}

  /// The material point of element e at ξ ∈ [0, 1] at state x and λ:
  /// x1 = x cos θ_G + w sin θ_G, x2 = x sin θ_G − w cos θ_G at x = (e + ξ) h, h = L0 (1 + ε̄)/N
  /// (docs/beam.md §9); with `gradients`, through θ_G and ε̄ (posture) and the beam unknowns
  /// of element e.
  void point(const Eigen::VectorXd& x, double lambda, int e, double xi, GlottalFramePoint& p, bool gradients);

  /// The model's half-gap x2 [m] at the glottal-frame positions x1_m [m] (each ≥ 0) at state x
  /// and λ, by interpolation on the fold's profile: the material point with that x1 is found on
  /// the deformed fold, and x2 taken there. Posterior to the fold's end (the vocal process) the
  /// half-gap continues along the end's tangent (C¹ in x1 and in the state). With `grad` (size
  /// m × the problem's size()): the gradient of each half-gap with respect to the state at fixed
  /// x1, exact (the material point moves with the state: ∂x2 − (dx2/dx)/(dx1/dx) ∂x1).
  /// `beyond_end` (optional) counts the positions posterior to the fold's end.
  void half_gaps_at(const Eigen::VectorXd& x, double lambda, const std::vector<double>& x1_m, Eigen::VectorXd& gap_m,
                    Eigen::MatrixXd* grad = nullptr, int* beyond_end = nullptr);

  /// Gradient of the pattern sample k's half-gap (BeamSolution::pattern_gap_m[k]) with respect
  /// to the state, at state x and λ [m per unit of each unknown]: through θ_G and ε̄ (posture)
  /// and the beam unknowns of its element.
  void sample_gap_gradient(const Eigen::VectorXd& x, double lambda, int k, Eigen::VectorXd& grad);

private:
  CoupledProblem& p_;
  /// What a point needs of a state beyond its element: the beam set up for it, the frame's
  /// angle, and the gradients of h, Φ_e and θ_G in the joints.
  struct Context;
  Context context(const Eigen::VectorXd& x, double lambda, bool gradients);
  void point_in(const Context& c, const Eigen::VectorXd& x, int e, double xi, GlottalFramePoint& p) const;
  /// The end's tangent slope s = dx2/dx1 = tan(θ_G − atan w'(L)) and (with c.gradients) its
  /// state gradient.
  double end_slope_in(const Context& c, const Eigen::VectorXd& x, Eigen::VectorXd* grad) const;
};

}  // namespace vfbeam
