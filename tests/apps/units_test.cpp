// Units across the command line: lengths outside what a vocal fold allows are bad input whose
// message says the unit; implausible strains are warned of with the elongation in percent.
#include <catch2/catch.hpp>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "cli_harness.hpp"

using vfbeam::test::run_cli;
using vfbeam::test::TempDir;

namespace {

bool contains(const std::string& text, const std::string& what) { return text.find(what) != std::string::npos; }

}  // namespace

TEST_CASE("a closure threshold or a noise typed in millimetres is bad input saying the unit is metres", "[apps]") {
  TempDir dir;
  const auto out = dir / "out.json";
  // 0.1 meant as mm: taken as m it made every grid point "complete".
  for (const std::string args : {"shape --lca 0.6 --ia 0.6 --ta 0.1 --closure-threshold 0.1",
                                 "beam --strain 0 --theta-g 0.1 --a-ta 0 --closure-threshold 0.002",
                                 "batch --grid lca=0:1:2 --closure-threshold 0.1",
                                 "beam --strain 0 --theta-g 0.1 --a-ta 0 --closure-threshold -1e-5"}) {
    INFO(args);
    const auto r = run_cli(args + " -o '" + out.string() + "'", dir);
    CHECK(r.exit_code == 2);
    CHECK(contains(r.err, "--closure-threshold"));
    CHECK(contains(r.err, "the unit is metres"));
    CHECK_FALSE(std::filesystem::exists(out));
  }
  // The largest allowed value still runs.
  const auto ok = run_cli("beam --strain 0 --theta-g 0.1 --a-ta 0 --closure-threshold 0.001", dir);
  CHECK(ok.exit_code == 0);
  {
    std::ofstream f(dir / "obs.csv");
    f << "x1,x2\n0.001,0.0001\n0.005,0.0003\n0.009,0.0004\n";
  }
  const auto noise = run_cli("fit --observed '" + (dir / "obs.csv").string() + "' --noise 0.02", dir);
  CHECK(noise.exit_code == 2);
  CHECK(contains(noise.err, "--noise"));
  CHECK(contains(noise.err, "the unit is metres"));
}

TEST_CASE("a strain typed as a percentage is warned of with the elongation in percent", "[apps]") {
  TempDir dir;
  const auto r = run_cli("beam --strain 5 --theta-g 0.1 --a-ta 0", dir);
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  int found = 0;
  for (const auto& w : j["warnings"]) found += contains(w.get<std::string>(), "an elongation of 500 %") ? 1 : 0;
  CHECK(found == 1);
  CHECK(contains(r.err, "vfbeam beam: warning: the nominal strain 5 (an elongation of 500 %)"));
  const auto shortened = run_cli("beam --strain -0.6 --theta-g 0.1 --a-ta 0", dir);
  CHECK(contains(shortened.err, "an elongation of -60 %"));
  // Inside [-0.5, 0.6]: no such warning.
  for (const char* strain : {"-0.5", "0", "0.6"}) {
    INFO(strain);
    const auto in = run_cli(std::string("beam --strain ") + strain + " --theta-g 0.1 --a-ta 0", dir);
    CHECK_FALSE(contains(in.err, "elongation"));
  }
}

TEST_CASE("observed points that cannot be metres on a vocal fold are bad input naming the likely slip", "[apps]") {
  TempDir dir;
  const auto write = [&](const std::string& name, const std::string& text) {
    std::ofstream f(dir / name);
    f << text;
    return (dir / name).string();
  };
  // The columns swapped: x1 holds the half-gaps, x2 the positions along the fold (to 12 mm).
  const std::string swapped = write("swapped.csv", "x1,x2\n0.0001,0.0\n0.0004,0.004\n0.0006,0.008\n0.0003,0.012\n");
  const auto s = run_cli("fit --observed '" + swapped + "'", dir);
  CHECK(s.exit_code == 2);
  CHECK(contains(s.err, "x2"));
  CHECK(contains(s.err, "the columns are swapped"));
  CHECK(s.out.empty());
  // Millimetres: x1 up to 12 (mm), x2 up to 0.4 (mm).
  const std::string mm = write("mm.csv", "x1,x2\n0,0\n4,0.3\n8,0.4\n12,0.2\n");
  const auto m = run_cli("fit --observed '" + mm + "'", dir);
  CHECK(m.exit_code == 2);
  CHECK(contains(m.err, "looks like millimetres"));
}
