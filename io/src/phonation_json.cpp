#include "vfbeam/io/phonation_json.hpp"

#include "vfbeam/io/json_values.hpp"

namespace vfbeam::phonation {

using nlohmann::json;

void to_json(json& j, const PhonationMeasures& m) {
  j = {{"f0_hz", value_or_null(m.f0_hz)},
       {"jitter", value_or_null(m.jitter)},
       {"area_max_m2", value_or_null(m.area_max_m2)},
       {"area_min_m2", value_or_null(m.area_min_m2)},
       {"membranous_area_min_m2", value_or_null(m.membranous_area_min_m2)},
       {"closed_fraction", value_or_null(m.closed_fraction)},
       {"flow_mean_m3s", value_or_null(m.flow_mean_m3s)},
       {"flow_min_m3s", value_or_null(m.flow_min_m3s)},
       {"flow_max_m3s", value_or_null(m.flow_max_m3s)},
       {"flow_ac_m3s", value_or_null(m.flow_ac_m3s)},
       {"mfdr_m3s2", value_or_null(m.mfdr_m3s2)},
       {"h1_h2_db", value_or_null(m.h1_h2_db)},
       {"open_quotient", value_or_null(m.open_quotient)},
       {"speed_quotient", value_or_null(m.speed_quotient)},
       {"closing_quotient", value_or_null(m.closing_quotient)},
       {"naq", value_or_null(m.naq)},
       {"shimmer", value_or_null(m.shimmer)},
       {"subglottal_pressure_pa", value_or_null(m.subglottal_pressure_pa)},
       {"collision_pressure_max_pa", value_or_null(m.collision_pressure_max_pa)},
       {"vocal_efficiency", value_or_null(m.vocal_efficiency)},
       {"spl_db", value_or_null(m.spl_db)},
       {"spl_lips_db", value_or_null(m.spl_lips_db)},
       {"cpp_db", value_or_null(m.cpp_db)}};
}

void to_json(json& j, const RestGlottis& r) {
  j = {{"model", to_string(r.model)},
       {"length_m", r.length_m},
       {"xi02_m", r.xi02_m},
       {"pgo_area_m2", r.pgo_area_m2},
       {"pattern", to_string(r.pattern)},
       {"profile", {{"x1_m", r.x1_m}, {"x2_m", r.x2_m}}}};
}

void to_json(json& j, const BodyCoverParameters& p) {
  j = {{"length_m", p.L_g_m}, {"thickness_m", p.T_g_m}, {"T_u_m", p.T_u_m}, {"T_l_m", p.T_l_m},
       {"xi01_m", p.xi01_m}, {"xi02_m", p.xi02_m}, {"k_u_N_m", p.k_u_N_m}, {"k_l_N_m", p.k_l_N_m},
       {"k_c_N_m", p.k_c_N_m}, {"k_b_N_m", p.k_b_N_m}, {"m_u_kg", p.m_u_kg}, {"m_l_kg", p.m_l_kg},
       {"m_b_kg", p.m_b_kg}, {"pgo_area_m2", p.pgo_area_m2}, {"strain", p.strain}};
}

void to_json(json& j, const PhonationCounters& c) {
  j = {{"samples", c.samples},
       {"posture_updates", c.posture_updates},
       {"beam_solves", c.beam_solves},
       {"beam_seconds", c.beam_seconds}};
}

void to_json(json& j, const PhonationResult& r) {
  j = {{"status", to_string(r.status)},
       {"message", r.message},
       {"oscillates", r.measures.oscillates},
       {"measures", r.measures},
       {"rest_glottis", r.rest_glottis},
       {"body_cover", r.parameters},
       {"counters", r.counters},
       {"warnings", r.warnings},
       {"seconds", r.seconds}};
}

}  // namespace vfbeam::phonation
