// vfbeam fit through the command line: a real run (JSON keys, the truth inside the intervals,
// the figure), a features file, and bad input (exit 2, the option named, no output).
#include <algorithm>
#include <array>
#include <optional>
#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include "reference_csv.hpp"
#include "apps/cli_harness.hpp"
#include "vfbeam/cli/fit_input.hpp"

using namespace vfbeam::test;

namespace {

/// Every fourth node of `vfbeam shape --format csv` at the given activations (40 elements),
/// as an observation file with header x1,x2; the first `from` of the fold's nodes left out.
std::string observation_csv(const std::string& activations, const TempDir& dir, int from = 0) {
  const CliRun r = run_cli("shape --format csv --elements 40 " + activations, dir);
  REQUIRE(r.exit_code == 0);
  std::stringstream out;
  out << "x1,x2\n";
  const std::vector<vfbeam::test::CsvRow> nodes = vfbeam::test::csv_rows(r.out);  // x,w,dw,d2w,Mc,q,x1,x2
  for (int k = 0; k < static_cast<int>(nodes.size()); ++k) {
    if (k % 4 != 0 || k < from) continue;
    out << nodes[static_cast<std::size_t>(k)].str("x1") << "," << nodes[static_cast<std::size_t>(k)].str("x2") << "\n";
  }
  return out.str();
}

void write(const std::filesystem::path& p, const std::string& text) { std::ofstream(p) << text; }

}  // namespace

TEST_CASE("vfbeam fit recovers the activations of a computed shape and writes its figure", "[apps][fit]") {
  TempDir dir;
  write(dir / "obs.csv", observation_csv("--lca 0.3 --ia 0.3 --ct 0.3 --ta 0.1", dir));
  const CliRun r = run_cli("fit --observed '" + (dir / "obs.csv").string() +
                               "' --elements 40 --starts 4 --free ct,ta --fixed lca=0.3,ia=0.3 -o '" +
                               (dir / "fit.json").string() + "' --figure '" + (dir / "fit.svg").string() + "'",
                           dir);
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const nlohmann::json j = nlohmann::json::parse(slurp(dir / "fit.json"));
  for (const char* k : {"status", "message", "solutions", "identifiability", "evaluations", "seconds", "free", "fixed"})
    CHECK(j.contains(k));
  CHECK(j["elements"] == 40);  // the mesh of the solutions (no --accuracy: --elements')
  CHECK(j["fit_runs"] == 1);
  double worst = 0;  // the largest estimate over the reported solutions
  for (const auto& sol : j["solutions"]) worst = std::max(worst, sol["beam"]["discretisation_error_m"].get<double>());
  CHECK(j["discretisation_error_m"].get<double>() == worst);
  CHECK(j["status"] == "converged");
  const nlohmann::json& best = j["solutions"][0];
  for (const char* k : {"activations", "cost", "rms_m", "pattern", "intervals", "posture", "beam", "identifiability"})
    CHECK(best.contains(k));
  CHECK(best["rms_m"].get<double>() < 1e-7);  // data without noise (node values to 17 digits)
  CHECK(best["activations"]["ct"].get<double>() == Approx(0.3).margin(1e-4));
  CHECK(best["activations"]["ta"].get<double>() == Approx(0.1).margin(1e-4));
  CHECK(best["intervals"]["lca"][0] == 0.3);  // fixed
  for (const char* m : {"ct", "ta"}) {
    CHECK(best["intervals"][m][0].get<double>() <= best["activations"][m].get<double>());
    CHECK(best["intervals"][m][1].get<double>() >= best["activations"][m].get<double>());
  }
  CHECK(j["identifiability"]["singular_values"].size() == 2);
  CHECK(j["identifiability"]["directions"].size() == 2);
  const std::string svg = slurp(dir / "fit.svg");
  CHECK(svg.rfind("<svg", 0) == 0);
  CHECK(svg.find("observed") != std::string::npos);
}

TEST_CASE("vfbeam fit takes a features file alone and a partial observation", "[apps][fit]") {
  TempDir dir;
  write(dir / "features.json",
        R"({"pattern": "hourglass", "posterior_gap": {"value": 4.3e-4, "sigma": 5e-5},
            "glottic_angle_deg": {"value": 7.3, "sigma": 1.0}})");
  CliRun r = run_cli("fit --features '" + (dir / "features.json").string() +
                         "' --elements 40 --starts 3 --free ct,ta --fixed lca=0.3,ia=0.3",
                     dir);
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  nlohmann::json j = nlohmann::json::parse(r.out);
  CHECK(j["solutions"][0]["rms_m"].is_null());
  CHECK(j["observation"]["pattern"]["value"] == "hourglass");
  // The posterior half of the fold only.
  write(dir / "post.csv", observation_csv("--lca 0.3 --ia 0.3 --ct 0.3 --ta 0.1", dir, 20));
  r = run_cli("fit --observed '" + (dir / "post.csv").string() + "' --elements 40 --starts 3 --free ct,ta --fixed lca=0.3,ia=0.3", dir);
  REQUIRE(r.exit_code == 0);
  j = nlohmann::json::parse(r.out);
  CHECK(j["solutions"][0]["activations"]["ct"].get<double>() == Approx(0.3).margin(1e-3));
}

TEST_CASE("vfbeam fit refuses bad input with exit code 2 and writes nothing", "[apps][fit]") {
  TempDir dir;
  write(dir / "empty.csv", "x1,x2\n");
  write(dir / "one.csv", "x1,x2\n0.005,0.0003\n");
  write(dir / "far.csv", "x1,x2\n0.005,0.0003\n0.05,0.0004\n");
  write(dir / "nan.csv", "x1,x2\n0.005,nan\n0.01,0.0004\n");
  write(dir / "cols.csv", "x,x2\n0.005,0.0003\n0.01,0.0004\n");
  write(dir / "ok.csv", "x1,x2\n0.005,0.0003\n0.01,0.0004\n");
  write(dir / "typo.json", R"({"posterior_gapp": {"value": 1e-4, "sigma": 1e-5}})");
  write(dir / "overflow.json", R"({"max_gap": {"value": 7777e77777777, "sigma": 1e-5}})");  // found by fuzzing
  const std::string ok = "fit --elements 20 --observed '" + (dir / "ok.csv").string() + "'";
  auto obs = [&](const char* f) { return "fit --elements 20 --observed '" + (dir / f).string() + "'"; };
  check_rejected({{obs("empty.csv"), "no data rows"},
                  {obs("one.csv"), "--observed"},
                  {obs("far.csv"), "--observed point 2 x1"},
                  {obs("nan.csv"), "column x2"},
                  {obs("cols.csv"), "unknown column 'x'"},
                  {obs("missing.csv"), "--observed"},
                  {"fit --elements 20", "--observed"},
                  {ok + " --noise -1e-5", "--noise"},
                  {ok + " --noise 0", "--noise"},
                  {ok + " --free ''", "--free"},
                  {ok + " --free lca,xyz", "--free"},
                  {ok + " --free lca --fixed lca=0.2", "--fixed"},
                  {ok + " --fixed ct=1.5", "--fixed"},
                  {ok + " --bounds lca=0.8:0.2", "--bounds lca"},
                  {ok + " --prior ta=0.5:0", "--prior ta sigma"},
                  {ok + " --starts 0", "--starts"},
                  {ok + " --bounds ct=0.1:0.9,CT=0:0.5", "names ct twice"},
                  {ok + " --accuracy 1e-8", "--accuracy"},  // with --elements
                  {"fit --observed '" + (dir / "ok.csv").string() + "' --accuracy 2e-4", "--accuracy"},
                  {ok + " --features '" + (dir / "typo.json").string() + "'", "unknown feature 'posterior_gapp'"},
                  {ok + " --features '" + (dir / "overflow.json").string() + "'", "not valid JSON"}},
                 dir / "out.json", dir);
}

TEST_CASE("observed tables: units in the header, any letter case, semicolons or tabs, other columns ignored, shape piped in", "[apps]") {
  using vfbeam::cli::parse_observed_csv;
  for (const char* text : {"x1,x2\n0.001,0.0002\n0.002,0.0003\n", "X1 [mm],x2 [um]\n1,200\n2,300\n",
                           "x1_mm;X2_mm\n1;0,2\n2;0,3\n", "x2 (m)\tx1\n0.0002\t0.001\n0.0003\t0.002\n"}) {
    INFO(text);
    vfbeam::GlottisObservation o;
    parse_observed_csv("o.csv", text, o);
    REQUIRE(o.x1_m.size() == 2);
    CHECK(o.x1_m[0] == Approx(0.001).epsilon(1e-14));
    CHECK(o.x2_m[1] == Approx(0.0003).epsilon(1e-14));
  }
  vfbeam::GlottisObservation o;
  std::vector<std::string> warnings;
  parse_observed_csv("o.csv", "x,w,x1,x2\n0,0,0.001,0.0002\n1,1,0.002,0.0003\n", o, &warnings);
  REQUIRE(warnings.size() == 1);
  CHECK(warnings[0] == "o.csv: columns 'x', 'w' are not x1 or x2 and ignored");
  CHECK_THROWS_WITH(parse_observed_csv("o.csv", "x1 [furlong],x2\n1,2\n", o), Catch::Contains("has the unit 'furlong'"));
  // The shape's CSV profile piped into the fit.
  TempDir dir;
  const std::string cmd = std::string("'") + VFBEAM_EXECUTABLE + "' shape --lca 0.6 --ia 0.6 --ta 0.1 --elements 40 --format csv | '" +
                          VFBEAM_EXECUTABLE + "' fit --observed - --elements 40 --free lca,ta --fixed ia=0.6 --starts 4 -o '" +
                          (dir / "fit.json").string() + "' 2> '" + (dir / "err").string() + "'";
  const int status = std::system(cmd.c_str());
  REQUIRE(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 0);
  const auto j = nlohmann::json::parse(vfbeam::test::slurp(dir / "fit.json"));
  CHECK(j["solutions"][0]["activations"]["lca"].get<double>() == Approx(0.6).margin(1e-4));
  CHECK(j["solutions"][0]["activations"]["ta"].get<double>() == Approx(0.1).margin(1e-4));
  CHECK(vfbeam::test::slurp(dir / "err").find("columns 'x', 'w', 'dw', 'd2w', 'Mc', 'q' are not x1 or x2 and ignored") !=
        std::string::npos);
}

TEST_CASE("vfbeam fit --profile writes every minimum's half-gap with its one-sigma band", "[apps][fit]") {
  TempDir dir;
  write(dir / "obs.csv", observation_csv("--lca 0.3 --ia 0.3 --ct 0.3 --ta 0.1", dir));
  const CliRun r = run_cli("fit --observed '" + (dir / "obs.csv").string() +
                               "' --elements 40 --starts 4 --free ct,ta --fixed lca=0.3,ia=0.3 -o '" +
                               (dir / "fit.json").string() + "' --profile '" + (dir / "profile.csv").string() + "'",
                           dir);
  REQUIRE(r.exit_code == 0);
  const nlohmann::json j = nlohmann::json::parse(slurp(dir / "fit.json"));
  const std::string csv = slurp(dir / "profile.csv");
  REQUIRE(csv.rfind("solution,x1_m,x2_m,band_lo_m,band_hi_m\n", 0) == 0);
  // One row per band point of each solution, the values of the JSON's band.
  std::size_t rows = 0, first = 0;
  for (std::size_t b = csv.find('\n') + 1, e; b < csv.size(); b = e + 1) {
    e = csv.find('\n', b);
    const std::string line = csv.substr(b, e - b);
    ++rows;
    if (line.rfind("1,", 0) != 0) continue;
    std::vector<double> v;
    for (std::size_t c = 0, d; c <= line.size(); c = d + 1) {
      d = line.find(',', c);
      if (d == std::string::npos) d = line.size();
      v.push_back(std::stod(line.substr(c, d - c)));
    }
    const auto& band = j["solutions"][0]["band"];
    CHECK(v[1] == Approx(band["x1_m"][first].get<double>()).epsilon(1e-15));
    CHECK(v[2] == Approx(band["x2_m"][first].get<double>()).epsilon(1e-15));
    const double sigma = band["sigma_m"][first].get<double>();
    CHECK(v[3] == Approx(v[2] - sigma).margin(1e-18));
    CHECK(v[4] == Approx(v[2] + sigma).margin(1e-18));
    ++first;
  }
  CHECK(first == 41);
  CHECK(rows == 41 * j["solutions"].size());
  // - for both outputs would mix them.
  const CliRun mixed = run_cli("fit --observed '" + (dir / "obs.csv").string() + "' --profile -", dir);
  CHECK(mixed.exit_code == 2);
  CHECK(mixed.err.find("--profile") != std::string::npos);
}

TEST_CASE("the fit's --bounds and --prior name muscles in any letter case, with or without a_, spaces around", "[apps]") {
  vfbeam::PerMuscle<double> lower{0, 0, 0, 0, 0}, upper{1, 1, 1, 1, 1};
  vfbeam::cli::parse_bounds("--bounds", "CT=0.1:0.9, a_ta=0:0.5", lower, upper);
  CHECK(lower == std::array<double, 5>{0, 0, 0, 0.1, 0});
  CHECK(upper == std::array<double, 5>{1, 1, 1, 0.9, 0.5});
  vfbeam::PerMuscle<std::optional<vfbeam::ActivationPrior>> priors;
  vfbeam::cli::parse_priors("--prior", " A_LCA=0.5:0.1", priors);
  REQUIRE(priors[vfbeam::Muscle::lca]);
  CHECK(priors[vfbeam::Muscle::lca]->mean == 0.5);
  CHECK(!priors[vfbeam::Muscle::ia]);
  CHECK_THROWS_WITH(vfbeam::cli::parse_bounds("--bounds", "jaw=0:1", lower, upper), Catch::Contains("unknown muscle 'jaw'"));
}
