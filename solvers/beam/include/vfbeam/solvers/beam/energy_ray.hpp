#pragma once
/// \file energy_ray.hpp
/// The energy Π of a HermiteBeam restricted to the ray u + α du of a Newton line search,
///   φ(α) = Π(u + α du) = Π(u) + α s_K + ½ α² duᵀ K du + ½ K_col (C(α) − C(0)),
///   C(α) = ∫ (g_u + α w_du)₊² dx,
/// with g_u the overlap w_h − x tan θ_G of u, w_du the interpolant of du and
/// s_K = (K u − F)·du = R(u)·du − K_col ∫ (g_u)₊ w_du dx. The overlap along the ray is, on every
/// element, a cubic in ξ that is linear in α: φ and φ' take one pass over the elements that
/// can touch the midline for α ∈ [0, 1], with the contact integral split at the cubic's zeros as
/// in HermiteBeam (exact), and without assembling a residual.
#include <vector>

#include <Eigen/Core>

#include "vfbeam/solvers/beam/cubic.hpp"
#include "vfbeam/solvers/beam/hermite_beam.hpp"

namespace vfbeam {

class EnergyRay {
public:
  /// φ(α) and its derivative φ'(α) = R(u + α du)·du [J].
  struct Point {
    double phi = 0, dphi = 0;
  };

  /// The ray from u along du of the beam's current problem, given Π(u) = pi [J] and the
  /// directional derivative R(u)·du = slope [J].
  void set(const HermiteBeam& beam, const Eigen::VectorXd& u, const Eigen::VectorXd& du, double pi, double slope);
  /// φ at α ∈ [0, 1] (outside, the elements left out by set may be missing from the contact).
  Point operator()(double alpha) const;

private:
  struct Element {
    Cubic g;  ///< overlap of u on the element, in ξ ∈ [0, 1] [m]
    Cubic d;  ///< deflection of du on the element [m per unit α]
  };
  std::vector<Element> elements_;  // only those whose overlap can be > 0 for α ∈ [0, 1]
  double h_ = 0, K_col_ = 0;
  double pi0_ = 0, slope_K_ = 0, curvature_K_ = 0, contact0_ = 0;  // Π(u), s_K, duᵀKdu, C(0)
  /// C(α) and C'(α)/2 = ∫ g₊ w_du dx [m³].
  void contact(double alpha, double& c, double& dc_half) const;
};

}  // namespace vfbeam
