#include "vfbeam/solvers/beam/hermite_beam.hpp"

#include <cmath>
#include <stdexcept>

#include <unsupported/Eigen/AutoDiff>

#include "vfbeam/core/invalid_input.hpp"
#include "vfbeam/solvers/beam/cubic.hpp"

namespace vfbeam {
namespace {

using Vec4 = Eigen::Matrix<double, 4, 1>;
/// A scalar with its derivatives in (μ_c, 1/S, h, tan θ_G), for residual_sensitivity.
using AD = Eigen::AutoDiffScalar<Vec4>;

/// Deflection shape functions of the interdependent interpolation element (IIE; Friedman &
/// Kosmatka, Comput. Struct. 47 (1993) 473–481) on ξ ∈ [0, 1], for element size h and element
/// shear parameter Φ_e = 12 μ_c/(S h²): N = (P + Φ_e Q)/(1 + Φ_e), where P are the cubic
/// Hermite functions (1 − 3ξ² + 2ξ³, h (ξ − 2ξ² + ξ³), 3ξ² − 2ξ³, h (ξ³ − ξ²)) and
/// Q = (1 − ξ, h (ξ − ξ²)/2, ξ, h (ξ² − ξ)/2). Φ_e = 0 is the Euler–Bernoulli Hermite element.
template <class T>
std::array<T, 4> shape(double xi, const T& h, const T& phi) {
  const double x2 = xi * xi, x3 = x2 * xi, q = 0.5 * (xi - x2);
  const T inv = T(1.0) / (1.0 + phi);
  return {(1.0 - 3.0 * x2 + 2.0 * x3 + phi * (1.0 - xi)) * inv, h * ((xi - 2.0 * x2 + x3) + phi * q) * inv,
          (3.0 * x2 - 2.0 * x3 + phi * xi) * inv, h * ((x3 - x2) - phi * q) * inv};
}

template <class T>
using Matrix4 = std::array<std::array<T, 4>, 4>;

/// The element matrix of ½∫ μ_c φ′² + S (w′ − φ)² + k_f w² dx in the dofs (w_a, φ_a, w_b, φ_b),
/// with s_inv = 1/S (0: Euler–Bernoulli, φ = w′). Bending and shear are integrated exactly for
/// the IIE interpolation, which gives the exact Timoshenko element
///   μ_c/((1 + Φ_e) h³) [[12, 6h, −12, 6h], [6h, (4 + Φ_e) h², −6h, (2 − Φ_e) h²],
///                        [−12, −6h, 12, −6h], [6h, (2 − Φ_e) h², −6h, (4 + Φ_e) h²]];
/// the foundation k_f ∫ N Nᵀ dx by 4-point Gauss (exact, degree 6).
/// Adds the foundation k_f ∫ N Nᵀ dx (4-point Gauss, exact: degree 6) to k.
template <class T>
void add_foundation(Matrix4<T>& k, const T& phi, const T& h, double k_f) {
  for (int q = 0; q < 4; ++q) {
    const std::array<T, 4> N = shape(Gauss4::x[q], h, phi);
    const T wq = Gauss4::w[q] * k_f * h;
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) k[i][j] += wq * N[i] * N[j];
  }
}

template <class T>
Matrix4<T> element_matrix(const T& mu, const T& s_inv, const T& h, double k_f) {
  const T phi = 12.0 * mu * s_inv / (h * h);
  const T c = mu / ((1.0 + phi) * h * h * h);
  const T a = 12.0 * c, b = 6.0 * h * c, d = (4.0 + phi) * h * h * c, o = (2.0 - phi) * h * h * c;
  Matrix4<T> k{{{a, b, -a, b}, {b, d, -b, o}, {-a, -b, a, -b}, {b, o, -b, d}}};
  if (k_f != 0.0) add_foundation(k, phi, h, k_f);
  return k;
}

// Bending and shear as integer patterns: K_e = μ_e (12/h³ A + 6/h² B + 1/h C + Φ_e/h H) with
// μ_e = μ_c/(1 + Φ_e) (element_matrix). The residual applies the patterns to u_e first, so
// that differences of nearby nodal values are formed exactly (the round-off of K u stays
// far below eps |K| |u|).
constexpr double kA[4][4] = {{1, 0, -1, 0}, {0, 0, 0, 0}, {-1, 0, 1, 0}, {0, 0, 0, 0}};
constexpr double kB[4][4] = {{0, 1, 0, 1}, {1, 0, -1, 0}, {0, -1, 0, -1}, {1, 0, -1, 0}};
constexpr double kC[4][4] = {{0, 0, 0, 0}, {0, 4, 0, 2}, {0, 0, 0, 0}, {0, 2, 0, 4}};
constexpr double kH[4][4] = {{0, 0, 0, 0}, {0, 1, 0, -1}, {0, 0, 0, 0}, {0, -1, 0, 1}};

/// The pattern coefficients (12 μ_e/h³, 6 μ_e/h², μ_e/h, μ_e Φ_e/h) of K_e's bending and shear.
struct PatternCoefficients {
  double a = 0, b = 0, c = 0, s = 0;
  PatternCoefficients() = default;
  PatternCoefficients(double mu, double phi, double h) {
    const double m = phi == 0.0 ? mu : mu / (1.0 + phi);
    a = 12.0 * m / (h * h * h);
    b = 6.0 * m / (h * h);
    c = m / h;
    s = m * phi / h;
  }
  /// Row i of the bending-shear part of K_e u_e.
  double row(int i, const std::array<double, 4>& ue) const {
    double pa = 0, pb = 0, pc = 0, ph = 0;
    for (int j = 0; j < 4; ++j) {
      pa += kA[i][j] * ue[j];
      pb += kB[i][j] * ue[j];
      pc += kC[i][j] * ue[j];
      ph += kH[i][j] * ue[j];
    }
    return a * pa + b * pb + c * pc + (s != 0.0 ? s * ph : 0.0);
  }
  /// All four rows of the bending-shear part of K_e u_e: row() with the patterns' zero terms
  /// left out (the same sums in the same order, so the same values).
  std::array<double, 4> rows(const std::array<double, 4>& ue) const {
    const double d = ue[0] - ue[2], t = ue[1] + ue[3];
    const double r0 = a * d + b * t;
    double r1 = b * d + c * (4.0 * ue[1] + 2.0 * ue[3]);
    double r3 = b * d + c * (2.0 * ue[1] + 4.0 * ue[3]);
    if (s != 0.0) {
      r1 += s * (ue[1] - ue[3]);
      r3 += s * (ue[3] - ue[1]);
    }
    return {r0, r1, -r0, r3};
  }
  double entry(int i, int j) const { return a * kA[i][j] + b * kB[i][j] + c * kC[i][j] + s * kH[i][j]; }
};

/// The foundation part k_f ∫ N Nᵀ dx of element_matrix.
inline Matrix4<double> foundation_matrix(double phi, double h, double k_f) {
  Matrix4<double> k{};
  add_foundation(k, phi, h, k_f);
  return k;
}

/// Row i of K_e u_e.
template <class T>
T element_row(const Matrix4<T>& k, int i, const std::array<double, 4>& ue) {
  T r = k[i][0] * ue[0];
  for (int j = 1; j < 4; ++j) r += k[i][j] * ue[j];
  return r;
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
    throw InternalError("HermiteBeam: entry not in pattern");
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
}

void HermiteBeam::set_problem(const BeamParameters& params, const BeamLoad& load) {
  params.validate();
  load.validate();
  set_problem_with_section(params, compute_section(params, load), load);
}

void HermiteBeam::set_problem_with_section(const BeamParameters& params, const SectionProperties& s,
                                           const BeamLoad& load) {
  // Checked before any member changes: a refused section leaves the beam as it was.
  if (!(s.mu_c_N_m2 > 0.0) || !std::isfinite(s.mu_c_N_m2))
    throw InvalidInput("mu_c", format_value(s.mu_c_N_m2), "(0, inf) (bending stiffness)");
  if (params.theory == BeamTheory::timoshenko && (!(s.shear_stiffness_N > 0.0) || !std::isfinite(s.shear_stiffness_N)))
    throw InvalidInput("shear_stiffness", format_value(s.shear_stiffness_N), "(0, inf) (Timoshenko shear stiffness)");
  section_ = s;
  L_ = s.length_m;
  h_ = L_ / n_el_;
  mu_ = s.mu_c_N_m2;
  tan_theta_ = std::tan(load.theta_g_rad);
  K_col_ = params.K_col_N_per_m2;
  K_r_ = params.K_r_N_m_per_rad;
  k_f_ = params.foundation_N_per_m2;
  K_p_ = params.K_p_N_m_per_rad;
  theory_ = params.theory;
  S_ = s.shear_stiffness_N;
  s_inv_ = theory_ == BeamTheory::timoshenko ? 1.0 / S_ : 0.0;
  phi_e_ = 12.0 * mu_ * s_inv_ / (h_ * h_);
  shear_inv_ = 1.0 / (1.0 + phi_e_);
  ke_ = element_matrix(mu_, s_inv_, h_, k_f_);
  kf_ = foundation_matrix(phi_e_, h_, k_f_);
  // A whole element in contact: its Gauss points and shape values are the same everywhere.
  for (int q = 0; q < 4; ++q) gauss_shape_[q] = shape(Gauss4::x[q], h_, phi_e_);
  whole_contact_ke_ = {};
  for (int q = 0; q < 4; ++q) {
    const double wq = Gauss4::w[q] * 1.0 * h_ * K_col_;
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) whole_contact_ke_[i][j] += wq * gauss_shape_[q][i] * gauss_shape_[q][j];
  }

  update_stiffness();  // here, not when first asked for: stiffness() const writes nothing

  // Right side [M_c,0 − K_r (θ0 − θ_G)] v'(0) − M_c,0 v'(L).
  F_.setZero();
  F_[0] = s.Mc0_N_m - s.M_r_N_m;
  F_[unknowns() - 1] = -s.Mc0_N_m;
}

void HermiteBeam::update_stiffness() {
  // K = Σ_e K_e (+ K_r, + K_p), every element having the same K_e (uniform mesh).
  const PatternCoefficients k(mu_, phi_e_, h_);
  Matrix4<double> ke{};
  for (int a = 0; a < 4; ++a)
    for (int b = 0; b < 4; ++b) ke[a][b] = k.entry(a, b) + kf_[a][b];
  double* val = K_.valuePtr();
  std::fill(val, val + K_.nonZeros(), 0.0);
  for (int e = 0; e < n_el_; ++e)
    for (int a = 0; a < 4; ++a)
      for (int b = 0; b < 4; ++b) {
        const int p = value_index_[16 * e + 4 * a + b];
        if (p >= 0) val[p] += ke[a][b];
      }
  if (anterior_ == AnteriorCondition::full) val[slope0_value_index_] += K_r_;
  val[slope_last_value_index_] += K_p_;
}

const Eigen::SparseMatrix<double>& HermiteBeam::stiffness() const { return K_; }

void HermiteBeam::elastic_force(const Eigen::VectorXd& u, Eigen::VectorXd& r) const {
  // K u element by element, without K's values.
  r.setZero(unknowns());
  const PatternCoefficients k(mu_, phi_e_, h_);
  for (int e = 0; e < n_el_; ++e) {
    const std::array<double, 4> ue = element_dofs(u, e);
    std::array<double, 4> re = k.rows(ue);
    if (k_f_ != 0.0)
      for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) re[i] += kf_[i][j] * ue[j];
    for (int i = 0; i < 4; ++i) {
      const int gi = free_index(2 * e + i);
      if (gi >= 0) r[gi] += re[i];
    }
  }
  if (anterior_ == AnteriorCondition::full) r[0] += K_r_ * u[0];
  r[unknowns() - 1] += K_p_ * u[unknowns() - 1];
}

std::array<double, 4> HermiteBeam::element_dofs(const Eigen::Ref<const Eigen::VectorXd>& u, int e) const {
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

Cubic HermiteBeam::shear_corrected(Cubic w, const std::array<double, 4>& ue) const {
  // The IIE: (P u + Φ_e Q u)/(1 + Φ_e), Q u = u_a + (u_b − u_a + h (u'_a − u'_b)/2) ξ + h (u'_b − u'_a)/2 ξ².
  const double h = h_, inv = shear_inv_;
  w.c0 = (w.c0 + phi_e_ * ue[0]) * inv;
  w.c1 = (w.c1 + phi_e_ * (ue[2] - ue[0] + 0.5 * h * (ue[1] - ue[3]))) * inv;
  w.c2 = (w.c2 + phi_e_ * 0.5 * h * (ue[3] - ue[1])) * inv;
  w.c3 *= inv;
  return w;
}

std::array<double, 4> HermiteBeam::shape_functions(double xi, std::array<double, 4>* dN_dh,
                                                   std::array<double, 4>* dN_dphi) const {
  using AD2 = Eigen::AutoDiffScalar<Eigen::Vector2d>;
  const std::array<AD2, 4> N = shape(xi, AD2(h_, 2, 0), AD2(phi_e_, 2, 1));
  std::array<double, 4> v{};
  for (int j = 0; j < 4; ++j) {
    v[j] = N[j].value();
    if (dN_dh) (*dN_dh)[j] = N[j].derivatives()[0];
    if (dN_dphi) (*dN_dphi)[j] = N[j].derivatives()[1];
  }
  return v;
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
  for_each_positive_piece(g, [&](double a, double b) { visit(g, a, b); });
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

double HermiteBeam::stiffness_magnitude_bound(const Eigen::VectorXd& u) const {
  double mw = 0.0, ms = 0.0;  // the largest |deflection| [m] and |slope| [-]
  int force_rows = 0;
  for (int i = 0; i < unknowns(); ++i) {
    if (is_deflection_unknown(i)) {
      mw = std::max(mw, std::abs(u[i]));
      ++force_rows;
    } else {
      ms = std::max(ms, std::abs(u[i]));
    }
  }
  // Element dofs (w_e, w'_e, w_e+1, w'_e+1): even rows are forces, odd rows moments.
  double force = 0.0, moment = 0.0;
  for (int a = 0; a < 4; ++a) {
    double row = 0.0;
    for (int b = 0; b < 4; ++b) row += std::abs(ke_[a][b]) * (b % 2 == 0 ? mw : ms);
    (a % 2 == 0 ? force : moment) = std::max(a % 2 == 0 ? force : moment, 2.0 * row);
  }
  const double moment_rows = unknowns() - force_rows;
  return std::sqrt(h_ * h_ * force_rows * force * force + moment_rows * moment * moment) + (K_r_ + K_p_) * ms;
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
      // A whole element (the usual piece) takes its shape values and stiffness from set_problem.
      const bool whole = a == 0.0 && b == 1.0;
      std::array<double, 4> fe{};
      Matrix4<double> ke{};
      double s2 = 0.0;
      for (int q = 0; q < 4; ++q) {
        const double xi = a + (b - a) * Gauss4::x[q];
        const double gv = g(xi);
        s2 += Gauss4::w[q] * gv * gv;
        if (fc || (jval && !whole)) {
          const double wq = Gauss4::w[q] * (b - a) * h_ * K_col_;
          const std::array<double, 4> N = whole ? gauss_shape_[q] : shape(xi, h_, phi_e_);
          if (fc)
            for (int i = 0; i < 4; ++i) fe[i] += wq * gv * N[i];
          if (jval && !whole)
            for (int i = 0; i < 4; ++i)
              for (int j = 0; j < 4; ++j) ke[i][j] += wq * N[i] * N[j];
        }
      }
      if (jval && whole) ke = whole_contact_ke_;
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
  // R_e = K_e(μ, 1/S, h) u_e + f_c,e(u_e; h, Φ_e, tan θ) differentiated in (μ, 1/S, h, tan θ)
  // by forward-mode AD, element by element. In the contact part the pieces' moving ends add
  // nothing (g₊ vanishes there), so the split points are held; 4-point Gauss is exact on a piece.
  const int n = unknowns();
  const AD mu(mu_, 4, 0), s_inv(s_inv_, 4, 1), h(h_, 4, 2), t(tan_theta_, 4, 3);
  const AD phi = 12.0 * mu * s_inv / (h * h);
  const Matrix4<AD> ke = element_matrix(mu, s_inv, h, k_f_);
  for (Eigen::VectorXd* v : {&s.d_length, &s.d_mu, &s.d_shear, &s.d_tan_theta}) v->setZero(n);
  s.reaction = {};
  const double dS = -s_inv_ * s_inv_;  // d(1/S)/dS
  for (int e = 0; e < n_el_; ++e) {
    const std::array<double, 4> ue = element_dofs(u, e);
    std::array<AD, 4> re;
    for (int i = 0; i < 4; ++i) re[i] = element_row(ke, i, ue);
    for_each_contact_piece(ue, e, [&](const Cubic&, double pa, double pb) {
      for (int q = 0; q < 4; ++q) {
        const double xi = pa + (pb - pa) * Gauss4::x[q];
        const std::array<AD, 4> N = shape(xi, h, phi);
        AD g = -(e + xi) * h * t;
        for (int j = 0; j < 4; ++j) g += N[j] * ue[j];
        const AD wq = Gauss4::w[q] * (pb - pa) * K_col_ * h * g;
        for (int i = 0; i < 4; ++i) re[i] += wq * N[i];
      }
    });
    for (int i = 0; i < 4; ++i) {
      const Vec4& d = re[i].derivatives();
      const int gi = free_index(2 * e + i);
      if (gi >= 0) {
        s.d_mu[gi] += d[0];
        s.d_shear[gi] += d[1] * dS;
        s.d_length[gi] += d[2] / n_el_;  // ∂/∂L = (1/N) ∂/∂h
        s.d_tan_theta[gi] += d[3];
      } else if (e == n_el_ - 1 && i == 2) {  // the eliminated w_N: the posterior reaction R_L
        s.reaction = {d[2] / n_el_, d[0], d[1] * dS, d[3]};
      }
    }
  }
  // Loads: R = … − F with F_0 = M_c,0 − M̃_r and F_last = −M_c,0.
  s.d_Mc0.setZero(n);
  s.d_Mc0[0] = -1.0;
  s.d_Mc0[n - 1] = 1.0;
  s.d_Mr.setZero(n);
  s.d_Mr[0] = 1.0;
}

HermiteBeam::SupportReactions HermiteBeam::support_reactions(const Eigen::VectorXd& u) const {
  // Row 0 (w_0) of the first element and row 2 (w_N) of the last: K_e u_e plus the contact
  // pieces of the element (as contact_pass).
  auto row = [&](int element, int i) {
    const std::array<double, 4> ue = element_dofs(u, element);
    double r = element_force_row(PatternCoefficients(mu_, phi_e_, h_), i, ue);
    for_each_contact_piece(ue, element, [&](const Cubic& gap, double pa, double pb) {
      for (int q = 0; q < 4; ++q) {
        const double xi = pa + (pb - pa) * Gauss4::x[q];
        r += Gauss4::w[q] * (pb - pa) * h_ * K_col_ * gap(xi) * shape(xi, h_, phi_e_)[static_cast<std::size_t>(i)];
      }
    });
    return r;
  };
  return {row(0, 0), row(n_el_ - 1, 2)};
}

void HermiteBeam::posterior_reaction_gradient(const Eigen::VectorXd& u, Eigen::VectorXd& g) const {
  // ∂/∂u of row 2 of the last element: K_e's row and the contact stiffness K_col ∫ N_2 N_j.
  g.setZero(unknowns());
  const int e = n_el_ - 1;
  const std::array<double, 4> ue = element_dofs(u, e);
  std::array<double, 4> row = ke_[2];
  for_each_contact_piece(ue, e, [&](const Cubic&, double pa, double pb) {
    for (int q = 0; q < 4; ++q) {
      const double xi = pa + (pb - pa) * Gauss4::x[q];
      const auto N = shape(xi, h_, phi_e_);
      const double wq = Gauss4::w[q] * (pb - pa) * h_ * K_col_ * N[2];
      for (int j = 0; j < 4; ++j) row[j] += wq * N[j];
    }
  });
  for (int j = 0; j < 4; ++j) {
    const int gj = free_index(2 * e + j);
    if (gj >= 0) g[gj] += row[j];
  }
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
