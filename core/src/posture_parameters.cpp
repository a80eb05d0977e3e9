#include "vfbeam/core/posture_parameters.hpp"

#include <cmath>

#include "vfbeam/core/invalid_input.hpp"

namespace vfbeam {

const char* tissue_name(Tissue t) {
  static const char* names[kTissues] = {"LCA", "IA", "PCA", "CT", "TA", "LIG", "MUC"};
  return names[static_cast<int>(t)];
}

double PostureParameters::R_caj_m() const {
  return std::sqrt(y_caj_m * y_caj_m + (x_caj_m - x02_rest_m) * (x_caj_m - x02_rest_m));
}

const std::vector<std::string>& posture_set_names() {
  static const std::vector<std::string> names{"Alzamendi2020", "Titze2006", "Palaparthi2019"};
  return names;
}

namespace {

struct Fixed {  // docs/posture.md §3.4: L0 [mm], A [mm²], ε_m, b, ε̇max, τ_i, τ_p, τ_s, α, β, γ [mm]
  double L0, A, eps_m, b, epsdot, ti, tp, ts, alpha, beta, gamma;
};
constexpr Fixed kFixed[kTissues] = {
    {14.4, 21.2, 0.4, 2.37, 4.0, 0.010, 0.100, 0.060, -0.198, 0.886, 3.915},   // LCA
    {9.3, 12.2, 0.4, 1.25, 4.0, 0.010, 0.100, 0.060, -0.697, -0.644, -3.30},   // IA
    {15.0, 34.4, 0.4, 1.86, 4.0, 0.010, 0.100, 0.060, -0.1, -0.95, -5.49},     // PCA
    {13.8, 73.8, 0.0, 2.4, 2.2, 0.010, 0.100, 0.080, 0, 0, 0},                 // CT
    {17.3, 40.9, 0.2, 1.07, 6.0, 0.010, 0.100, 0.060, 0.015, 0.990, 0.8},      // TA
    {17.3, 6.1, 1.0, 1.0, 1.0, 0.010, 0.100, 0.080, 0, 0, 0},                  // LIG
    {17.3, 5.0, 1.0, 1.0, 1.0, 0.010, 0.100, 0.060, 0, 0, 0},                  // MUC
};

struct Passive {  // docs/posture.md §3.5: σ0 [kPa], σ2 [kPa], ε1, ε2, B, σ_m [kPa]
  double s0, s2, e1, e2, B, sm;
};
constexpr Passive kAlzamendi2020[kTissues] = {
    {3.0, 59.0, -0.5, -0.06, 4.0, 100}, {2.0, 30.0, -0.5, -0.06, 3.5, 100},
    {5.0, 55.0, -0.5, -0.05, 5.3, 100}, {2.2, 5.0, -0.5, 0.0, 7.0, 300},
    {1.0, 1.5, -0.5, -0.05, 6.5, 150},  {0.5, 1.4, -0.5, -0.3, 13.0, 0},
    {0.5, 20.0, -0.5, -0.3, 4.4, 0}};
constexpr Passive kTitze2006[kTissues] = {
    {3.0, 59.0, -0.5, 0.05, 4.0, 100}, {2.0, 30.0, -0.5, 0.0, 3.5, 100},
    {5.0, 55.0, -0.5, 0.1, 5.3, 100},  {2.2, 5.0, -0.5, -0.06, 7.0, 90},
    {1.0, 1.5, -0.5, -0.05, 6.5, 105}, {1.0, 1.4, -0.5, 0.0, 17.0, 0},
    {1.0, 9.0, -0.5, -0.35, 4.4, 0}};
constexpr Passive kPalaparthi2019[kTissues] = {
    {3.0, 59.0, -0.9, 0.05, 4.0, 140}, {2.0, 30.0, -0.9, 0.0, 3.5, 140},
    {5.0, 55.0, -0.9, 0.1, 5.3, 100},  {2.2, 5.0, -0.9, -0.06, 7.0, 400},
    {2.0, 1.5, -0.9, -0.5, 6.5, 180},  {2.0, 0.15, -0.9, -0.5, 12.8, 0},
    {0.2, 1.5, -0.9, -0.2, 6.5, 0}};

}  // namespace

PostureParameters posture_parameter_set(const std::string& name) {
  const Passive* set = nullptr;
  if (name == "Alzamendi2020") set = kAlzamendi2020;
  else if (name == "Titze2006") set = kTitze2006;
  else if (name == "Palaparthi2019") set = kPalaparthi2019;
  else throw InvalidInput("set", "'" + name + "' is not a parameter set (the sets are Alzamendi2020, Titze2006 and Palaparthi2019)");
  PostureParameters p;
  p.set_name = name;
  for (int m = 0; m < kTissues; ++m) {
    const Fixed& f = kFixed[m];
    const Passive& s = set[m];
    TissueParameters& t = p.tissue[m];
    t.L0_m = f.L0 * 1e-3;
    t.area_m2 = f.A * 1e-6;
    t.eps_m = f.eps_m;
    t.b = f.b;
    t.eps_dot_max = f.epsdot;
    t.tau_i_s = f.ti;
    t.tau_p_s = f.tp;
    t.tau_s_s = f.ts;
    t.alpha = f.alpha;
    t.beta = f.beta;
    t.gamma_m = f.gamma * 1e-3;
    t.sigma0_Pa = s.s0 * 1e3;
    t.sigma2_Pa = s.s2 * 1e3;
    t.eps1 = s.e1;
    t.eps2 = s.e2;
    t.B = s.B;
    t.sigma_m_Pa = s.sm * 1e3;
  }
  p.Lg0_m = p.tissue[static_cast<int>(Tissue::ta)].L0_m;  // the constructor's overwrite (§2)
  return p;
}

namespace {

enum class Range { positive, non_negative, negative, cosine, divisor_cosine, finite };

struct GlobalKey {
  const char* name;
  double PostureParameters::*field;
  Range range;
};
constexpr GlobalKey kGlobalKeys[] = {
    {"M_a_kg", &PostureParameters::M_a_kg, Range::positive},
    {"I_a_kg_m2", &PostureParameters::I_a_kg_m2, Range::positive},
    {"tau_ax_s", &PostureParameters::tau_ax_s, Range::positive},
    {"tau_ay_s", &PostureParameters::tau_ay_s, Range::positive},
    {"tau_ar0_s", &PostureParameters::tau_ar0_s, Range::positive},
    {"x_caj_m", &PostureParameters::x_caj_m, Range::finite},
    {"y_caj_m", &PostureParameters::y_caj_m, Range::finite},
    {"x02_rest_m", &PostureParameters::x02_rest_m, Range::finite},
    {"cos_phi", &PostureParameters::cos_phi, Range::divisor_cosine},  // the CT strain divides by it
    {"h_ta_m", &PostureParameters::h_ta_m, Range::positive},
    {"w_ct_m", &PostureParameters::w_ct_m, Range::positive},
    {"I_r_kg_m2", &PostureParameters::I_r_kg_m2, Range::positive},
    {"M_t_kg", &PostureParameters::M_t_kg, Range::positive},
    {"tau_r_s", &PostureParameters::tau_r_s, Range::positive},
    {"tau_t_s", &PostureParameters::tau_t_s, Range::positive},
    {"Lg0_m", &PostureParameters::Lg0_m, Range::positive},
    {"xi_pgo_m", &PostureParameters::xi_pgo_m, Range::finite},
    {"psi_pgo_m", &PostureParameters::psi_pgo_m, Range::finite},
    {"T_pgo_m", &PostureParameters::T_pgo_m, Range::positive},
    {"coef", &PostureParameters::coef, Range::finite},
};

struct TissueKey {
  const char* name;
  double TissueParameters::*field;
  Range range;
};
constexpr TissueKey kTissueKeys[] = {
    {"L0_m", &TissueParameters::L0_m, Range::positive},
    {"area_m2", &TissueParameters::area_m2, Range::positive},
    {"eps_m", &TissueParameters::eps_m, Range::non_negative},
    {"b", &TissueParameters::b, Range::non_negative},
    {"eps_dot_max", &TissueParameters::eps_dot_max, Range::positive},
    {"tau_i_s", &TissueParameters::tau_i_s, Range::positive},
    {"tau_p_s", &TissueParameters::tau_p_s, Range::positive},
    {"tau_s_s", &TissueParameters::tau_s_s, Range::positive},
    {"alpha", &TissueParameters::alpha, Range::cosine},
    {"beta", &TissueParameters::beta, Range::cosine},
    {"gamma_m", &TissueParameters::gamma_m, Range::finite},
    {"sigma0_Pa", &TissueParameters::sigma0_Pa, Range::positive},
    {"sigma2_Pa", &TissueParameters::sigma2_Pa, Range::positive},
    {"eps1", &TissueParameters::eps1, Range::negative},
    {"eps2", &TissueParameters::eps2, Range::finite},
    {"B", &TissueParameters::B, Range::positive},
    {"sigma_m_Pa", &TissueParameters::sigma_m_Pa, Range::non_negative},
};

void check_range(const std::string& key, double v, Range r) {
  const std::string path = "posture." + key;
  switch (r) {
    case Range::positive: require_greater(path, v, 0.0); return;
    case Range::non_negative: require_in_closed(path, v, 0.0, INFINITY); return;
    case Range::negative:
      if (!(std::isfinite(v) && v < 0.0)) throw InvalidInput(path, format_value(v), "(-inf, 0)");
      return;
    case Range::cosine: require_in_closed(path, v, -1.0, 1.0); return;
    case Range::divisor_cosine:
      if (!(std::isfinite(v) && v > 0.0 && v <= 1.0)) throw InvalidInput(path, format_value(v), "(0, 1]");
      return;
    case Range::finite:
      if (!std::isfinite(v)) throw InvalidInput(path, format_value(v), "(-inf, inf)");
      return;
  }
}

/// The field of key `key` in p, with its range; null for an unknown key.
double* field_of(PostureParameters& p, const std::string& key, Range& range) {
  for (const GlobalKey& g : kGlobalKeys)
    if (key == g.name) {
      range = g.range;
      return &(p.*g.field);
    }
  const std::size_t dot = key.find('.');
  if (dot == std::string::npos) return nullptr;
  const std::string tissue = key.substr(0, dot), field = key.substr(dot + 1);
  for (int m = 0; m < kTissues; ++m) {
    if (tissue != tissue_name(static_cast<Tissue>(m))) continue;
    for (const TissueKey& t : kTissueKeys)
      if (field == t.name) {
        range = t.range;
        return &(p.tissue[m].*t.field);
      }
  }
  return nullptr;
}

}  // namespace

std::vector<std::pair<std::string, double>> posture_parameter_values(const PostureParameters& p) {
  std::vector<std::pair<std::string, double>> v;
  for (const GlobalKey& g : kGlobalKeys) v.emplace_back(g.name, p.*g.field);
  for (int m = 0; m < kTissues; ++m)
    for (const TissueKey& t : kTissueKeys)
      v.emplace_back(std::string(tissue_name(static_cast<Tissue>(m))) + "." + t.name, p.tissue[m].*t.field);
  return v;
}

PostureParameters posture_parameters(const std::string& set, const PostureOverrides& overrides) {
  PostureParameters p = posture_parameter_set(set);
  for (const auto& [key, value] : overrides) {
    Range range = Range::finite;
    double* field = field_of(p, key, range);
    if (!field)
      throw InvalidInput("posture." + key, "unknown key (the keys are the global constants such as M_a_kg and "
                                           "TISSUE.field such as TA.sigma_m_Pa; `vfbeam params` lists them all)");
    check_range(key, value, range);
    *field = value;
  }
  if (overrides.count("TA.L0_m") && !overrides.count("Lg0_m")) p.Lg0_m = p.tissue[static_cast<int>(Tissue::ta)].L0_m;
  return p;
}

}  // namespace vfbeam
