#include "vfbeam/io/phonation_summary.hpp"

namespace vfbeam::phonation {

namespace {
nlohmann::json opt(const std::optional<double>& v) { return v ? nlohmann::json(*v) : nlohmann::json(nullptr); }
}  // namespace

nlohmann::json phonation_measures_json(const PhonationMeasures& m) {
  return {{"f0_hz", opt(m.f0_hz)},
          {"jitter", opt(m.jitter)},
          {"area_max_m2", opt(m.area_max_m2)},
          {"area_min_m2", opt(m.area_min_m2)},
          {"membranous_area_min_m2", opt(m.membranous_area_min_m2)},
          {"closed_fraction", opt(m.closed_fraction)},
          {"flow_mean_m3s", opt(m.flow_mean_m3s)},
          {"flow_min_m3s", opt(m.flow_min_m3s)},
          {"flow_max_m3s", opt(m.flow_max_m3s)},
          {"flow_ac_m3s", opt(m.flow_ac_m3s)},
          {"mfdr_m3s2", opt(m.mfdr_m3s2)},
          {"h1_h2_db", opt(m.h1_h2_db)},
          {"open_quotient", opt(m.open_quotient)},
          {"speed_quotient", opt(m.speed_quotient)},
          {"closing_quotient", opt(m.closing_quotient)},
          {"naq", opt(m.naq)},
          {"shimmer", opt(m.shimmer)},
          {"subglottal_pressure_pa", opt(m.subglottal_pressure_pa)},
          {"collision_pressure_max_pa", opt(m.collision_pressure_max_pa)},
          {"vocal_efficiency", opt(m.vocal_efficiency)},
          {"spl_db", opt(m.spl_db)},
          {"spl_lips_db", opt(m.spl_lips_db)},
          {"cpp_db", opt(m.cpp_db)}};
}

nlohmann::json rest_glottis_json(const RestGlottis& r) {
  return {{"model", to_string(r.model)},
          {"length_m", r.length_m},
          {"xi02_m", r.xi02_m},
          {"pgo_area_m2", r.pgo_area_m2},
          {"pattern", to_string(r.pattern)},
          {"profile", {{"x1_m", r.x1_m}, {"x2_m", r.x2_m}}}};
}

nlohmann::json body_cover_json(const BodyCoverParameters& p) {
  return {{"length_m", p.L_g_m}, {"thickness_m", p.T_g_m}, {"T_u_m", p.T_u_m}, {"T_l_m", p.T_l_m},
          {"xi01_m", p.xi01_m}, {"xi02_m", p.xi02_m}, {"k_u_N_m", p.k_u_N_m}, {"k_l_N_m", p.k_l_N_m},
          {"k_c_N_m", p.k_c_N_m}, {"k_b_N_m", p.k_b_N_m}, {"m_u_kg", p.m_u_kg}, {"m_l_kg", p.m_l_kg},
          {"m_b_kg", p.m_b_kg}, {"pgo_area_m2", p.pgo_area_m2}, {"strain", p.strain}};
}

nlohmann::json phonation_counters_json(const PhonationCounters& c) {
  return {{"samples", c.samples},
          {"posture_updates", c.posture_updates},
          {"beam_solves", c.beam_solves},
          {"beam_seconds", c.beam_seconds}};
}

}  // namespace vfbeam::phonation
