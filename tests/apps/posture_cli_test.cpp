#include <catch2/catch.hpp>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli_harness.hpp"

using vfbeam::test::check_rejected;
using vfbeam::test::run_cli;
using vfbeam::test::TempDir;
namespace fs = std::filesystem;

TEST_CASE("vfbeam posture prints every documented JSON key, both methods agree", "[apps]") {
  TempDir dir;
  const auto s = run_cli("posture --lca 0.45 --ia 0.45 --ta 0.7", dir);
  const auto d = run_cli("posture --lca 0.45 --ia 0.45 --ta 0.7 --method dynamic", dir);
  REQUIRE(s.exit_code == 0);
  REQUIRE(d.exit_code == 0);
  const auto js = nlohmann::json::parse(s.out), jd = nlohmann::json::parse(d.out);
  for (const char* key : {"status", "set", "method", "strain", "strain_t", "strain_r", "strain_a", "theta_g",
                          "xi02", "psi02", "theta_a", "xi_a", "psi_a", "glottic_angle_deg", "pgo_area", "length"})
    CHECK(js.contains(key));
  CHECK(js["set"] == "Alzamendi2020");
  CHECK(js["method"] == "static");
  CHECK(jd["method"] == "dynamic");
  CHECK(js["strain"].get<double>() == Approx(jd["strain"].get<double>()).margin(1e-7));
  CHECK(js["xi02"].get<double>() < 0);  // the vocal processes collide
}

TEST_CASE("vfbeam posture --trajectory writes the time history", "[apps]") {
  TempDir dir;
  const auto file = dir / "traj.csv";
  const auto r = run_cli("posture --ta 0.5 --method dynamic --trajectory '" + file.string() +
                             "' --trajectory-interval 0.01 --format csv", dir);
  REQUIRE(r.exit_code == 0);
  CHECK(r.out.rfind("status,set,method,strain,", 0) == 0);
  const std::string csv = vfbeam::test::slurp(file);
  CHECK(csv.rfind("t,strain,strain_t,strain_r,strain_a,theta_g,xi02,", 0) == 0);
  CHECK(std::count(csv.begin(), csv.end(), '\n') > 50);
}

TEST_CASE("bad posture input: clear message, exit 2, no output", "[apps]") {
  TempDir dir;
  const auto file = dir / "out.json";
  const std::vector<std::pair<std::string, std::string>> cases{
      {"posture --lca 1.5", "--lca"},          {"posture --ia -0.1", "--ia"},
      {"posture --pca nan", "--pca"},          {"posture --ct x", "--ct"},
      {"posture --ta 2", "--ta"},              {"posture --set Titze2007", "--set"},
      {"posture --method euler", "--method"},  {"posture --collision maybe", "--collision"},
      {"posture --trajectory t.csv", "--trajectory"},
      {"posture --collision-search newton", "--collision-search"},
  };
  check_rejected(cases, file, dir);
}

TEST_CASE("beam --theta0 posture uses the rest half-angle of the posture set", "[apps]") {
  TempDir dir;
  const auto r = run_cli("beam --strain -0.07556 --theta-g 0.03964 --a-ta 0 --theta0 posture", dir);
  REQUIRE(r.exit_code == 0);
  CHECK(nlohmann::json::parse(r.out)["theta0"].get<double>() == Approx(0.247890).margin(5e-7));
  const auto bad = run_cli("beam --strain 0 --theta-g 0.1 --a-ta 0 --theta0 rest", dir);
  CHECK(bad.exit_code == 2);
  CHECK(bad.err.find("--theta0") != std::string::npos);
}

TEST_CASE("vfbeam posture --method fixed-step reproduces the original transient at 1 s", "[apps]") {
  TempDir dir;
  // docs/posture.md §12.1, case 2 at step 8820 (1 s at 8820 Hz), the original code under Octave.
  const auto r = run_cli("posture --lca 0.7 --ia 0.7 --ct 0.5 --ta 0.5 --method fixed-step --duration 1", dir);
  CHECK(r.exit_code == 1);  // the run ends before the steady-state test is met, and says so
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["method"] == "fixed-step");
  CHECK(j["status"] == "time_limit");
  CHECK(j["strain"].get<double>() == Approx(4.4445288186e-02).epsilon(1e-9));
  CHECK(j["xi02"].get<double>() == Approx(-1.4394478585e-04).epsilon(1e-9));
  const auto bad = run_cli("posture --method fixed-step --fs 1500", dir);
  CHECK(bad.exit_code == 2);
  CHECK(bad.err.find("--fs") != std::string::npos);
}
