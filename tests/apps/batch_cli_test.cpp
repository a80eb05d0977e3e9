// The batch command and its input parsers.
#include <catch2/catch.hpp>
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "reference_csv.hpp"
#include "cli_harness.hpp"
#include "vfbeam/cli/activation_path.hpp"
#include "vfbeam/cli/batch_output.hpp"
#include "vfbeam/cli/svg_plot.hpp"
#include "vfbeam/core/invalid_input.hpp"

using vfbeam::InvalidInput;
using vfbeam::cli::parse_activation_grid;
using vfbeam::cli::parse_activation_table;
using vfbeam::test::check_output_refused;
using vfbeam::test::check_rejected;
using vfbeam::test::run_cli;
using vfbeam::test::slurp;
using vfbeam::test::TempDir;
namespace fs = std::filesystem;
using vfbeam::cli::pattern_map_axes;

namespace {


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
      {"jaw\n0\n", "no column names a muscle (unknown column 'jaw'"},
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
  // A column that names no muscle is ignored, with a warning naming it.
  std::vector<std::string> warnings;
  const auto extra = parse_activation_table("t.csv", "lca,jaw,Strain\n0.5,7,0.1\n", &warnings);
  REQUIRE(extra.size() == 1);
  CHECK(extra[0].lca == 0.5);
  REQUIRE(warnings.size() == 1);
  CHECK(warnings[0] == "t.csv: columns 'jaw', 'Strain' name no muscle and are ignored");
  // The messages read as sentences.
  CHECK_THROWS_WITH(parse_activation_table("t.csv", "lca,ia,ta\n0,0,0\n0,0.5\n"),
                    "t.csv line 3: the row has 2 fields, but the header has 3 columns (one field per column)");
  CHECK_THROWS_WITH(parse_activation_grid("--grid", "lca=0:1:101,ia=0:1:101,ta=0:1:101"),
                    "--grid: the grid would have at least 1030301 rows; at most 1000000 are allowed");
}

TEST_CASE("activation tables from spreadsheets: a byte-order mark, any letter case, semicolons or tabs with decimal commas, units", "[apps][batch]") {
  const auto t = parse_activation_table("s.csv", "\xEF\xBB\xBFLCA,A_Ta,Ia\r\n0.5,0.25,1\r\n");
  REQUIRE(t.size() == 1);
  CHECK(t[0].lca == 0.5);
  CHECK(t[0].ta == 0.25);
  CHECK(t[0].ia == 1.0);
  CHECK(parse_activation_table("s.csv", "\xEF\xBB\xBFta\n0.5\n")[0].ta == 0.5);
  CHECK_THROWS_WITH(parse_activation_table("s.csv", "lca,LCA\n0,0\n"), Catch::Contains("given twice"));
  // A byte-order mark only counts at the very start.
  CHECK_THROWS_WITH(parse_activation_table("s.csv", "\n\xEF\xBB\xBFta\n0.5\n"), Catch::Contains("unknown column"));
  // A locale with a decimal comma: ';' or a tab between fields, ',' as the decimal point.
  for (const char* text : {"lca;ta\n0,5;0,2\n", "\xEF\xBB\xBFLCA;TA\r\n0,5;0,2\r\n", "lca\tta\n0,5\t0.2\n",
                           "LCA [-];TA [%]\n0.5;20\n"}) {
    INFO(text);
    const auto rows = parse_activation_table("s.csv", text);
    REQUIRE(rows.size() == 1);
    CHECK(rows[0].lca == 0.5);
    CHECK(rows[0].ta == Approx(0.2).epsilon(1e-15));
  }
  // A ';' in a row of a ',' table is said.
  CHECK_THROWS_WITH(parse_activation_table("s.csv", "lca,ta\n0;1\n"),
                    Catch::Contains("s.csv line 2") && Catch::Contains("';' between fields where the header has ','"));
  CHECK_THROWS_WITH(parse_activation_table("s.csv", "lca [mm]\n0.5\n"), Catch::Contains("an activation is a fraction"));
  // The same through the command line.
  TempDir dir;
  std::ofstream(dir / "excel.csv") << "\xEF\xBB\xBFLCA,IA,TA\r\n0.5,0.5,0.2\r\n";
  std::ofstream(dir / "excel_de.csv") << "LCA;IA;TA\r\n0,5;0,5;0,2\r\n";
  const auto ok = run_cli("batch --input '" + (dir / "excel.csv").string() + "'", dir);
  CHECK(ok.exit_code == 0);
  const auto same = run_cli("batch --grid lca=0.5,ia=0.5,ta=0.2", dir);
  CHECK(ok.out == same.out);
  const auto de = run_cli("batch --input '" + (dir / "excel_de.csv").string() + "'", dir);
  CHECK(de.exit_code == 0);
  CHECK(de.out == same.out);
  // --grid with spaces and upper case.
  const auto spaced = run_cli("batch --grid 'LCA = 0.5, IA=0.5 , Ta = 0.2:0.2:1'", dir);
  CHECK(spaced.exit_code == 0);
  CHECK(spaced.out == same.out);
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

  const auto csv = vfbeam::test::csv_fields(slurp(out1));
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
  const auto tcsv = vfbeam::test::csv_fields(t.out);
  REQUIRE(tcsv.size() == 2);
  CHECK(tcsv[1][column(h, "strain")] == row[column(h, "strain")]);
  CHECK(tcsv[1][column(h, "gap_area")] == row[column(h, "gap_area")]);
  // The same table from standard input; its errors name it.
  auto from_stdin = [&](const fs::path& input) {
    std::string cmd = "'";
    cmd += VFBEAM_EXECUTABLE;
    cmd += "' batch --input - < '" + input.string() + "' > '" + (dir / "stdin.out").string() + "' 2> '" +
           (dir / "stdin.err").string() + "'";
    const int status = std::system(cmd.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  };
  REQUIRE(from_stdin(dir / "in.csv") == 0);
  CHECK(slurp(dir / "stdin.out") == t.out);
  std::ofstream(dir / "bad_in.csv") << "ta\n2\n";
  CHECK(from_stdin(dir / "bad_in.csv") == 2);
  CHECK(slurp(dir / "stdin.err").find("stdin line 2 column ta") != std::string::npos);
}

TEST_CASE("vfbeam batch: bad input is exit 2 with nothing written, an unwritable file is exit 3 before solving", "[apps][batch]") {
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
      {"batch --grid lca=0.5 --accuracy 1e-7 --elements 40", "--accuracy"},
      {"batch --grid lca=0.5 --accuracy 1e-3", "--accuracy"},
      {"batch --grid lca=0.5 --accuracy 0", "--accuracy"},
  };
  check_rejected(cases, out, dir);
  std::ofstream(dir / "file") << "x";
  // No progress line: it failed before solving.
  check_output_refused("batch --grid lca=0:1:200 -o '" + (dir / "file" / "out.csv").string() + "'", "cannot write", "rows",
                       dir);
  check_output_refused("batch --grid lca=0:1:200 -o '" + dir.path.string() + "'", "it is a folder", "rows", dir);
  // A map into a missing folder (files do not create folders): refused before solving, so the
  // CSV, which goes to stdout, is not printed either.
  const auto map = run_cli("batch --grid lca=0:1:10,ta=0:1:10 --map '" + (dir / "nodir" / "m.svg").string() + "'", dir);
  CHECK(map.exit_code == 3);
  CHECK(map.err.find("nodir' does not exist") != std::string::npos);
  CHECK(map.err.find("rows") == std::string::npos);
  CHECK(map.out.empty());
  CHECK_FALSE(fs::exists(dir / "nodir"));
}

namespace {
std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) ++n;
  return n;
}
}  // namespace

TEST_CASE("category maps: one cell per grid point, a legend of the categories used, size checks", "[apps][batch]") {
  vfbeam::cli::CategoryMap m;
  m.title = "t";
  m.x = {0, 0.5, 1};
  m.y = {0, 1};
  m.cell = {0, 1, 1, -1, 0, 0};
  m.categories = {"alpha", "beta", "gamma"};
  const std::string svg = vfbeam::cli::render_svg(m);
  CHECK(count(svg, "class=\"cell\"") == 6);
  CHECK(count(svg, "fill=\"#ffffff\" shape-rendering") == 1);  // the −1 cell is blank
  CHECK(svg.find(">alpha<") != std::string::npos);
  CHECK(svg.find(">beta<") != std::string::npos);
  CHECK(svg.find(">gamma<") == std::string::npos);  // not used, not in the legend
  CHECK(svg.find(">not converged<") != std::string::npos);
  m.cell.pop_back();
  CHECK_THROWS_AS(vfbeam::cli::render_svg(m), std::invalid_argument);
  m.cell.push_back(7);
  CHECK_THROWS_AS(vfbeam::cli::render_svg(m), std::invalid_argument);  // no name for category 7
  m.cell.back() = 0;
  m.x = {0, 1, 0.5};
  CHECK_THROWS_AS(vfbeam::cli::render_svg(m), std::invalid_argument);
}

TEST_CASE("pattern map axes: two varying activations on a full grid, co-varying muscles share an axis", "[apps][batch]") {
  const auto axes = pattern_map_axes("--map", parse_activation_grid("--grid", "lca=0:1:3,ct=0.2,ta=0:0.5:2"));
  CHECK(axes.y_muscles == std::vector<vfbeam::Muscle>{vfbeam::Muscle::lca});
  CHECK(axes.x_muscles == std::vector<vfbeam::Muscle>{vfbeam::Muscle::ta});
  CHECK(axes.y == std::vector<double>{0, 0.5, 1});
  CHECK(axes.x == std::vector<double>{0, 0.5});
  CHECK(axes.fixed_muscles == std::vector<vfbeam::Muscle>{vfbeam::Muscle::ia, vfbeam::Muscle::pca, vfbeam::Muscle::ct});
  // a_lca = a_ia in a table: one axis.
  const auto t = parse_activation_table("t.csv", "lca,ia,ta\n0,0,0\n0,0,1\n0.5,0.5,0\n0.5,0.5,1\n");
  const auto ta = pattern_map_axes("--map", t);
  CHECK(ta.y_muscles == std::vector<vfbeam::Muscle>{vfbeam::Muscle::lca, vfbeam::Muscle::ia});
  CHECK(ta.x_muscles == std::vector<vfbeam::Muscle>{vfbeam::Muscle::ta});
  for (const char* bad : {"lca,ta\n0,0\n0,1\n0.5,0\n", "lca,ta\n0,0\n0,1\n0.5,0\n0.5,1\n0.5,1\n", "lca\n0\n1\n",
                          "lca,ia,ta\n0,0,0\n1,0.5,1\n0,1,0.5\n"}) {
    INFO(bad);
    CHECK_THROWS_WITH(pattern_map_axes("--map", parse_activation_table("t.csv", bad)), Catch::Contains("--map"));
  }
}

TEST_CASE("vfbeam batch --map writes the pattern map of a 2-D grid, other batches are refused before solving", "[apps][batch]") {
  TempDir dir;
  const auto map = dir / "map.svg", csv = dir / "map.csv";
  const auto r = run_cli("batch --grid lca=0:1:5,ta=0:1:4 --map '" + map.string() + "' -o '" + csv.string() + "'", dir);
  REQUIRE(r.exit_code == 0);
  const std::string svg = slurp(map);
  CHECK(count(svg, "class=\"cell\"") == 20);
  CHECK(svg.find(">a_ta<") != std::string::npos);
  CHECK(svg.find(">a_lca<") != std::string::npos);
  // Each cell's colour is its row's pattern: as many cells of a colour as rows with that pattern.
  const auto rows = vfbeam::test::csv_fields(slurp(csv));
  const std::size_t pc = column(rows[0], "pattern");
  const std::vector<std::pair<std::string, std::string>> colours{{"complete", "#1f77b4"}, {"hourglass", "#ff7f0e"},
                                                                 {"bowed", "#2ca02c"}, {"posterior-opening", "#d62728"},
                                                                 {"open", "#9467bd"}};
  for (const auto& [pattern, colour] : colours) {
    std::size_t n = 0;
    for (std::size_t i = 1; i < rows.size(); ++i) n += rows[i][pc] == pattern ? 1 : 0;
    INFO(pattern);
    CHECK(count(svg, "fill=\"" + colour + "\" shape-rendering") == n);
  }
  for (const std::string args : {"batch --grid lca=0:1:5 --map", "batch --grid lca=0:1:3,ia=0:1:3,ta=0:1:3 --map"}) {
    INFO(args);
    const auto bad = run_cli(args + " '" + (dir / "m2.svg").string() + "' -o '" + (dir / "m2.csv").string() + "'", dir);
    CHECK(bad.exit_code == 2);
    CHECK(bad.err.find("--map") != std::string::npos);
    CHECK_FALSE(fs::exists(dir / "m2.svg"));
    CHECK_FALSE(fs::exists(dir / "m2.csv"));
  }
}

TEST_CASE("batch CSV: a row that did not converge keeps its activations and statuses, its results blank", "[apps][batch]") {
  vfbeam::BatchResult r;
  vfbeam::BatchRow ok, bad;
  ok.activations = {0.5, 0.5, 0, 0, 0.2};
  ok.status = ok.posture_status = vfbeam::SolverStatus::converged;
  ok.posture.strain = -0.1;
  ok.shape.pattern = vfbeam::Pattern::bowed;
  bad.activations = {1, 0, 0, 0, 0};
  bad.status = vfbeam::SolverStatus::max_iterations;
  bad.posture_status = vfbeam::SolverStatus::converged;
  r.rows = {ok, bad};
  const auto csv = vfbeam::test::csv_fields(vfbeam::cli::batch_csv(r));
  REQUIRE(csv.size() == 3);
  const auto& h = csv[0];
  for (std::size_t i = 1; i < 3; ++i) CHECK(csv[i].size() == h.size());
  CHECK(csv[1][column(h, "pattern")] == "bowed");
  CHECK(std::stod(csv[1][column(h, "strain")]) == -0.1);
  CHECK(csv[2][column(h, "a_lca")] == "1");
  for (const char* name : {"strain", "theta_g", "gap_area", "pattern", "curvature", "xi02", "M_r", "max_abs_slope"}) {
    INFO(name);
    CHECK(csv[2][column(h, name)].empty());
  }
  CHECK(csv[2][column(h, "status")] == "max_iterations");
  CHECK(csv[2][column(h, "posture_status")] == "converged");
}

TEST_CASE("vfbeam batch --accuracy: every row on a mesh whose estimate meets it, the elements column, the rows of shape on that mesh", "[apps][batch]") {
  TempDir dir;
  // Timoshenko converges at order 2: at 1e-9 m the contact rows need finer meshes than the
  // open ones, so the rows differ in their mesh.
  const auto r = run_cli("batch --grid lca=0:1:2,ta=0:1:2 --beam-theory timoshenko --accuracy 1e-9", dir);
  REQUIRE(r.exit_code == 0);
  const auto csv = vfbeam::test::csv_fields(r.out);
  REQUIRE(csv.size() == 5);
  const auto& h = csv[0];
  CHECK(h.back() == "elements");  // added at the end
  std::vector<int> meshes;
  for (std::size_t i = 1; i < csv.size(); ++i) {
    const int elements = std::stoi(csv[i][column(h, "elements")]);
    const double error_m = std::stod(csv[i][column(h, "discretisation_error_m")]);
    INFO("row " << i << " elements " << elements << " error " << error_m);
    CHECK(elements >= 100);
    CHECK(error_m <= 1e-9);
    meshes.push_back(elements);
  }
  CHECK(*std::max_element(meshes.begin(), meshes.end()) > 100);
  CHECK(std::find(meshes.begin(), meshes.end(), 100) != meshes.end());  // an open row needs no refinement
  // The finest row is the shape that vfbeam shape gives on its mesh.
  const std::size_t k = 1 + static_cast<std::size_t>(std::max_element(meshes.begin(), meshes.end()) - meshes.begin());
  const auto s = run_cli("shape --lca " + csv[k][column(h, "a_lca")] + " --ta " + csv[k][column(h, "a_ta")] +
                             " --beam-theory timoshenko --elements " + csv[k][column(h, "elements")],
                         dir);
  REQUIRE(s.exit_code == 0);
  const auto sj = nlohmann::json::parse(s.out);
  CHECK(std::stod(csv[k][column(h, "gap_area")]) == Approx(sj["beam"]["gap_area"].get<double>()).epsilon(1e-12));
  CHECK(std::stod(csv[k][column(h, "discretisation_error_m")]) ==
        Approx(sj["beam"]["discretisation_error_m"].get<double>()).epsilon(1e-9));
  // Without --accuracy every row is on the default mesh.
  const auto d = run_cli("batch --grid lca=0:1:2,ta=0:1:2", dir);
  REQUIRE(d.exit_code == 0);
  const auto dcsv = vfbeam::test::csv_fields(d.out);
  for (std::size_t i = 1; i < dcsv.size(); ++i) CHECK(dcsv[i][column(dcsv[0], "elements")] == "100");
}
