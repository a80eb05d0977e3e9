// `vfbeam phonate` end to end: the JSON of a run, the replay of the reference trace through the
// command line, and bad input (exit 2 naming the option).
#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <map>

#include "apps/cli_harness.hpp"
#include "solvers/phonation/phonation_reference.hpp"

using vfbeam::test::run_cli;
using vfbeam::test::TempDir;

TEST_CASE("phonate: case A by the reference protocol, JSON and signals", "[apps][phonation]") {
  TempDir dir;
  const auto r = run_cli("phonate --lca 0.5 --ia 0.5 --ct 0.1 --ta 0.25 --glottis triangular --posture transient "
                         "--duration 0.7 --analysis 0.1 --noise off --reference-compatible --signals '" +
                             (dir / "s.csv").string() + "'",
                         dir);
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["status"] == "converged");
  CHECK(j["oscillates"] == true);
  // The reference table of docs/phonation.md §12: f0 124.7 Hz, ξ02 0.214 mm, L_g 14.41 mm, PGO 1.49 mm².
  CHECK(j["measures"]["f0_hz"].get<double>() == Approx(124.7).epsilon(0.01));
  CHECK(j["rest_glottis"]["xi02_m"].get<double>() == Approx(0.214e-3).epsilon(0.003));
  CHECK(j["rest_glottis"]["length_m"].get<double>() == Approx(14.41e-3).epsilon(0.001));
  CHECK(j["rest_glottis"]["pgo_area_m2"].get<double>() == Approx(1.49e-6).epsilon(0.005));
  CHECK(j["measures"]["spl_db"] == j["measures"]["spl_lips_db"]);
  CHECK(j["settings"]["lung_pressure_pa"] == 800.0);
  const auto sig = vfbeam::test::csv_columns(vfbeam::test::slurp(dir / "s.csv"));
  CHECK(sig.at("t_s").size() == 30870);
  for (const char* col : {"a_g_m2", "a_m_m2", "a_PGO_m2", "Ug_m3s", "Ut_m3s", "Psub_Pa", "Psup_Pa", "Pout_Pa",
                          "xu_m", "xl_m", "xb_m", "alpha_u", "alpha_l"})
    CHECK(sig.count(col) == 1);
}

TEST_CASE("phonate --replay reproduces the reference trace", "[apps][phonation]") {
  TempDir dir;
  {
    std::ofstream f(dir / "trace.csv");
    f << vfbeam::test::reference_trace_text();
  }
  const auto r = run_cli("phonate --replay '" + (dir / "trace.csv").string() + "' --reference-compatible --analysis 0.1 "
                         "--signals '" + (dir / "s.csv").string() + "'", dir);
  REQUIRE(r.exit_code == 0);
  const auto ref = vfbeam::test::csv_columns(vfbeam::test::reference_trace_text());
  const auto got = vfbeam::test::csv_columns(vfbeam::test::slurp(dir / "s.csv"));
  REQUIRE(got.at("xu_m").size() == 30870);
  for (const auto& [mine, theirs] : {std::pair{"xu_m", "xu"}, {"Ug_m3s", "Ug"}, {"Pout_Pa", "Pout"}, {"vu_ms", "vu"}}) {
    double d = 0, m = 0;
    for (std::size_t k = 0; k < 30870; ++k) {
      d = std::max(d, std::abs(got.at(mine)[k] - ref.at(theirs)[k]));
      m = std::max(m, std::abs(ref.at(theirs)[k]));
    }
    INFO(mine);
    CHECK(d / m <= 1e-7);  // both printed to 12 digits
  }
}

TEST_CASE("phonate: bad input is exit 2 naming the option", "[apps][phonation]") {
  TempDir dir;
  {
    std::ofstream f(dir / "zero.csv");
    f << "area_m2\n3e-4\n0\n2e-4\n";
  }
  const std::vector<std::pair<std::string, std::string>> cases{
      {"phonate --lung-pressure -5", "--lung-pressure"},
      {"phonate --duration 0.1 --analysis 0.2", "--analysis"},
      {"phonate --vowel Q", "--vowel"},
      {"phonate --tract '" + (dir / "zero.csv").string() + "'", "--tract"},
      {"phonate --ta 1.5", "--ta"},
      {"phonate --noise maybe", "--noise"},
  };
  for (const auto& [args, option] : cases) {
    const auto r = run_cli(args + " -o '" + (dir / "out.json").string() + "'", dir);
    INFO(args << ": " << r.err);
    CHECK(r.exit_code == 2);
    CHECK(r.err.find(option) != std::string::npos);
    CHECK(!std::filesystem::exists(dir / "out.json"));
  }
}

TEST_CASE("phonate: a steady leak is not an error: oscillates false, measures null", "[apps][phonation]") {
  TempDir dir;
  // A wide rest glottis (no adduction, CT and TA at 0.2): the folds do not oscillate.
  const auto r = run_cli("phonate --ct 0.2 --ta 0.2 --glottis triangular --duration 0.3 --analysis 0.1 --noise off", dir);
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["status"] == "converged");
  CHECK(j["oscillates"] == false);
  CHECK(j["measures"]["f0_hz"].is_null());
  CHECK(j["measures"]["h1_h2_db"].is_null());
  CHECK(j["measures"]["flow_mean_m3s"].is_number());
  CHECK(!j["warnings"].empty());
}

TEST_CASE("voice: the four rest glottises under both models, files and summary", "[apps][phonation]") {
  TempDir dir;
  const auto out = dir / "voice";
  const auto r = run_cli("voice --duration 0.3 --analysis 0.1 --noise off -o '" + out.string() + "'", dir);
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["status"] == "finished");
  REQUIRE(j["cases"].size() == 4);
  for (const char* f : {"measures.csv", "summary.md", "waveforms.svg", "spectra.svg"}) CHECK(std::filesystem::exists(out / f));
  const std::string md = vfbeam::test::slurp(out / "summary.md");
  for (const char* c : {"## bowed", "## posterior opening", "## hourglass", "## complete closure"}) CHECK(md.find(c) != std::string::npos);
  // Each case's beam rest glottis has the pattern it is named after (the paper's maneuvers).
  const std::map<std::string, std::string> pattern{
      {"bowed", "bowed"}, {"posterior_opening", "posterior-opening"}, {"hourglass", "hourglass"}, {"complete", "complete"}};
  for (const auto& c : j["cases"]) CHECK(c["beam"]["pattern"] == pattern.at(c["case"].get<std::string>()));
  // Both models of a case share the fold length and the vocal-process gap (choice 7).
  const auto csv = vfbeam::test::slurp(out / "measures.csv");
  CHECK(std::count(csv.begin(), csv.end(), '\n') == 9);
  const auto bad = run_cli("voice --lung-pressure -1 -o '" + (dir / "v2").string() + "'", dir);
  CHECK(bad.exit_code == 2);
  CHECK(bad.err.find("--lung-pressure") != std::string::npos);
}

TEST_CASE("vfbeam phonate takes the beam options of shape for the beam glottis", "[apps][phonation]") {
  TempDir dir;
  const std::string base = "phonate --lca 0.6 --ia 0.6 --ta 0.1 --duration 0.1 --analysis 0.05 --noise off";
  const auto plain = run_cli(base, dir), stiff = run_cli(base + " --foundation 1e5 --beam-theory timoshenko", dir);
  REQUIRE(plain.exit_code == 0);
  REQUIRE(stiff.exit_code == 0);
  const auto p = nlohmann::json::parse(plain.out), s = nlohmann::json::parse(stiff.out);
  CHECK(s["settings"]["foundation"] == 1e5);
  CHECK(s["settings"]["beam_theory"] == "timoshenko");
  CHECK(p["settings"]["beam_theory"] == "euler-bernoulli");
  // The rest glottis is the coupled beam's under those options: the shape's own profile.
  const auto shape = run_cli("shape --lca 0.6 --ia 0.6 --ta 0.1 --foundation 1e5 --beam-theory timoshenko", dir);
  REQUIRE(shape.exit_code == 0);
  const auto sj = nlohmann::json::parse(shape.out);
  CHECK(s["rest_glottis"]["pattern"] == sj["beam"]["pattern"]);
  CHECK(s["rest_glottis"]["profile"]["x2_m"] != p["rest_glottis"]["profile"]["x2_m"]);
  const auto bad = run_cli(base + " --closure-threshold 0.1", dir);
  CHECK(bad.exit_code == 2);
  CHECK(bad.err.find("--closure-threshold") != std::string::npos);
}
