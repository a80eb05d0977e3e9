#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli_harness.hpp"

using vfbeam::test::check_rejected;
using vfbeam::test::run_cli;
using vfbeam::test::TempDir;
namespace fs = std::filesystem;

TEST_CASE("vfbeam beam prints the JSON summary with every documented key", "[apps]") {
  TempDir dir;
  const auto r = run_cli("beam --strain -0.36849 --theta-g 0.18333 --a-ta 1", dir);
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  for (const char* key : {"status", "newton_iterations", "elements", "length", "theta_g", "theta0", "mu_c",
                          "Mc0", "M_ta", "M_muc", "M_r", "gap_area", "contact_length", "contact_force",
                          "max_overlap", "curvature", "pattern", "gap_profile"})
    CHECK(j.contains(key));
  CHECK(j["status"] == "converged");
  CHECK(j["elements"] == 100);
  CHECK(j["pattern"] == "posterior-opening");
  CHECK(j["curvature"] == "concave");
  CHECK(j["gap_profile"]["s"].size() == 21);
  CHECK(j["gap_profile"]["gap"].size() == 21);
  CHECK(j["gap_profile"]["s"][1].get<double>() == Approx(0.05));
}

TEST_CASE("vfbeam beam --format csv writes one row per node to -o FILE", "[apps]") {
  TempDir dir;
  const auto file = dir / "profile.csv";
  const auto r = run_cli("beam --strain -0.07556 --theta-g 0.03964 --a-ta 0 --elements 40 --format csv -o '" +
                             file.string() + "'", dir);
  REQUIRE(r.exit_code == 0);
  CHECK(r.out.empty());
  const std::string csv = vfbeam::test::slurp(file);
  CHECK(csv.rfind("x,w,dw,d2w,Mc,q,x1,x2\n", 0) == 0);
  CHECK(std::count(csv.begin(), csv.end(), '\n') == 42);  // header + 41 nodes
}

TEST_CASE("bad input is rejected with the parameter named, exit 2 and no output file", "[apps]") {
  TempDir dir;
  const auto file = dir / "out.json";
  {
    std::ofstream(dir / "malformed.json") << "{\"beam\": {\"L0_m\": 0.015,";
    std::ofstream(dir / "unknown.json") << "{\"beam\": {\"L0\": 0.015}}";
    std::ofstream(dir / "negative.json") << "{\"beam\": {\"layers\": {\"ta\": {\"area_m2\": -1}}}}";
    std::ofstream(dir / "stiffness.json") << "{\"beam\": {\"K_col_N_per_m2\": 0}}";
  }
  const std::string base = "beam --theta-g 0.1 --a-ta 0.2 ";
  const std::vector<std::pair<std::string, std::string>> cases{
      {base + "--strain abc", "--strain"},
      {base + "--strain nan", "--strain"},
      {base + "--strain -1", "--strain"},
      {base + "--strain -1.5", "--strain"},
      {"beam --strain 0 --theta-g 0.1 --a-ta 1.5", "--a-ta"},
      {"beam --strain 0 --theta-g 0.1 --a-ta -0.1", "--a-ta"},
      {"beam --strain 0 --theta-g inf --a-ta 0.1", "--theta-g"},
      {base + "--strain 0 --elements 0", "--elements"},
      {base + "--strain 0 --elements 2.5", "--elements"},
      {base + "--strain 0 --anterior sideways", "--anterior"},
      {base + "--strain 0 --format xml", "--format"},
      {base + "--strain 0 --closure-threshold -1", "--closure-threshold"},
      {base + "--strain 0 --params '" + (dir / "missing.json").string() + "'", "--params"},
      {base + "--strain 0 --params '" + (dir / "malformed.json").string() + "'", "--params"},
      {base + "--strain 0 --params '" + (dir / "unknown.json").string() + "'", "beam.L0"},
      {base + "--strain 0 --params '" + (dir / "negative.json").string() + "'", "beam.layers.ta.area_m2"},
      {base + "--strain 0 --params '" + (dir / "stiffness.json").string() + "'", "beam.K_col_N_per_m2"},
  };
  check_rejected(cases, file, dir);
  const auto missing = run_cli("beam --theta-g 0.1 --a-ta 0.2", dir);
  CHECK(missing.exit_code == 2);
  CHECK(missing.err.find("--strain") != std::string::npos);
}

TEST_CASE("a solve that does not converge says so and prints only when asked", "[apps]") {
  TempDir dir;
  const auto file = dir / "out.json";
  const std::string args = "beam --strain -0.36849 --theta-g 0.18333 --a-ta 1 --max-newton-iterations 1 ";
  const auto quiet = run_cli(args + "-o '" + file.string() + "'", dir);
  CHECK(quiet.exit_code == 1);
  CHECK(quiet.err.find("max_iterations") != std::string::npos);
  CHECK_FALSE(fs::exists(file));
  const auto loud = run_cli(args + "--allow-unconverged", dir);
  CHECK(loud.exit_code == 1);
  CHECK(nlohmann::json::parse(loud.out)["status"] == "max_iterations");
}

TEST_CASE("an unwritable output path is an error that leaves nothing behind", "[apps]") {
  TempDir dir;
  const auto r = run_cli("beam --strain 0 --theta-g 0.1 --a-ta 0.2 -o '" + (dir / "no/such/dir/x.json").string() + "'", dir);
  CHECK(r.exit_code == 3);
  CHECK(r.err.find("cannot write") != std::string::npos);
}

TEST_CASE("vfbeam params round-trips through --params", "[apps]") {
  TempDir dir;
  const auto pfile = dir / "params.json";
  REQUIRE(run_cli("params -o '" + pfile.string() + "'", dir).exit_code == 0);
  const auto a = run_cli("beam --strain -0.2 --theta-g 0.05 --a-ta 0.3", dir);
  const auto b = run_cli("beam --strain -0.2 --theta-g 0.05 --a-ta 0.3 --params '" + pfile.string() + "'", dir);
  REQUIRE(a.exit_code == 0);
  CHECK(a.out == b.out);
}

TEST_CASE("an existing output file is replaced only by a complete one", "[apps]") {
  TempDir dir;
  const auto file = dir / "keep.json";
  std::ofstream(file) << "previous";
  const auto bad = run_cli("beam --strain x --theta-g 0.1 --a-ta 0.2 -o '" + file.string() + "'", dir);
  CHECK(bad.exit_code == 2);
  CHECK(vfbeam::test::slurp(file) == "previous");
  const auto good = run_cli("beam --strain 0 --theta-g 0.1 --a-ta 0.2 -o '" + file.string() + "'", dir);
  CHECK(good.exit_code == 0);
  CHECK(nlohmann::json::parse(vfbeam::test::slurp(file))["status"] == "converged");
  // No temporary files are left behind.
  int entries = 0;
  for (const auto& e : fs::directory_iterator(dir.path)) { (void)e; ++entries; }
  CHECK(entries == 1);
}

TEST_CASE("the foundation and the posterior spring reach the beam, from the flags and from the parameter file", "[apps]") {
  TempDir dir;
  // The Euler-Bernoulli row of tests/reference/variant_cases.csv (k_f = 1e4, K_p = 0.02).
  const std::string load = "beam --strain -0.3685 --theta-g 0.1833 --a-ta 1 ";
  const auto flags = run_cli(load + "--foundation 1e4 --posterior-spring 0.02", dir);
  REQUIRE(flags.exit_code == 0);
  const auto j = nlohmann::json::parse(flags.out);
  CHECK(j["theory"] == "euler-bernoulli");
  CHECK(j["foundation"] == 1e4);
  CHECK(j["posterior_spring"] == 0.02);
  CHECK(j["gap_profile"]["gap"][10].get<double>() == Approx(1.7620540935e-04).margin(1e-6));
  CHECK(j["gap_profile"]["gap"][20].get<double>() == Approx(1.7266025605e-03).margin(1e-6));
  std::ofstream(dir / "refined.json") << R"({"beam": {"foundation_N_per_m2": 1e4, "K_p_N_m_per_rad": 0.02}})";
  const auto file = run_cli(load + "--params '" + (dir / "refined.json").string() + "'", dir);
  REQUIRE(file.exit_code == 0);
  CHECK(nlohmann::json::parse(file.out) == j);
  const auto plain = nlohmann::json::parse(run_cli(load, dir).out);
  CHECK(plain["foundation"] == 0.0);
  CHECK(plain["posterior_spring"] == 0.0);
  CHECK(plain["gap_profile"] != j["gap_profile"]);

  std::ofstream(dir / "soft.json") << R"({"beam": {"foundation_N_per_m2": -5}})";
  check_rejected({{load + "--foundation -1", "--foundation"},
                  {load + "--foundation 1e9", "--foundation"},
                  {load + "--posterior-spring nan", "--posterior-spring"},
                  {load + "--posterior-spring 2", "--posterior-spring"},
                  {load + "--params '" + (dir / "soft.json").string() + "'", "beam.foundation_N_per_m2"}},
                 dir / "out.json", dir);
}

TEST_CASE("the Timoshenko beam from the flags and from the parameter file, with S and Phi in the summary", "[apps]") {
  TempDir dir;
  // The first Timoshenko row of tests/reference/variant_cases.csv (no foundation, no spring).
  const std::string load = "beam --strain -0.0756 --theta-g 0.0396 --a-ta 0 ";
  const auto flags = run_cli(load + "--beam-theory timoshenko --poisson 0.49 --shear-correction 0.8333333333333334", dir);
  REQUIRE(flags.exit_code == 0);
  const auto j = nlohmann::json::parse(flags.out);
  CHECK(j["theory"] == "timoshenko");
  CHECK(j["gap_profile"]["gap"][12].get<double>() == Approx(8.8587307508e-04).margin(1e-6));
  CHECK(j["gap_profile"]["gap"][20].get<double>() == Approx(5.4895010015e-04).margin(1e-6));
  // Phi = 12 mu_c / (S L^2) from the summary's own mu_c, S and length.
  const double L = j["length"].get<double>();
  CHECK(j["Phi"].get<double>() == Approx(12 * j["mu_c"].get<double>() / (j["shear_stiffness"].get<double>() * L * L)));
  std::ofstream(dir / "timo.json") << R"({"beam": {"theory": "timoshenko", "poisson": 0.49, "shear_correction": 0.8333333333333334}})";
  const auto file = run_cli(load + "--params '" + (dir / "timo.json").string() + "'", dir);
  REQUIRE(file.exit_code == 0);
  CHECK(nlohmann::json::parse(file.out) == j);
  const auto plain = nlohmann::json::parse(run_cli(load, dir).out);
  CHECK(plain["theory"] == "euler-bernoulli");
  CHECK(plain["shear_stiffness"] == j["shear_stiffness"]);  // a section property in both theories
  CHECK(std::abs(plain["max_gap"].get<double>() - j["max_gap"].get<double>()) > 1e-5);  // shear is large
  // kappa reaches the shear stiffness: S is proportional to it.
  const auto soft = nlohmann::json::parse(run_cli(load + "--beam-theory timoshenko --shear-correction 0.5", dir).out);
  CHECK(soft["shear_stiffness"].get<double>() == Approx(0.6 * j["shear_stiffness"].get<double>()));
  CHECK(soft["max_gap"] != j["max_gap"]);

  std::ofstream(dir / "bad_theory.json") << R"({"beam": {"theory": "reissner"}})";
  std::ofstream(dir / "bad_nu.json") << R"({"beam": {"poisson": 0.5}})";
  check_rejected({{load + "--beam-theory thick", "--beam-theory"},
                  {load + "--poisson 0.5", "--poisson"},
                  {load + "--poisson -0.1", "--poisson"},
                  {load + "--shear-correction 0", "--shear-correction"},
                  {load + "--shear-correction 1.5", "--shear-correction"},
                  {load + "--params '" + (dir / "bad_theory.json").string() + "'", "beam.theory"},
                  {load + "--params '" + (dir / "bad_nu.json").string() + "'", "beam.poisson"}},
                 dir / "out.json", dir);
}
