// vfbeam boundaries: its files, its summary and its refusals.
#include <catch2/catch.hpp>
#include <filesystem>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "cli_harness.hpp"

using vfbeam::test::check_rejected;
using vfbeam::test::run_cli;
using vfbeam::test::slurp;
using vfbeam::test::TempDir;
namespace fs = std::filesystem;

TEST_CASE("vfbeam boundaries writes boundaries.csv and map.svg and summarises the curves", "[apps]") {
  TempDir dir;
  const fs::path out = dir / "b";
  const auto r = run_cli("boundaries --x pca --y ta --fixed lca=0.45,ia=0.45 --coarse 6 --elements 30 -o '" + out.string() + "'", dir);
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["status"] == "converged");
  CHECK(j["point_solves"] == 36);
  CHECK(j["solves"] == j["point_solves"].get<int>() + j["linearizations"].get<int>());
  REQUIRE(j["curves"].get<int>() > 0);
  CHECK(j["curve_list"].size() == j["curves"].get<std::size_t>());
  CHECK(j["x"]["muscles"] == "a_pca");
  CHECK(j["y"]["muscles"] == "a_ta");
  const std::string csv = slurp(out / "boundaries.csv");
  REQUIRE(csv.rfind("curve,index,a_x,a_y,from,to,indicator\n", 0) == 0);
  std::size_t rows = 0;
  std::istringstream lines(csv);
  for (std::string line; std::getline(lines, line);) ++rows;
  CHECK(rows - 1 == j["points"].get<std::size_t>());
  const std::string svg = slurp(out / "map.svg");
  CHECK(svg.rfind("<svg", 0) == 0);
  CHECK(svg.find("class=\"boundary\"") != std::string::npos);
}

TEST_CASE("bad boundaries input: the option named, exit 2, nothing written", "[apps]") {
  TempDir dir;
  check_rejected({{"boundaries --x lca,jaw", "--x"},
                  {"boundaries --x lca --y lca", "--y"},
                  {"boundaries --x-range 1:0", "--x-range"},
                  {"boundaries --y-range 0:2", "--y-range"},
                  {"boundaries --fixed ta=0.5", "--fixed"},
                  {"boundaries --resolution 0", "--resolution"},
                  {"boundaries --coarse 2", "--coarse"},
                  {"boundaries --elements 0", "--elements"}},
                 dir / "out", dir);
}
