// The to_json of the library's structs (io/*_json.hpp) pinned against hand-built JSON: the
// keys, their values' types and the nulls the summaries (and the CLI's output) promise.
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <string>

#include "vfbeam/io/beam_json.hpp"
#include "vfbeam/io/beam_summary.hpp"
#include "vfbeam/io/coupled_json.hpp"
#include "vfbeam/io/fit_json.hpp"
#include "vfbeam/io/parameter_file.hpp"
#include "vfbeam/io/phonation_json.hpp"
#include "vfbeam/io/posture_json.hpp"
#include "vfbeam/io/posture_summary.hpp"

using namespace vfbeam;
using nlohmann::json;

TEST_CASE("to_json of the beam run's pieces: keys and values as the beam summary writes them", "[io]") {
  SectionProperties s;
  s.length_m = 0.016;
  s.shear_stiffness_N = 2.5;
  s.shear_parameter = 0.125;
  s.mu_c_N_m2 = 1e-6;
  s.Mc0_N_m = -2e-4;
  s.M_ta_N_m = 1e-4;
  s.M_muc_N_m = 3e-5;
  s.M_r_N_m = 4e-3;
  s.force0_N = {0.5, 0.25, 0.125};
  CHECK(json(s) == json::parse(R"({"length": 0.016, "shear_stiffness": 2.5, "Phi": 0.125, "mu_c": 1e-6,
                                   "Mc0": -2e-4, "M_ta": 1e-4, "M_muc": 3e-5, "M_r": 4e-3,
                                   "F0": {"muc": 0.5, "lig": 0.25, "ta": 0.125}})"));

  BeamSolverResult r;
  r.status = SolverStatus::converged;
  r.message = "ok";
  r.newton_iterations = 7;
  r.residual_norm = 1e-12;
  r.residual_reference = 2.0;
  r.last_correction_m = 3e-15;
  r.accuracy_bound_m = 0;
  const json jr = r;
  CHECK(jr == json::parse(R"({"status": "converged", "message": "ok", "newton_iterations": 7, "residual_norm": 1e-12,
                              "residual_reference": 2.0, "last_correction": 3e-15, "accuracy_bound": 0.0})"));
  CHECK(jr.at("newton_iterations").is_number_integer());  // a count stays an integer in the output

  BeamSolution sol;
  sol.contact = {0.004, 0.02, 1e-5, 3};
  sol.gap_area_m2 = 1e-6;
  sol.max_gap_m = 2e-3;
  sol.profile_s = {0, 1};
  sol.profile_gap_m = {0, 2e-3};
  sol.warnings = {"w"};
  json js = sol;
  CHECK(js.at("discretisation_error_m").is_null());  // NaN: not estimated
  CHECK(js.at("contact_length") == 0.004);
  CHECK(js.at("max_overlap") == 1e-5);
  CHECK(!js.contains("elements_in_contact"));
  CHECK(js.at("gap_profile") == json::parse(R"({"s": [0.0, 1.0], "gap": [0.0, 2e-3]})"));
  CHECK(js.at("warnings") == json::array({"w"}));
  sol.discretisation_error_m = 5e-7;
  CHECK(json(sol).at("discretisation_error_m") == 5e-7);

  BeamOptions in;
  in.load = {0.1, 0.05, 0.3};
  in.elements = 40;
  BeamResult out;
  out.solution = sol;
  // Without a mesh of its own (out.elements 0) the summary reports the input's.
  json summary = beam_summary_json(in, out, {"extra"});
  CHECK(summary.at("elements") == 40);
  CHECK(summary.at("strain") == 0.1);
  CHECK(summary.at("theta_g") == 0.05);
  CHECK(summary.at("a_ta") == 0.3);
  CHECK(summary.at("warnings") == json::array({"w", "extra"}));
  out.elements = 80;
  CHECK(beam_summary_json(in, out).at("elements") == 80);
  // Every piece's keys, none dropped or doubled: 10 input, 9 section, 7 solver, 15 solution.
  CHECK(summary.size() == 10 + 9 + 7 + 15);
}

TEST_CASE("to_json of the posture's inputs and outputs, and the run output that is a static result", "[io]") {
  CHECK(json(Activations{0.1, 0.2, 0.3, 0.4, 0.5}) ==
        json::parse(R"({"lca": 0.1, "ia": 0.2, "pca": 0.3, "ct": 0.4, "ta": 0.5})"));

  PostureStaticResult r;
  r.status = SolverStatus::converged;
  r.message = "m";
  r.iterations = 4;
  r.residual_evaluations = 9;
  r.residual_norm_N = 1e-13;
  r.outputs.strain = 0.2;
  r.outputs.strain_ct = 0.05;
  r.q.theta_a = 0.1;
  r.warnings = {"slow path"};
  r.seconds = 0.5;
  const json jr = r;
  CHECK(jr.size() == kPostureOutputColumns + 6);
  CHECK(jr.at("strain") == 0.2);
  CHECK(jr.at("strain_ct") == 0.05);
  CHECK(jr.at("status") == "converged");
  CHECK(jr.at("iterations") == 4);
  CHECK(jr.at("residual_norm") == 1e-13);
  CHECK(jr.at("warnings") == json::array({"slow path"}));
  CHECK(json(r.outputs).size() == kPostureOutputColumns);  // the CSV row's columns

  // The run output of a static result is that result, field for field.
  const PostureResult out = posture_result(r);
  CHECK(out.status == r.status);
  CHECK(out.message == r.message);
  CHECK(out.iterations == r.iterations);
  CHECK(out.residual_evaluations == r.residual_evaluations);
  CHECK(out.residual_norm_N == r.residual_norm_N);
  CHECK(out.q.theta_a == r.q.theta_a);
  CHECK(out.outputs.strain == r.outputs.strain);
  CHECK(out.warnings == r.warnings);
  CHECK(out.seconds == r.seconds);
  CHECK(out.trajectory.empty());

  PostureOptions in;
  in.overrides = {{"M_a_kg", 1e-3}};
  json summary = posture_summary_json(in, out);
  CHECK(!summary.contains("t_final"));  // a static solve has no final time
  CHECK(summary.at("overrides") == json::parse(R"({"M_a_kg": 1e-3})"));
  CHECK(summary.at("collision") == "on");
  CHECK(summary.at("collision_search") == "original");
  CHECK(summary.at("method") == "static");
  in.method = PostureMethod::dynamic;
  CHECK(posture_summary_json(in, out).at("t_final") == 0.0);
  in.overrides.clear();
  CHECK(posture_summary_json(in, out).at("overrides") == json::object());  // {} rather than null
}

TEST_CASE("to_json of the two-way report and of a fit's pieces: nulls for what is missing or infinite", "[io]") {
  TwoWayReport t;
  t.newton_iterations = 3;
  t.method = TwoWayMethod::homotopy;
  t.homotopy_points = 12;
  t.load = {1e-3, -2e-3, 5e-5};
  CHECK(json(t) == json::parse(R"({"newton_iterations": 3, "method": "homotopy", "condensed_beam_solves": 0,
                                   "homotopy": true, "homotopy_points": 12, "residual_norm": 0.0,
                                   "force_x": 1e-3, "force_y": -2e-3, "moment": 5e-5})"));

  GlottisObservation o;
  json jo = o;
  CHECK(jo.at("points") == 0);
  CHECK(jo.at("x1_range_m").is_null());
  CHECK(jo.at("pattern").is_null());
  CHECK(jo.at("max_gap").is_null());
  o.x1_m = {3e-3, 1e-3, 2e-3};
  o.x2_m = {0, 0, 0};
  o.max_gap_m = MeasuredValue{1e-3, 1e-4};
  o.pattern = ObservedPattern{Pattern::hourglass, 1e-5};
  jo = o;
  CHECK(jo.at("x1_range_m") == json::array({1e-3, 3e-3}));
  CHECK(jo.at("max_gap") == json::parse(R"({"value": 1e-3, "sigma": 1e-4})"));
  CHECK(jo.at("pattern") == json::parse(R"({"value": "hourglass", "sigma": 1e-5})"));

  ActivationDirection d;
  d.weights = {1, 0, 0, 0, 0};
  d.half_width = std::numeric_limits<double>::infinity();
  d.combination = "a_lca";
  CHECK(json(d) == json::parse(R"({"weights": {"lca": 1.0, "ia": 0.0, "pca": 0.0, "ct": 0.0, "ta": 0.0},
                                   "singular_value": 0.0, "half_width": null, "combination": "a_lca",
                                   "determination": "not determined"})"));

  FitSolution s;
  s.rms_m = std::numeric_limits<double>::quiet_NaN();
  s.intervals[1] = {0.25, 0.75};
  s.at_bound[4] = true;
  const json js = s;
  CHECK(js.at("rms_m").is_null());
  CHECK(js.at("intervals").at("ia") == json::array({0.25, 0.75}));
  CHECK(js.at("at_bound") == json::array({"ta"}));
  CHECK(!js.contains("posture"));  // the point solve's summaries are fit_summary_json's
  FitResult fr;
  CHECK(json(fr).at("identifiability").is_null());  // no solution, no best
  fr.solutions.push_back(s);
  CHECK(json(fr).at("solutions").size() == 1);
  fr.interval_ends_checked = 10;
  fr.interval_ends_moved = 1;
  fr.interval_check_fits = 40;
  const json jr = fr;  // the interval checks' counters, as integers under their own names
  CHECK(jr.at("interval_ends_checked") == json(10));
  CHECK(jr.at("interval_ends_moved") == json(1));
  CHECK(jr.at("interval_check_fits") == json(40));
  CHECK(jr.at("interval_check_fits").is_number_integer());
}

TEST_CASE("to_json of a phonation run's pieces: an empty measure is null", "[io]") {
  const json m = phonation::PhonationMeasures{};
  CHECK(m.size() == 23);
  for (const auto& [key, value] : m.items()) CHECK(value.is_null());
  phonation::PhonationCounters c;
  c.samples = 10;
  CHECK(json(c) == json::parse(R"({"samples": 10, "posture_updates": 0, "beam_solves": 0, "beam_seconds": 0.0})"));
  const json r = phonation::PhonationResult{};
  for (const char* k : {"status", "message", "oscillates", "measures", "rest_glottis", "body_cover", "counters",
                        "warnings", "seconds"})
    CHECK(r.contains(k));
  CHECK(r.size() == 9);
}

TEST_CASE("the parameter file's beam object: to_json writes the keys the reader accepts, from_json reads them", "[io]") {
  const BeamParameters b;
  const json jb = b;
  CHECK(jb == to_json(b).at("beam"));
  CHECK(jb.at("layers").at("ta") ==
        json{{"area_m2", b.layer(Layer::ta).area_m2},
             {"m_Pa", b.layer(Layer::ta).law.m_Pa},
             {"n", b.layer(Layer::ta).law.n},
             {"sigma_a_max_Pa", b.layer(Layer::ta).law.sigma_a_max_Pa}});
  CHECK(jb.size() == 11);
  CHECK(jb.at("theory") == "euler-bernoulli");

  json file = to_json(b, "Titze2006");
  file["beam"]["L0_m"] = 0.012;
  file["beam"]["layers"]["lig"]["n"] = 12.0;
  const ParameterFile f = file.get<ParameterFile>();
  CHECK(f.beam.L0_m == 0.012);
  CHECK(f.beam.layer(Layer::lig).law.n == 12.0);
  CHECK(f.posture_set == "Titze2006");
  CHECK(json(f.beam).at("layers").at("lig").at("n") == 12.0);
  file["beam"]["layers"]["ta"]["E_Pa"] = 1.0;
  CHECK_THROWS_WITH(file.get<ParameterFile>(), Catch::Contains("beam.layers.ta.E_Pa"));
}
