// The batch command and its input parsers.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli_harness.hpp"
#include "vfbeam/cli/activation_path.hpp"
#include "vfbeam/core/invalid_input.hpp"

using vfbeam::InvalidInput;
using vfbeam::cli::parse_activation_grid;
using vfbeam::cli::parse_activation_table;
using vfbeam::test::check_rejected;
using vfbeam::test::run_cli;
using vfbeam::test::slurp;
using vfbeam::test::TempDir;
namespace fs = std::filesystem;

namespace {

std::vector<std::vector<std::string>> read_csv(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::string cur;
    for (char c : line) {
      if (c == ',') { f.push_back(cur); cur.clear(); }
      else cur += c;
    }
    f.push_back(cur);
    rows.push_back(f);
  }
  return rows;
}

std::size_t column(const std::vector<std::string>& header, const std::string& name) {
  for (std::size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return i;
  FAIL("no column " << name);
  return 0;
}

}  // namespace

TEST_CASE("activation grids: counts, nesting order, exact ends, errors", "[apps][batch]") {
  const auto g = parse_activation_grid("--grid", "lca=0:1:3,ta=0.2:0.4:2,ct=0.5");
  REQUIRE(g.size() == 6);
  // The first muscle named varies slowest.
  const double lca[6] = {0, 0, 0.5, 0.5, 1, 1}, ta[6] = {0.2, 0.4, 0.2, 0.4, 0.2, 0.4};
  for (int i = 0; i < 6; ++i) {
    CHECK(g[i].lca == lca[i]);
    CHECK(g[i].ta == ta[i]);
    CHECK(g[i].ct == 0.5);
    CHECK(g[i].ia == 0.0);
    CHECK(g[i].pca == 0.0);
  }
  const auto h = parse_activation_grid("--grid", "ia=0.1:0.7:7");
  REQUIRE(h.size() == 7);
  CHECK(h.front().ia == 0.1);
  CHECK(h.back().ia == 0.7);  // exactly as written, not 0.1 + 6·0.1
  CHECK(h[3].ia == Approx(0.4).epsilon(1e-15));
  CHECK(parse_activation_grid("--grid", "ta=1:0:2")[1].ta == 0.0);  // descending is fine
  CHECK(parse_activation_grid("--grid", "ta=0.3:0.3:1").size() == 1);
  for (const char* bad : {"", "lca", "lca=0:1", "lca=0:1:0", "lca=0:1:1", "lca=0:1.5:3", "lca=-0.1", "lca=0:1:x",
                          "tongue=0.2", "lca=0.1,lca=0.2", "lca=0:1:2:3"}) {
    INFO(bad);
    CHECK_THROWS_AS(parse_activation_grid("--grid", bad), InvalidInput);
  }
  CHECK_THROWS_WITH(parse_activation_grid("--grid", "lca=0:1:1000,ia=0:1:1000", 100000), Catch::Contains("at most 100000"));
}

TEST_CASE("activation tables: any column order, branch.csv names, CRLF, blank lines, located errors", "[apps][batch]") {
  const auto t = parse_activation_table("t.csv", "ta, lca\r\n0.5,0.25\r\n\r\n1,0\r\n");
  REQUIRE(t.size() == 2);
  CHECK(t[0].ta == 0.5);
  CHECK(t[0].lca == 0.25);
  CHECK(t[0].ia == 0.0);
  CHECK(t[1].ta == 1.0);
  const auto b = parse_activation_table("b.csv", "\"a_lca\",a_ia,a_pca,a_ct,a_ta\n0.1,0.2,0.3,0.4,0.5");  // no final newline
  REQUIRE(b.size() == 1);
  CHECK(b[0].pca == 0.3);
  CHECK(b[0].ta == 0.5);
  const std::vector<std::pair<std::string, std::string>> bad{
      {"", "no header"},
      {"lca,ia\n", "no data rows"},
      {"lca,jaw\n0,0\n", "unknown column 'jaw'"},
      {"lca,a_lca\n0,0\n", "given twice"},
      {"lca,ia\n0.1,0.2\n0.3\n", "line 3"},
      {"lca,ia\n0.1,0.2\n0.3,1.2\n", "line 3 column ia"},
      {"lca,ia\n0.1,x\n", "line 2 column ia"},
      {"lca,ia\n0.1,nan\n", "line 2 column ia"},
  };
  for (const auto& [text, what] : bad) {
    INFO(text);
    CHECK_THROWS_WITH(parse_activation_table("t.csv", text), Catch::Contains(what));
  }
}

TEST_CASE("vfbeam batch: one row per combination, the same numbers as vfbeam shape, any thread count", "[apps][batch]") {
  TempDir dir;
  const auto out1 = dir / "one.csv", out2 = dir / "two.csv";
  const std::string grid = "--grid lca=0:0.9:4,ia=0.6,ta=0:0.6:3";
  const auto r1 = run_cli("batch " + grid + " --threads 1 -o '" + out1.string() + "'", dir);
  REQUIRE(r1.exit_code == 0);
  const auto r2 = run_cli("batch " + grid + " --threads 2 -o '" + out2.string() + "'", dir);
  REQUIRE(r2.exit_code == 0);
  CHECK(slurp(out1) == slurp(out2));  // byte-identical for any number of threads
  const auto j = nlohmann::json::parse(r2.out);
  CHECK(j["rows"] == 12);
  CHECK(j["succeeded"] == 12);
  CHECK(j["not_converged"] == 0);
  CHECK(j["threads"] == 2);
  CHECK(j["file"] == out2.string());
  int patterns = 0;
  for (const auto& [name, n] : j["patterns"].items()) patterns += n.get<int>();
  CHECK(patterns == 12);

  const auto csv = read_csv(slurp(out1));
  REQUIRE(csv.size() == 13);
  const auto& h = csv[0];
  CHECK(h.front() == "row");
  for (const char* name : {"a_lca", "a_ia", "a_pca", "a_ct", "a_ta", "strain", "theta_g", "gap_area", "contact_length",
                           "max_gap", "posterior_gap", "pattern", "curvature", "xi02", "mu_c", "M_ta", "M_muc", "M_r",
                           "max_abs_slope", "status", "posture_status"})
    (void)column(h, name);
  // Row 8 is lca = 0.6, ia = 0.6, ta = 0.3 (lca varies slowest): cross-check with vfbeam shape.
  const auto& row = csv[8];
  CHECK(row[column(h, "row")] == "8");
  CHECK(std::stod(row[column(h, "a_lca")]) == Approx(0.6).epsilon(1e-15));
  CHECK(std::stod(row[column(h, "a_ta")]) == Approx(0.3).epsilon(1e-15));
  const auto s = run_cli("shape --lca 0.6 --ia 0.6 --ta 0.3", dir);
  REQUIRE(s.exit_code == 0);
  const auto sj = nlohmann::json::parse(s.out);
  CHECK(std::stod(row[column(h, "strain")]) == Approx(sj["posture"]["strain"].get<double>()).epsilon(1e-12));
  CHECK(std::stod(row[column(h, "theta_g")]) == Approx(sj["posture"]["theta_g"].get<double>()).epsilon(1e-12));
  CHECK(std::stod(row[column(h, "gap_area")]) == Approx(sj["beam"]["gap_area"].get<double>()).epsilon(1e-12));
  CHECK(row[column(h, "pattern")] == sj["beam"]["pattern"].get<std::string>());
  CHECK(row[column(h, "status")] == "converged");

  // A table in, CSV on stdout (no summary), progress quiet for small batches.
  std::ofstream(dir / "in.csv") << "ta,lca,ia\n0.3,0.6,0.6\n";
  const auto t = run_cli("batch --input '" + (dir / "in.csv").string() + "'", dir);
  REQUIRE(t.exit_code == 0);
  const auto tcsv = read_csv(t.out);
  REQUIRE(tcsv.size() == 2);
  CHECK(tcsv[1][column(h, "strain")] == row[column(h, "strain")]);
  CHECK(tcsv[1][column(h, "gap_area")] == row[column(h, "gap_area")]);
}

TEST_CASE("vfbeam batch: bad input is exit 2 with nothing written; an unwritable file is exit 3 before solving", "[apps][batch]") {
  TempDir dir;
  const auto out = dir / "never.csv";
  std::ofstream(dir / "bad.csv") << "lca,ia\n0.2,0.3\n0.5,7\n";
  const std::vector<std::pair<std::string, std::string>> cases{
      {"batch", "--input/--grid"},
      {"batch --grid lca=0.5 --input '" + (dir / "bad.csv").string() + "'", "--input/--grid"},
      {"batch --grid lca=0:1:0", "--grid lca count"},
      {"batch --grid jaw=0.5", "--grid"},
      {"batch --input '" + (dir / "bad.csv").string() + "'", "line 3 column ia"},
      {"batch --input '" + (dir / "missing.csv").string() + "'", "--input"},
      {"batch --grid lca=0.5 --threads -1", "--threads"},
      {"batch --grid lca=0.5 --elements 0", "--elements"},
  };
  check_rejected(cases, out, dir);
  std::ofstream(dir / "file") << "x";
  const auto r = run_cli("batch --grid lca=0:1:200 -o '" + (dir / "file" / "out.csv").string() + "'", dir);
  CHECK(r.exit_code == 3);
  CHECK(r.err.find("cannot write") != std::string::npos);
  CHECK(r.err.find("rows") == std::string::npos);  // no progress: it failed before solving
  const auto rd = run_cli("batch --grid lca=0:1:200 -o '" + dir.path.string() + "'", dir);  // a folder
  CHECK(rd.exit_code == 3);
  CHECK(rd.err.find("it is a folder") != std::string::npos);
  CHECK(rd.err.find("rows") == std::string::npos);
}
