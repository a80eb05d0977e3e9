#include "vfbeam/solvers/hermite_beam.hpp"

#include <cmath>
#include <stdexcept>

#include "vfbeam/core/invalid_input.hpp"
#include "vfbeam/solvers/cubic.hpp"

namespace vfbeam {
namespace {

/// Hermite shape functions on ξ ∈ [0, 1] for element size h: values.
inline std::array<double, 4> shape(double xi, double h) {
  const double x2 = xi * xi, x3 = x2 * xi;
  return {1.0 - 3.0 * x2 + 2.0 * x3, h * (xi - 2.0 * x2 + x3), 3.0 * x2 - 2.0 * x3,
          h * (x3 - x2)};
}

// Every element has the stiffness μ/h³ [[12, 6h, −12, 6h], [6h, 4h², −6h, 2h²], …]:
// K_e = μ (12/h³ A + 6/h² B + 1/h C) with these integer patterns (dofs w_a, w'_a, w_b, w'_b).
constexpr double kA[4][4] = {{1, 0, -1, 0}, {0, 0, 0, 0}, {-1, 0, 1, 0}, {0, 0, 0, 0}};
constexpr double kB[4][4] = {{0, 1, 0, 1}, {1, 0, -1, 0}, {0, -1, 0, -1}, {1, 0, -1, 0}};
constexpr double kC[4][4] = {{0, 0, 0, 0}, {0, 4, 0, 2}, {0, 0, 0, 0}, {0, 2, 0, 4}};

// The Winkler foundation k_f ∫ N Nᵀ dx on an element (the Hermite "mass" matrix):
// k_f h/420 [[156, 22h, 54, −13h], [22h, 4h², 13h, −3h²], [54, 13h, 156, −22h],
// [−13h, −3h², −22h, 4h²]] = k_f h/420 (D + h E + h² G).
constexpr double kD[4][4] = {{156, 0, 54, 0}, {0, 0, 0, 0}, {54, 0, 156, 0}, {0, 0, 0, 0}};
constexpr double kE[4][4] = {{0, 22, 0, -13}, {22, 0, 13, 0}, {0, 13, 0, -22}, {-13, 0, -22, 0}};
constexpr double kG[4][4] = {{0, 0, 0, 0}, {0, 4, 0, -3}, {0, 0, 0, 0}, {0, -3, 0, 4}};

/// Row i of (A u_e, B u_e, C u_e) and of (D u_e, E u_e, G u_e).
struct PatternProducts {
  double a, b, c, d, e, g;
};
/// (The foundation's products only `with_foundation`; else they are 0.)
inline PatternProducts pattern_products(const std::array<double, 4>& ue, int i, bool with_foundation) {
  PatternProducts r{0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  for (int j = 0; j < 4; ++j) {
    r.a += kA[i][j] * ue[j];
    r.b += kB[i][j] * ue[j];
    r.c += kC[i][j] * ue[j];
  }
  if (with_foundation)
    for (int j = 0; j < 4; ++j) {
      r.d += kD[i][j] * ue[j];
      r.e += kE[i][j] * ue[j];
      r.g += kG[i][j] * ue[j];
    }
  return r;
}

/// The scalars of the element matrix K_e = a A + b B + c C + d D + e E + g G: bending
/// μ (12/h³, 6/h², 1/h) and the foundation k_f h/420 (1, h, h²).
struct ElementCoefficients {
  double a, b, c, d, e, g;
  /// Row i of K_e u_e from the pattern products of that row.
  double row(const PatternProducts& pp) const { return a * pp.a + b * pp.b + c * pp.c + d * pp.d + e * pp.e + g * pp.g; }
};
inline ElementCoefficients element_coefficients(double mu, double k_f, double h) {
  const double d = k_f * h / 420.0;
  return {12.0 * mu / (h * h * h), 6.0 * mu / (h * h), mu / h, d, d * h, d * h * h};
}

}  // namespace

const char* to_string(AnteriorCondition c) {
  return c == AnteriorCondition::full ? "full" : "simplified";
}

HermiteBeam::HermiteBeam(int elements, AnteriorCondition anterior)
    : n_el_(elements), anterior_(anterior) {
  require_in_closed("elements", elements, 1, kMaxBeamElements);
  build_pattern();
}

int HermiteBeam::free_index(int g) const {
  const int last_w = 2 * n_el_;
  if (g == 0 || g == last_w) return -1;
  return g < last_w ? g - 1 : g - 2;
}

void HermiteBeam::build_pattern() {
  const int n = unknowns();
  std::vector<Eigen::Triplet<double>> trip;
  trip.reserve(static_cast<std::size_t>(n_el_) * 16);
  for (int e = 0; e < n_el_; ++e)
    for (int a = 0; a < 4; ++a)
      for (int b = 0; b < 4; ++b) {
        const int i = free_index(2 * e + a), j = free_index(2 * e + b);
        if (i >= 0 && j >= 0) trip.emplace_back(i, j, 1.0);
      }
  K_.resize(n, n);
  K_.setFromTriplets(trip.begin(), trip.end());
  K_.makeCompressed();
  auto position = [&](int i, int j) {
    const int* outer = K_.outerIndexPtr();
    const int* inner = K_.innerIndexPtr();
    for (int p = outer[j]; p < outer[j + 1]; ++p)
      if (inner[p] == i) return p;
    throw std::logic_error("HermiteBeam: entry not in pattern");
  };
  value_index_.assign(static_cast<std::size_t>(n_el_) * 16, -1);
  for (int e = 0; e < n_el_; ++e)
    for (int a = 0; a < 4; ++a)
      for (int b = 0; b < 4; ++b) {
        const int i = free_index(2 * e + a), j = free_index(2 * e + b);
        if (i >= 0 && j >= 0) value_index_[16 * e + 4 * a + b] = position(i, j);
      }
  slope0_value_index_ = position(0, 0);
  slope_last_value_index_ = position(n - 1, n - 1);
  F_ = Eigen::VectorXd::Zero(n);
  // Coefficients of 12μ/h³, 6μ/h² and μ/h in the element stiffness, summed into the pattern.
  unit_a_.assign(K_.nonZeros(), 0.0);
  unit_b_.assign(K_.nonZeros(), 0.0);
  unit_c_.assign(K_.nonZeros(), 0.0);
  unit_d_.assign(K_.nonZeros(), 0.0);
  unit_e_.assign(K_.nonZeros(), 0.0);
  unit_g_.assign(K_.nonZeros(), 0.0);
  for (int e = 0; e < n_el_; ++e)
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) {
        const int p = value_index_[16 * e + 4 * i + j];
        if (p < 0) continue;
        unit_a_[p] += kA[i][j];
        unit_b_[p] += kB[i][j];
        unit_c_[p] += kC[i][j];
        unit_d_[p] += kD[i][j];
        unit_e_[p] += kE[i][j];
        unit_g_[p] += kG[i][j];
      }
}

void HermiteBeam::set_problem(const BeamParameters& params, const BeamLoad& load) {
  params.validate();
  load.validate();
  set_problem_with_section(params, compute_section(params, load), load);
}

void HermiteBeam::set_problem_with_section(const BeamParameters& params, const SectionProperties& s,
                                           const BeamLoad& load) {
  section_ = s;
  L_ = s.length_m;
  h_ = L_ / n_el_;
  mu_ = s.mu_c_N_m2;
  if (!(mu_ > 0.0) || !std::isfinite(mu_))
    throw InvalidInput("mu_c", format_value(mu_), "(0, inf) (bending stiffness)");
  tan_theta_ = std::tan(load.theta_g_rad);
  K_col_ = params.K_col_N_per_m2;
  K_r_ = params.K_r_N_m_per_rad;
  k_f_ = params.foundation_N_per_m2;
  K_p_ = params.K_p_N_m_per_rad;

  k_stale_ = true;  // K's values are written when first needed (update_stiffness)

  // Right side [M_c,0 − K_r (θ0 − θ_G)] v'(0) − M_c,0 v'(L).
  F_.setZero();
  F_[0] = s.Mc0_N_m - s.M_r_N_m;
  F_[unknowns() - 1] = -s.Mc0_N_m;
}

void HermiteBeam::update_stiffness() const {
  // K = μ (12/h³ A + 6/h² B + 1/h C) (+ K_r), the patterns summed over elements (build_pattern).
  const ElementCoefficients k = element_coefficients(mu_, k_f_, h_);
  double* val = K_.valuePtr();
  const int nnz = static_cast<int>(K_.nonZeros());
  for (int p = 0; p < nnz; ++p) val[p] = k.a * unit_a_[p] + k.b * unit_b_[p] + k.c * unit_c_[p];
  if (k_f_ != 0.0)
    for (int p = 0; p < nnz; ++p) val[p] += k.d * unit_d_[p] + k.e * unit_e_[p] + k.g * unit_g_[p];
  if (anterior_ == AnteriorCondition::full) val[slope0_value_index_] += K_r_;
  val[slope_last_value_index_] += K_p_;
  k_stale_ = false;
}

const Eigen::SparseMatrix<double>& HermiteBeam::stiffness() const {
  if (k_stale_) update_stiffness();
  return K_;
}

template <class Visit>
void HermiteBeam::for_each_pattern_product(const Eigen::VectorXd& u, Visit&& visit) const {
  for (int e = 0; e < n_el_; ++e) {
    const std::array<double, 4> ue = element_dofs(u, e);
    for (int i = 0; i < 4; ++i) {
      const int gi = free_index(2 * e + i);
      if (gi >= 0) visit(gi, pattern_products(ue, i, k_f_ != 0.0));
    }
  }
}

void HermiteBeam::elastic_force(const Eigen::VectorXd& u, Eigen::VectorXd& r) const {
  // K u element by element, without K's values: K_e u_e from the pattern products.
  const ElementCoefficients k = element_coefficients(mu_, k_f_, h_);
  r.setZero(unknowns());
  for_each_pattern_product(u, [&](int gi, const PatternProducts& pp) { r[gi] += k.row(pp); });
  if (anterior_ == AnteriorCondition::full) r[0] += K_r_ * u[0];
  r[unknowns() - 1] += K_p_ * u[unknowns() - 1];
}

std::array<double, 4> HermiteBeam::element_dofs(const Eigen::VectorXd& u, int e) const {
  std::array<double, 4> ue{};
  for (int a = 0; a < 4; ++a) {
    const int i = free_index(2 * e + a);
    ue[a] = i >= 0 ? u[i] : 0.0;
  }
  return ue;
}

double HermiteBeam::nodal_w(const Eigen::VectorXd& u, int node) const {
  const int i = free_index(2 * node);
  return i >= 0 ? u[i] : 0.0;
}

double HermiteBeam::nodal_slope(const Eigen::VectorXd& u, int node) const {
  return u[free_index(2 * node + 1)];
}

Cubic HermiteBeam::deflection_cubic(const std::array<double, 4>& ue) const {
  const double h = h_;
  Cubic w;
  w.c0 = ue[0];
  w.c1 = h * ue[1];
  w.c2 = -3.0 * ue[0] - 2.0 * h * ue[1] + 3.0 * ue[2] - h * ue[3];
  w.c3 = 2.0 * ue[0] + h * ue[1] - 2.0 * ue[2] + h * ue[3];
  return w;
}

Cubic HermiteBeam::overlap_cubic(const Cubic& w, int e) const {
  Cubic g = w;
  g.c0 -= e * h_ * tan_theta_;
  g.c1 -= h_ * tan_theta_;
  return g;
}

template <class Visit>
void HermiteBeam::for_each_contact_piece(const std::array<double, 4>& ue, int e,
                                         Visit&& visit) const {
  const Cubic g = overlap_cubic(deflection_cubic(ue), e);
  // Bernstein coefficients bound the cubic on [0, 1]: all ≤ 0 means no contact (cheap test).
  const double b0 = g.c0, b1 = g.c0 + g.c1 / 3.0, b3 = g.c0 + g.c1 + g.c2 + g.c3;
  const double b2 = b3 - (g.c1 + 2.0 * g.c2 + 3.0 * g.c3) / 3.0;
  if (b0 <= 0.0 && b1 <= 0.0 && b2 <= 0.0 && b3 <= 0.0) return;
  const SignPieces p = sign_pieces(g);
  for (int k = 0; k + 1 < p.count; ++k) {
    const double a = p.t[k], b = p.t[k + 1];
    if (b <= a || g(0.5 * (a + b)) <= 0.0) continue;
    visit(g, a, b);
  }
}

double HermiteBeam::energy(const Eigen::VectorXd& u, double* magnitude) const {
  const double contact = 0.5 * K_col_ * contact_pass(u, nullptr);
  Eigen::VectorXd ku;
  elastic_force(u, ku);
  double pi = 0.5 * u.dot(ku) - F_.dot(u);
  if (magnitude) {
    const Eigen::SparseMatrix<double>& K = stiffness();
    double m = F_.cwiseAbs().dot(u.cwiseAbs()) + contact;
    for (int j = 0; j < K.outerSize(); ++j)
      for (Eigen::SparseMatrix<double>::InnerIterator it(K, j); it; ++it)
        m += 0.5 * std::abs(it.value() * u[it.row()] * u[it.col()]);
    *magnitude = m;
  }
  return pi + contact;
}

void HermiteBeam::contact_force(const Eigen::VectorXd& u, Eigen::VectorXd& fc) const {
  fc.setZero(unknowns());
  contact_pass(u, &fc);
}

double HermiteBeam::contact_pass(const Eigen::VectorXd& u, Eigen::VectorXd* fc, double* jval,
                                 int* in_contact) const {
  double energy = 0.0;  // ∫ g₊² dx
  int last = -1;
  for (int e = 0; e < n_el_; ++e)
    for_each_contact_piece(element_dofs(u, e), e, [&](const Cubic& g, double a, double b) {
      if (in_contact && last != e) { ++*in_contact; last = e; }
      std::array<double, 4> fe{};
      double ke[4][4] = {};
      double s2 = 0.0;
      for (int q = 0; q < 4; ++q) {
        const double xi = a + (b - a) * Gauss4::x[q];
        const double gv = g(xi);
        s2 += Gauss4::w[q] * gv * gv;
        if (fc || jval) {
          const double wq = Gauss4::w[q] * (b - a) * h_ * K_col_;
          const auto N = shape(xi, h_);
          if (fc)
            for (int i = 0; i < 4; ++i) fe[i] += wq * gv * N[i];
          if (jval)
            for (int i = 0; i < 4; ++i)
              for (int j = 0; j < 4; ++j) ke[i][j] += wq * N[i] * N[j];
        }
      }
      energy += s2 * (b - a) * h_;
      if (fc)
        for (int i = 0; i < 4; ++i) {
          const int gi = free_index(2 * e + i);
          if (gi >= 0) (*fc)[gi] += fe[i];
        }
      if (jval)
        for (int i = 0; i < 4; ++i)
          for (int j = 0; j < 4; ++j) {
            const int p = value_index_[16 * e + 4 * i + j];
            if (p >= 0) jval[p] += ke[i][j];
          }
    });
  return energy;
}

void HermiteBeam::residual(const Eigen::VectorXd& u, Eigen::VectorXd& r) const {
  elastic_force(u, r);
  r -= F_;
  contact_pass(u, &r);
}

double HermiteBeam::energy_and_residual(const Eigen::VectorXd& u, Eigen::VectorXd& r) const {
  elastic_force(u, r);
  const double pi = 0.5 * u.dot(r) - F_.dot(u);
  r -= F_;
  return pi + 0.5 * K_col_ * contact_pass(u, &r);
}

int HermiteBeam::jacobian(const Eigen::VectorXd& u, Eigen::SparseMatrix<double>& J) const {
  stiffness();  // fresh values
  if (J.nonZeros() != K_.nonZeros()) J = K_;
  std::copy(K_.valuePtr(), K_.valuePtr() + K_.nonZeros(), J.valuePtr());
  int in_contact = 0;
  contact_pass(u, nullptr, J.valuePtr(), &in_contact);
  return in_contact;
}

double HermiteBeam::energy_residual_jacobian(const Eigen::VectorXd& u, Eigen::VectorXd& r,
                                             Eigen::SparseMatrix<double>& J, int& in_contact) const {
  stiffness();  // fresh values
  if (J.nonZeros() != K_.nonZeros()) J = K_;
  std::copy(K_.valuePtr(), K_.valuePtr() + K_.nonZeros(), J.valuePtr());
  elastic_force(u, r);
  const double pi = 0.5 * u.dot(r) - F_.dot(u);
  r -= F_;
  in_contact = 0;
  return pi + 0.5 * K_col_ * contact_pass(u, &r, J.valuePtr(), &in_contact);
}

void HermiteBeam::residual_sensitivity(const Eigen::VectorXd& u, ResidualSensitivity& s) const {
  const int n = unknowns();
  // Elastic part μ (a A + b B + c C) u with a = 12/h³, b = 6/h², c = 1/h (set_problem):
  // ∂/∂μ = (a A + b B + c C) u, ∂/∂h = −(μ/h) (3a A + 2b B + c C) u, and h = L/N. Element by
  // element with the integer patterns of build_pattern applied to the element dofs.
  // Foundation k_f (h/420) (D + h E + h² G) u: ∂/∂h = (k_f/420) (D + 2h E + 3h² G) u.
  const double h = h_, a = 12.0 / (h * h * h), b = 6.0 / (h * h), c = 1.0 / h;
  const double m = -mu_ / h, f = k_f_ / 420.0;
  s.d_mu.setZero(n);
  s.d_length.setZero(n);
  s.d_tan_theta.setZero(n);
  for_each_pattern_product(u, [&](int gi, const PatternProducts& pp) {
    s.d_mu[gi] += a * pp.a + b * pp.b + c * pp.c;
    s.d_length[gi] += m * (3.0 * a * pp.a + 2.0 * b * pp.b + c * pp.c) + f * (pp.d + 2.0 * h * pp.e + 3.0 * h * h * pp.g);
  });
  // Loads: R = … − F with F_0 = M_c,0 − M̃_r and F_last = −M_c,0.
  s.d_Mc0.setZero(n);
  s.d_Mc0[0] = -1.0;
  s.d_Mc0[n - 1] = 1.0;
  s.d_Mr.setZero(n);
  s.d_Mr[0] = 1.0;
  // Contact f_c,i = K_col h Σ ∫ g₊ N_i dξ with N = (N0, h M1, N2, h M3) and
  // g = Σ N_i u_i − (e + ξ) h t. Then
  //   ∂f_c,i/∂h = K_col ∫ [g₊ N_i + h H(g) (u_1 M1 + u_3 M3 − (e + ξ) t) N_i + h g₊ ∂N_i/∂h] dξ,
  //   ∂f_c,i/∂t = −K_col h² ∫ H(g) (e + ξ) N_i dξ,
  // with ∂N_i/∂h = M_i for the slope functions. 4-point Gauss is exact (degree ≤ 6) on a piece.
  const double t = tan_theta_;
  for (int e = 0; e < n_el_; ++e) {
    const std::array<double, 4> ue = element_dofs(u, e);
    for_each_contact_piece(ue, e, [&](const Cubic& g, double pa, double pb) {
      std::array<double, 4> fh{}, ft{};
      for (int q = 0; q < 4; ++q) {
        const double xi = pa + (pb - pa) * Gauss4::x[q];
        const double wq = Gauss4::w[q] * (pb - pa) * K_col_;
        const double gv = g(xi);
        const auto N = shape(xi, h);
        const double M1 = N[1] / h, M3 = N[3] / h;
        const double dg_dh = ue[1] * M1 + ue[3] * M3 - (e + xi) * t;
        for (int i = 0; i < 4; ++i) {
          const double dN_dh = (i == 1) ? M1 : (i == 3) ? M3 : 0.0;
          fh[i] += wq * (gv * N[i] + h * dg_dh * N[i] + h * gv * dN_dh);
          ft[i] -= wq * h * h * (e + xi) * N[i];
        }
      }
      for (int i = 0; i < 4; ++i) {
        const int gi = free_index(2 * e + i);
        if (gi < 0) continue;
        s.d_length[gi] += fh[i];
        s.d_tan_theta[gi] += ft[i];
      }
    });
  }
  s.d_length /= n_el_;  // ∂/∂L = (1/N) ∂/∂h
}

HermiteBeam::SupportReactions HermiteBeam::support_reactions(const Eigen::VectorXd& u) const {
  // Row 0 (w_0) of the first element and row 2 (w_N) of the last: elastic and foundation parts
  // from the element patterns, contact from the element's pieces (as contact_pass).
  const double h = h_;
  const ElementCoefficients k = element_coefficients(mu_, k_f_, h);
  auto row = [&](int element, int i) {
    const std::array<double, 4> ue = element_dofs(u, element);
    double r = k.row(pattern_products(ue, i, k_f_ != 0.0));
    for_each_contact_piece(ue, element, [&](const Cubic& gap, double pa, double pb) {
      for (int q = 0; q < 4; ++q) {
        const double xi = pa + (pb - pa) * Gauss4::x[q];
        r += Gauss4::w[q] * (pb - pa) * h * K_col_ * gap(xi) * shape(xi, h)[static_cast<std::size_t>(i)];
      }
    });
    return r;
  };
  return {row(0, 0), row(n_el_ - 1, 2)};
}

ContactMeasures HermiteBeam::contact_measures(const Eigen::VectorXd& u) const {
  ContactMeasures m;
  for (int e = 0; e < n_el_; ++e) {
    bool any = false;
    for_each_contact_piece(element_dofs(u, e), e, [&](const Cubic& g, double a, double b) {
      any = true;
      m.contact_length_m += (b - a) * h_;
      double s = 0.0;
      for (int q = 0; q < 4; ++q) s += Gauss4::w[q] * g(a + (b - a) * Gauss4::x[q]);
      m.contact_force_N += K_col_ * s * (b - a) * h_;
      m.max_overlap_m = std::max(m.max_overlap_m, max_on_unit_interval(g));
    });
    if (any) ++m.elements_in_contact;
  }
  return m;
}

}  // namespace vfbeam
