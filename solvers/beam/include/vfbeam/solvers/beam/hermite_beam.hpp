#pragma once
/// \file hermite_beam.hpp
/// The composite vocal-fold beam discretised with cubic Hermite elements on a uniform mesh
/// of the deformed length L (weak form of eq. BeamEqn with eqs. ContactModel,
/// ZeroDisplacementBCs, PosteriorMomentBC and AnteriorMomentBC or its simplified form).
///
/// Unknowns: nodal deflection w_k [m] and section rotation φ_k [-] at nodes k = 0..N
/// (φ = w' for Euler–Bernoulli); w_0 = w_N = 0 are eliminated, leaving 2N free unknowns
/// ordered (φ_0, w_1, φ_1, …, w_{N−1}, φ_{N−1}, φ_N).
/// The discrete problem is the minimiser of the convex energy of docs/variants.md §1
///   Π(u) = ½ uᵀ K u − Fᵀ u + ½ K_col ∫ (w_h − x tan θ_G)₊² dx,
/// where K holds the bending stiffness, the anterior spring K_r, and the refinements of
/// docs/variants.md §1.1–1.3: shear ½ ∫ S (w' − φ)² dx (Timoshenko), the Winkler
/// foundation ½ k_f ∫ w_h² dx and the posterior spring ½ K_p φ(L)² (all absent in the
/// paper's model). Euler–Bernoulli elements are the cubic Hermite elements; Timoshenko
/// elements are the interdependent interpolation elements (IIE) of Friedman & Kosmatka (1993):
/// cubic w and quadratic φ with Φ_e-dependent Hermite-type shape functions (Φ_e = 12 μ_c/(S h²)),
/// exact for the load-free equations and free of shear locking (Φ_e → 0 gives the Hermite
/// element). The contact and the foundation act on the same interpolant w_h,
/// whose contact integral is evaluated exactly: each element is split at the zeros of
/// w_h − x tan θ_G and a 4-point Gauss rule is used on each piece.
#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "vfbeam/core/beam_parameters.hpp"
#include "vfbeam/core/section.hpp"
#include "vfbeam/solvers/beam/cubic.hpp"

namespace vfbeam {

enum class AnteriorCondition {
  full,        ///< eq. (AnteriorMomentBC): M_c(0) = −K_r (θ_G − w'(0) − θ0)
  simplified,  ///< eq. (AnteriorMomentBCSimplified): M_c(0) = −K_r (θ_G − θ0)
};
const char* to_string(AnteriorCondition c);

/// Contact state of one evaluation.
struct ContactMeasures {
  double contact_length_m = 0.0;  ///< measure of {x : w − x tan θ_G > 0} [m]
  double contact_force_N = 0.0;   ///< ∫ q dx [N]
  double max_overlap_m = 0.0;     ///< max (w − x tan θ_G)₊ [m]
  int elements_in_contact = 0;
};

/// Derivatives of the residual R(u) at fixed u with respect to the scalars set_problem takes
/// from the section and the load (each a vector of the size of u, force rows in N and slope
/// rows in N·m per unit of the scalar).
struct ResidualSensitivity {
  Eigen::VectorXd d_length;     ///< ∂R/∂L [per m]: the mesh h = L/N, stiffness and contact
  Eigen::VectorXd d_mu;         ///< ∂R/∂μ_c [per N·m²]
  Eigen::VectorXd d_tan_theta;  ///< ∂R/∂(tan θ_G): the contact gap only
  Eigen::VectorXd d_Mc0;        ///< ∂R/∂M_c,0 [per N·m]
  Eigen::VectorXd d_Mr;         ///< ∂R/∂M̃_r [per N·m]
  Eigen::VectorXd d_shear;      ///< ∂R/∂S [per N] (0 for Euler–Bernoulli)
  /// The same derivatives of the posterior reaction R_L (support_reactions) [N per unit];
  /// R_L does not depend on M_c,0 or M̃_r.
  struct Reaction {
    double d_length = 0, d_mu = 0, d_shear = 0, d_tan_theta = 0;
  } reaction;
};

/// The finest mesh accepted (HermiteBeam, CoupledSettings::elements). The round-off floor of the residual grows like N⁴
/// (the stiffness's condition number); with the paper's data the hourglass case
/// (ε̄ = 0, θ_G = 0.1, a_ta = 0.5) keeps its gap area to 2e-7 relative at 20,000 elements,
/// to 5e-5 at 30,000, and loses 5e-3 at 50,000, where a solution at the floor is no longer
/// accurate to 1e-3 of the gap.
inline constexpr int kMaxBeamElements = 20000;

class HermiteBeam {
public:
  /// \param elements number of elements N in [1, kMaxBeamElements]
  HermiteBeam(int elements, AnteriorCondition anterior);

  /// Set the physical data for parameters and load: the section (compute_section, eq.
  /// McSimplified's μ_c and M_c,0, the length L = L0 (1 + ε̄), the induced moments), the mesh
  /// size h = L/N, the loads and θ_G. The sparsity pattern is unchanged, so a symbolic
  /// factorisation stays valid. Throws InvalidInput for bad parameters or load.
  void set_problem(const BeamParameters& params, const BeamLoad& load);
  /// The same with the section's scalars given instead of computed from (params, load): for
  /// sensitivity studies that perturb L, μ_c, M_c,0 or M̃_r alone, and for callers that
  /// already hold compute_section(params, load). Nothing checks that `section` belongs to
  /// (params, load).
  void set_problem_with_section(const BeamParameters& params, const SectionProperties& section,
                                const BeamLoad& load);
  /// The section of the last set_problem call.
  const SectionProperties& section() const { return section_; }

  int elements() const { return n_el_; }
  int unknowns() const { return 2 * n_el_; }
  double length_m() const { return L_; }
  double element_size_m() const { return h_; }
  double tan_theta_g() const { return tan_theta_; }
  double contact_stiffness() const { return K_col_; }  ///< K_col [N/m²]
  BeamTheory theory() const { return theory_; }
  /// Shear stiffness S of the last set_problem [N] (the section's; unused by Euler–Bernoulli).
  double shear_stiffness_N() const { return S_; }
  /// Φ_e = 12 μ_c/(S h²) of the elements [-] (0 for Euler–Bernoulli).
  double element_shear_parameter() const { return phi_e_; }
  AnteriorCondition anterior() const { return anterior_; }

  /// Linear stiffness K (full symmetric storage, fixed pattern) and load vector F, both written
  /// by set_problem: the const members write nothing, so a HermiteBeam set up once may be read
  /// from several threads.
  const Eigen::SparseMatrix<double>& stiffness() const;
  const Eigen::VectorXd& load() const { return F_; }

  /// Π(u) [J]. With `magnitude`, also the sum of the absolute values of the terms that
  /// cancel in Π (½|u|ᵀ|K||u| + |F|ᵀ|u| + contact part): round-off in Π is about eps times it.
  double energy(const Eigen::VectorXd& u, double* magnitude = nullptr) const;
  /// Residual R(u) = ∂Π/∂u = K u − F + f_c(u) (force rows in N, slope rows in N·m).
  void residual(const Eigen::VectorXd& u, Eigen::VectorXd& r) const;
  /// Π(u) and R(u) in one pass over the elements (the Newton line search needs both).
  double energy_and_residual(const Eigen::VectorXd& u, Eigen::VectorXd& r) const;
  /// Π(u), R(u) and J(u) in one pass (J as in jacobian()); in_contact counts elements in contact.
  double energy_residual_jacobian(const Eigen::VectorXd& u, Eigen::VectorXd& r, Eigen::SparseMatrix<double>& J,
                                  int& in_contact) const;
  /// An upper bound of ‖|K||u|‖_h (the scaled norm of BeamSolver::scaled_norm) [N·m], in one
  /// pass over u without K's values: every row of |K||u| takes at most two elements' rows of
  /// |k_e| times the largest |u| of each kind (deflection, slope), plus the end springs.
  double stiffness_magnitude_bound(const Eigen::VectorXd& u) const;
  /// Contact force vector f_c(u) alone.
  void contact_force(const Eigen::VectorXd& u, Eigen::VectorXd& fc) const;
  /// Jacobian J(u) = K + K_c(u) written into J (given the pattern of stiffness() when it has
  /// another size). Returns the number of elements in contact at u.
  int jacobian(const Eigen::VectorXd& u, Eigen::SparseMatrix<double>& J) const;
  /// ∂R/∂(L, μ_c, S, tan θ_G, M_c,0, M̃_r) at u and the same of R_L, exact (the contact
  /// pieces are integrated as in residual(); their moving ends add nothing because g₊
  /// vanishes there).
  void residual_sensitivity(const Eigen::VectorXd& u, ResidualSensitivity& s) const;
  /// Contact measures of u.
  ContactMeasures contact_measures(const Eigen::VectorXd& u) const;
  /// The support reactions R_0, R_L [N]: the residuals ∂Π/∂w_0 and ∂Π/∂w_L of the eliminated
  /// end deflections, the forces the supports exert on the beam in the +w direction to hold
  /// w(0) = w(L) = 0 (docs/variants.md §2; at equilibrium R_0 + R_L = ∫ (k_f w + q) dx).
  struct SupportReactions {
    double anterior_N = 0, posterior_N = 0;
  };
  SupportReactions support_reactions(const Eigen::VectorXd& u) const;
  /// ∂R_L/∂u [N per unit of each free unknown]: nonzero only on the last element's dofs.
  void posterior_reaction_gradient(const Eigen::VectorXd& u, Eigen::VectorXd& g) const;

  /// Element dof values [w_a, w'_a, w_b, w'_b] of element e (eliminated values are 0).
  /// (u may be a block of a larger vector, e.g. the beam part of a coupled state: no copy.)
  std::array<double, 4> element_dofs(const Eigen::Ref<const Eigen::VectorXd>& u, int e) const;
  /// The interpolant w_h on an element as a cubic in ξ ∈ [0, 1], from its dofs
  /// [w_a, φ_a, w_b, φ_b] (Hermite for Euler–Bernoulli, φ = w' = dw/dξ / h; the IIE for
  /// Timoshenko, where w_h' − φ_h is the element's constant shear strain).
  Cubic deflection_cubic(const std::array<double, 4>& ue) const {
    const double h = h_;
    Cubic w;
    w.c0 = ue[0];
    w.c1 = h * ue[1];
    w.c2 = -3.0 * ue[0] - 2.0 * h * ue[1] + 3.0 * ue[2] - h * ue[3];
    w.c3 = 2.0 * ue[0] + h * ue[1] - 2.0 * ue[2] + h * ue[3];
    return phi_e_ == 0.0 ? w : shear_corrected(w, ue);
  }
  /// The deflection shape functions N_j(ξ) of the elements (w_h = Σ N_j u_e,j) and, when
  /// asked, their derivatives in h at fixed Φ_e and in Φ_e at fixed h.
  std::array<double, 4> shape_functions(double xi, std::array<double, 4>* dN_dh = nullptr,
                                        std::array<double, 4>* dN_dphi = nullptr) const;
  /// The overlap w_h − x tan θ_G on element e (x = (e + ξ) h), from w_h there.
  Cubic overlap_cubic(const Cubic& w, int e) const;
  /// Free index of global dof g = 2k + j (−1 when eliminated). The free unknowns are
  /// u = (w'_0, w_1, w'_1, …, w_{N−1}, w'_{N−1}, w'_N): w_0 = w_N = 0 are eliminated.
  int free_index(int global) const;
  /// Whether free unknown i is a deflection w_k [m] (its residual row is a force [N]); the
  /// others are rotations φ_k [-] (moment rows [N·m]).
  bool is_deflection_unknown(int i) const { return i % 2 == 1 && i != unknowns() - 1; }
  /// Nodal values w_k and φ_k (the rotation unknown; = w'_k for Euler–Bernoulli) from u.
  double nodal_w(const Eigen::VectorXd& u, int node) const;
  double nodal_slope(const Eigen::VectorXd& u, int node) const;

private:
  int n_el_;
  AnteriorCondition anterior_;
  SectionProperties section_;
  double L_ = 0, h_ = 0, mu_ = 0, tan_theta_ = 0, K_col_ = 0, K_r_ = 0, k_f_ = 0, K_p_ = 0;
  BeamTheory theory_ = BeamTheory::euler_bernoulli;
  double S_ = 0, s_inv_ = 0, phi_e_ = 0;  // S [N], 1/S (0 for Euler–Bernoulli), Φ_e
  double shear_inv_ = 1;                  // 1/(1 + Φ_e) [-]
  std::array<std::array<double, 4>, 4> ke_{};  // the element matrix (the same for every element)
  std::array<std::array<double, 4>, 4> kf_{};  // its foundation part
  // The shape values N_j at the Gauss points Gauss4::x[q] of a whole element ([q][j]) and the
  // contact stiffness K_col ∫ N Nᵀ dx of a whole element in contact [N/m, N, N·m].
  std::array<std::array<double, 4>, 4> gauss_shape_{};
  std::array<std::array<double, 4>, 4> whole_contact_ke_{};
  /// Row i of K_e u_e: the bending-shear patterns applied to u_e, plus the foundation.
  template <class Coefficients>
  double element_force_row(const Coefficients& k, int i, const std::array<double, 4>& ue) const {
    double r = k.row(i, ue);
    if (k_f_ != 0.0)
      for (int j = 0; j < 4; ++j) r += kf_[i][j] * ue[j];
    return r;
  }
  Eigen::SparseMatrix<double> K_;
  Eigen::VectorXd F_;
  // value_index_[16 e + 4 a + b] = position in K_.valuePtr() of entry (dof a, dof b) of
  // element e, or −1 when a row or column is eliminated.
  std::vector<int> value_index_;
  int slope0_value_index_ = -1;
  int slope_last_value_index_ = -1;

  /// The Hermite cubic w of deflection_cubic turned into the IIE's (Φ_e ≠ 0).
  Cubic shear_corrected(Cubic w, const std::array<double, 4>& ue) const;
  void build_pattern();
  void update_stiffness();
  /// r = K u, element by element from μ and h (no use of K's values).
  void elastic_force(const Eigen::VectorXd& u, Eigen::VectorXd& r) const;
  /// One pass over the contact pieces: returns ∫ (w − x tan θ_G)₊² dx, adds f_c to *fc and the
  /// contact stiffness to the matrix values *jval, counts elements in contact (each optional).
  double contact_pass(const Eigen::VectorXd& u, Eigen::VectorXd* fc, double* jval = nullptr,
                      int* in_contact = nullptr) const;
  template <class Visit>
  void for_each_contact_piece(const std::array<double, 4>& ue, int e, Visit&& visit) const;
};

}  // namespace vfbeam
