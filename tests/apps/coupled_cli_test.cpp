#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "reference_csv.hpp"
#include "cli_harness.hpp"
#include "vfbeam/cli/activation_path.hpp"
#include "vfbeam/cli/sweep_output.hpp"
#include "vfbeam/core/invalid_input.hpp"

using vfbeam::test::check_output_refused;
using vfbeam::test::check_rejected;
using vfbeam::test::run_cli;
using vfbeam::test::TempDir;
namespace fs = std::filesystem;

TEST_CASE("vfbeam shape prints the posture and beam keys", "[apps]") {
  TempDir dir;
  const auto r = run_cli("shape --lca 0.6 --ia 0.6 --ta 0.1", dir);
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  for (const char* k : {"status", "strain", "theta_g", "xi02", "glottic_angle_deg", "pgo_area"}) CHECK(j["posture"].contains(k));
  for (const char* k : {"status", "mu_c", "M_ta", "M_r", "gap_area", "pattern", "curvature", "gap_profile"}) CHECK(j["beam"].contains(k));
  CHECK(j["beam"]["pattern"] == "hourglass");
  CHECK(j["beam"]["strain"] == j["posture"]["strain"]);
  CHECK(j["beam"]["theta_g"] == j["posture"]["theta_g"]);
  CHECK(j["beam"]["a_ta"].get<double>() == 0.1);
  const auto csv = run_cli("shape --ta 1 --format csv --elements 20", dir);
  REQUIRE(csv.exit_code == 0);
  CHECK(csv.out.rfind("x,w,dw,d2w,Mc,q,x1,x2\n", 0) == 0);
}

TEST_CASE("two-way coupling in shape, sweep and batch (--coupling): the joint solution, the one-way one beside it", "[apps]") {
  TempDir dir;
  const auto one = run_cli("shape --ta 1 --elements 40", dir);
  const auto two = run_cli("shape --ta 1 --elements 40 --coupling two-way", dir);
  REQUIRE(one.exit_code == 0);
  REQUIRE(two.exit_code == 0);
  const auto j1 = nlohmann::json::parse(one.out), j2 = nlohmann::json::parse(two.out);
  CHECK(j1["coupling"] == "one-way");
  CHECK_FALSE(j1.contains("two_way"));
  CHECK(j2["coupling"] == "two-way");
  CHECK(j2["two_way"]["status"] == "converged");
  // TA = 1 moves θ_G by 0.46 rad: plain Newton from the one-way solution diverges, the condensed
  // Newton (posture Newton with the beam re-equilibrated) converges.
  CHECK(j2["two_way"]["method"] == "condensed_newton");
  CHECK(j2["two_way"]["condensed_beam_solves"].get<int>() > 0);
  CHECK(j2["two_way"]["homotopy"] == false);
  // The one-way solution is reported as it is computed without coupling.
  CHECK(j2["one_way"]["posterior_gap"] == j1["beam"]["posterior_gap"]);
  CHECK(j2["one_way"]["posterior_reaction"] == j1["beam"]["posterior_reaction"]);
  CHECK(j2["one_way"]["theta_g"] == j1["posture"]["theta_g"]);
  // The fold's load is the posterior reaction along the fold's normal: |F| = |R_L|.
  const double fx = j2["two_way"]["force_x"], fy = j2["two_way"]["force_y"];
  CHECK(std::hypot(fx, fy) == Approx(std::abs(j2["beam"]["posterior_reaction"].get<double>())).epsilon(1e-9));
  CHECK(j2["beam"]["theta_g"] == j2["posture"]["theta_g"]);
  const fs::path out = dir / "sw";
  const auto sw = run_cli("sweep --start ta=0 --end ta=0.5 --elements 40 --coupling two-way -o '" + out.string() + "'", dir);
  REQUIRE(sw.exit_code == 0);
  CHECK(nlohmann::json::parse(sw.out)["coupling"] == "two-way");
  const auto b = run_cli("batch --grid ta=0:1:3 --elements 40 --coupling two-way -o '" + (dir / "b.csv").string() + "'", dir);
  REQUIRE(b.exit_code == 0);
  CHECK(nlohmann::json::parse(b.out)["coupling"] == "two-way");
  check_rejected({{"shape --coupling both", "--coupling"}, {"sweep --start ta=0 --end ta=1 --coupling 2", "--coupling"}},
                 dir / "out.json", dir);
}

TEST_CASE("vfbeam sweep writes branch.csv, events.csv and the requested profiles", "[apps]") {
  TempDir dir;
  const auto out = dir / "run";
  const auto r = run_cli("sweep --start lca=0.6,ia=0.6 --end lca=0.6,ia=0.6,ta=0.3 --at 0,0.5,1 -o '" + out.string() + "'", dir);
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["status"] == "finished");
  CHECK(j["requested"].size() == 3);
  // The engine's work counters: at least one residual and one linearisation per point.
  const double points = j["points"].get<double>();
  CHECK(j["work"]["residual_evaluations"].get<double>() >= points);
  CHECK(j["work"]["linearizations"].get<double>() >= points - 1);
  CHECK(j["work"]["linear_solves"].get<double>() >= j["work"]["linearizations"].get<double>());
  CHECK(j["work"]["seconds"].get<double>() > 0);
  const std::string branch = vfbeam::test::slurp(out / "branch.csv");
  CHECK(branch.rfind("lambda,a_lca,a_ia,a_pca,a_ct,a_ta,strain,theta_g,gap_area,contact_length,max_gap,posterior_gap,pattern,curvature", 0) == 0);
  CHECK(std::count(branch.begin(), branch.end(), '\n') > 20);
  const std::string events = vfbeam::test::slurp(out / "events.csv");
  CHECK(events.rfind("kind,lambda,a_lca,a_ia,a_pca,a_ct,a_ta", 0) == 0);
  CHECK(events.find("pattern_change") != std::string::npos);
  for (const char* f : {"profile_lambda_0.000000.csv", "profile_lambda_0.500000.csv", "profile_lambda_1.000000.csv"}) {
    INFO(f);
    CHECK(vfbeam::test::slurp(out / f).rfind("x,w,dw,d2w,Mc,q,x1,x2\n", 0) == 0);
  }
  CHECK_FALSE(fs::exists(out / "shapes.svg"));  // figures only when asked
}

TEST_CASE("vfbeam sweep: --at values differing in the 7th digit get two profile files", "[apps]") {
  TempDir dir;
  const auto out = dir / "run";
  const auto r = run_cli("sweep --start lca=0.6,ia=0.6 --end lca=0.6,ia=0.6,ta=0.3 --at 0.5,0.5000001 -o '" +
                             out.string() + "'", dir);
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  std::vector<std::string> names;
  for (const auto& q : j["requested"]) names.push_back(q["file"].get<std::string>());
  REQUIRE(names.size() == 2);
  CHECK(names[0] != names[1]);
  for (const std::string& f : names) {
    INFO(f);
    CHECK(vfbeam::test::slurp(out / f).rfind("x,w,dw,d2w,Mc,q,x1,x2\n", 0) == 0);
  }
  // The two profiles are those of their own lambda (the gap differs slightly).
  CHECK(vfbeam::test::slurp(out / names[0]) != vfbeam::test::slurp(out / names[1]));
  // The names: 6 decimals unless the values agree to 6; equal values share one.
  using vfbeam::cli::profile_file_name;
  CHECK(profile_file_name(0.5, {0.0, 0.5, 1.0}) == "profile_lambda_0.500000.csv");
  CHECK(profile_file_name(0.5, {0.5, 0.5000001, 0.5}) == "profile_lambda_0.5000000.csv");
  CHECK(profile_file_name(0.5000001, {0.5, 0.5000001, 0.5}) == "profile_lambda_0.5000001.csv");
  CHECK(profile_file_name(0.5, {0.5, std::nextafter(0.5, 1.0)}) != profile_file_name(std::nextafter(0.5, 1.0), {0.5, std::nextafter(0.5, 1.0)}));
}

TEST_CASE("vfbeam sweep --figures adds the shapes at the requested lambda and the moments along the branch", "[apps]") {
  TempDir dir;
  const auto out = dir / "run";
  const auto r = run_cli("sweep --start lca=0.6,ia=0.6 --end lca=0.6,ia=0.6,ta=0.2 --at 0,0.5,1 --figures -o '" +
                             out.string() + "'",
                         dir);
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  const auto files = j["files"].get<std::vector<std::string>>();
  CHECK(std::count(files.begin(), files.end(), "shapes.svg") == 1);
  CHECK(std::count(files.begin(), files.end(), "moments.svg") == 1);
  const std::string shapes = vfbeam::test::slurp(out / "shapes.svg");
  CHECK(shapes.rfind("<svg", 0) == 0);
  // One legend entry per requested lambda, named by the activations that vary along the path
  // (a_ta from 0 to 0.2), with the pattern reported for it; in both panels.
  for (const auto& q : j["requested"]) {
    char ta[32];
    std::snprintf(ta, sizeof ta, "%.4g", 0.2 * q["lambda"].get<double>());
    const std::string entry = "a_ta = " + std::string(ta) + " (" + q["pattern"].get<std::string>() + ")";
    INFO(entry);
    std::size_t count = 0;
    for (std::size_t p = shapes.find(">" + entry + "<"); p != std::string::npos; p = shapes.find(">" + entry + "<", p + 1)) ++count;
    CHECK(count == 2);
  }
  CHECK(shapes.find("half-gap x2 [\u00b5m]") != std::string::npos);
  const std::string moments = vfbeam::test::slurp(out / "moments.svg");
  for (const char* s : {">M_ta<", ">M_muc<", ">M_r<", ">lambda<"}) CHECK(moments.find(s) != std::string::npos);
}

TEST_CASE("vfbeam sweep --accuracy: the branch traced again on a finer mesh until every point's estimate meets it", "[apps]") {
  TempDir dir;
  // Timoshenko (order 2) along TA: the default 100 elements give about 2e-7 m at TA = 1.
  const auto coarse = run_cli("sweep --start ta=0 --end ta=1 --beam-theory timoshenko -o '" + (dir / "c").string() + "'", dir);
  REQUIRE(coarse.exit_code == 0);
  const auto cj = nlohmann::json::parse(coarse.out);
  CHECK(cj["elements"] == 100);
  CHECK(cj["traces"] == 1);
  const double coarse_error = cj["discretisation_error_m"].get<double>();
  CHECK(coarse_error > 2e-8);
  const auto r = run_cli("sweep --start ta=0 --end ta=1 --beam-theory timoshenko --accuracy 2e-8 -o '" + (dir / "f").string() + "'", dir);
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["elements"].get<int>() > 100);
  CHECK(j["traces"].get<int>() >= 2);
  CHECK(j["discretisation_error_m"].get<double>() <= 2e-8);
  // Every point of the branch file meets it, and the branch is the one traced on that mesh.
  const auto csv = vfbeam::test::csv_fields(vfbeam::test::slurp(dir / "f" / "branch.csv"));
  std::size_t col = 0;
  while (col < csv[0].size() && csv[0][col] != "discretisation_error_m") ++col;
  REQUIRE(col < csv[0].size());
  for (std::size_t i = 1; i < csv.size(); ++i) CHECK(std::stod(csv[i][col]) <= 2e-8);
  const auto direct = run_cli("sweep --start ta=0 --end ta=1 --beam-theory timoshenko --elements " +
                                  std::to_string(j["elements"].get<int>()) + " -o '" + (dir / "d").string() + "'",
                              dir);
  REQUIRE(direct.exit_code == 0);
  CHECK(vfbeam::test::slurp(dir / "d" / "branch.csv") == vfbeam::test::slurp(dir / "f" / "branch.csv"));
}

TEST_CASE("bad sweep input: message names the option, exit 2, nothing written", "[apps]") {
  TempDir dir;
  const auto out = dir / "never";
  const std::vector<std::pair<std::string, std::string>> cases{
      {"sweep --start lca0.5 --end lca=1", "--start"},
      {"sweep --start lca=0.5 --end tongue=1", "--end"},
      {"sweep --start lca=0.5,lca=0.2 --end lca=1", "--start"},
      {"sweep --start lca=1.5 --end lca=1", "--start"},
      {"sweep --start lca=0.5 --end lca=nan", "--end"},
      {"sweep --start lca=0 --end lca=1 --at 0,1.5", "--at"},
      {"sweep --start lca=0 --end lca=1 --at -0.1", "--at"},
      {"sweep --start lca=0 --end lca=1 --max-step 0", "--max-step"},
      {"sweep --start '' --end lca=1", "--start"},
      {"sweep --start lca=0 --end lca=1 --accuracy 1e-8 --elements 40", "--accuracy"},
      {"sweep --start lca=0 --end lca=1 --accuracy 2e-4", "--accuracy"},
  };
  check_rejected(cases, out, dir);
  // An unwritable output folder (a regular file stands in its way).
  std::ofstream(dir / "file") << "x";
  // Found out before the branch is traced: no progress line.
  check_output_refused("sweep --start lca=0 --end lca=0.2 -o '" + (dir / "file" / "sub").string() + "'", "cannot write",
                       "lambda =", dir);
  check_output_refused("paper -o '" + (dir / "file" / "sub").string() + "'", "cannot write", "maneuver", dir);
  // /proc takes no new folder, though (for root) its permission bits say it does.
  check_output_refused("sweep --start lca=0 --end lca=0.2 -o /proc/x", "cannot write '/proc/x'", "lambda =", dir);
  check_output_refused("paper -o /proc/x", "cannot write '/proc/x'", "maneuver", dir);
}

TEST_CASE("activation-list parser", "[apps]") {
  using vfbeam::cli::parse_activation_list;
  const auto a = parse_activation_list("--start", "ta=0.25,lca=1");
  CHECK(a.ta == 0.25);
  CHECK(a.lca == 1.0);
  CHECK(a.ia == 0.0);
  CHECK_THROWS_AS(parse_activation_list("--start", "ta=0.25,"), vfbeam::InvalidInput);
  CHECK_THROWS_AS(parse_activation_list("--start", "=0.2"), vfbeam::InvalidInput);
  CHECK_THROWS_AS(parse_activation_list("--start", "ta=0.2=3"), vfbeam::InvalidInput);
  CHECK(vfbeam::cli::parse_lambda_list("--at", "1,0,0.5,0.5") == std::vector<double>{0, 0.5, 1});
}

TEST_CASE("vfbeam paper writes every figure and the summary, all claims hold", "[apps][slow]") {
  TempDir dir;
  const auto out = dir / "paper";
  const auto r = run_cli("paper -o '" + out.string() + "'", dir);
  REQUIRE(r.exit_code == 0);
  CHECK(r.out.find("## The paper's claims") != std::string::npos);
  CHECK(r.out.find("| **no** |") == std::string::npos);
  for (const char* id : {"1_lca_ia", "2_ta", "3_ta_hourglass", "4_adductors", "5_pca"}) {
    INFO(id);
    CHECK(vfbeam::test::slurp(out / (std::string(id) + "_shapes.svg")).rfind("<svg", 0) == 0);
    CHECK(vfbeam::test::slurp(out / (std::string(id) + "_moments.svg")).rfind("<svg", 0) == 0);
    CHECK(fs::exists(out / id / "branch.csv"));
    CHECK(vfbeam::test::slurp(out / id / "events.csv").rfind("kind,lambda,a_lca,a_ia,a_pca,a_ct,a_ta,detail,lambda_before,in_jump\n", 0) == 0);
  }
  // The LCA = IA maneuver's contact onset lies inside its jump: marked, with its bracket.
  int in_jump = 0;
  for (const vfbeam::test::CsvRow& e : vfbeam::test::csv_rows(vfbeam::test::slurp(out / "1_lca_ia" / "events.csv"))) {
    if (e.str("kind") != "contact_onset") continue;
    in_jump += e.str("in_jump") == "1" ? 1 : 0;
    CHECK(e.num("lambda_before") < e.num("lambda"));
  }
  CHECK(in_jump == 1);
  CHECK(vfbeam::test::slurp(out / "summary.md") == r.out);
}
