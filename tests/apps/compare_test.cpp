// vfbeam compare: the claims table under the paper's model and the refinements.
#include <catch2/catch.hpp>
#include <filesystem>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "reference_csv.hpp"
#include "cli_harness.hpp"

using vfbeam::test::check_rejected;
using vfbeam::test::run_cli;
using vfbeam::test::slurp;
using vfbeam::test::TempDir;
namespace fs = std::filesystem;

TEST_CASE("vfbeam compare: six models, the paper's column as vfbeam paper, CT alone, overlays", "[apps][slow]") {
  TempDir dir;
  const fs::path out = dir / "cmp";
  const auto r = run_cli("compare --elements 40 -o '" + out.string() + "'", dir);
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["status"] == "finished");
  REQUIRE(j["models"].size() == 6);
  const auto& paper = j["models"][0];
  CHECK(paper["id"] == "paper");
  CHECK(paper["theory"] == "euler-bernoulli");
  CHECK(paper["coupling"] == "one-way");
  CHECK(j["models"][5]["id"] == "combined");
  CHECK(j["models"][5]["theory"] == "timoshenko");
  CHECK(j["models"][5]["coupling"] == "two-way");
  CHECK(j["models"][5]["foundation"] == 1e4);
  CHECK(j["models"][5]["posterior_spring"] == 0.05);
  // The paper's model column is what vfbeam paper checks: every claim holds.
  REQUIRE(paper["claims"].size() == 6);
  for (const auto& [claim, holds] : paper["claims"].items()) {
    INFO(claim);
    CHECK(holds == true);
  }
  // CT alone under the paper's model: the vocal process moves toward the midline (adducted).
  CHECK(paper["ct_alone"]["direction"] == "adducted");
  CHECK(paper["ct_alone"]["theta_g_ct1"].get<double>() < paper["ct_alone"]["theta_g_ct0"].get<double>());
  for (const char* f : {"summary.md", "claims.csv", "ct_alone.csv", "levels.csv", "6_ct_overlay.svg", "2_ta_overlay.svg",
                        "combined/6_ct/branch.csv", "two-way/4_adductors/events.csv"}) {
    INFO(f);
    CHECK(fs::exists(out / f));
  }
  CHECK(slurp(out / "claims.csv").rfind("claim,model,holds,observed\n", 0) == 0);
  CHECK(slurp(out / "3_ta_hourglass_overlay.svg").rfind("<svg", 0) == 0);
  CHECK(slurp(out / "summary.md").find("## CT alone") != std::string::npos);
  // Each model really is another model: at TA = 1 the shapes differ from the paper's.
  {
    std::map<std::string, std::string> max_gap;
    const std::string levels = slurp(out / "levels.csv");
    REQUIRE(levels.rfind("maneuver,level,model,pattern,curvature,strain,theta_g,xi02,posterior_gap,max_gap,", 0) == 0);
    for (const vfbeam::test::CsvRow& row : vfbeam::test::csv_rows(levels))
      if (row.str("maneuver") == "2_ta" && row.str("level") == "1") max_gap[row.str("model")] = row.str("max_gap");
    REQUIRE(max_gap.size() == 6);
    for (const char* m : {"timoshenko", "foundation", "posterior-spring", "two-way", "combined"}) {
      INFO(m);
      CHECK(max_gap[m] != max_gap["paper"]);
    }
  }
  // A Timoshenko model under one-way coupling has the paper's posture: the same theta_G.
  CHECK(j["models"][1]["ct_alone"]["theta_g_ct1"].get<double>() ==
        Approx(paper["ct_alone"]["theta_g_ct1"].get<double>()).epsilon(1e-9));
}

TEST_CASE("vfbeam compare refuses what it sets itself and springs of zero", "[apps]") {
  TempDir dir;
  check_rejected({{"compare --coupling two-way", "--coupling"},
                  {"compare --beam-theory timoshenko", "--beam-theory"},
                  {"compare --foundation 0", "--foundation"},
                  {"compare --posterior-spring 0", "--posterior-spring"},
                  {"compare --elements 0", "--elements"}},
                 dir / "out", dir);
}
