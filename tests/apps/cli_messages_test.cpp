// The command line's own messages: help, unknown commands, warnings, library field names
// mapped to flags.
#include <catch2/catch.hpp>
#include <string>

#include <nlohmann/json.hpp>

#include "cli_harness.hpp"

using vfbeam::test::run_cli;
using vfbeam::test::TempDir;

namespace {

bool contains(const std::string& text, const std::string& what) { return text.find(what) != std::string::npos; }

/// The warnings of a JSON summary that mention `what`.
int warnings_about(const nlohmann::json& warnings, const std::string& what) {
  int n = 0;
  for (const auto& w : warnings) n += contains(w.get<std::string>(), what) ? 1 : 0;
  return n;
}

}  // namespace

TEST_CASE("vfbeam help and an unknown command", "[apps]") {
  TempDir dir;
  const auto help = run_cli("help", dir);
  CHECK(help.exit_code == 0);
  CHECK(contains(help.out, "Usage: vfbeam [OPTIONS] SUBCOMMAND"));
  for (const char* command : {"beam", "posture", "shape", "sweep", "batch", "paper", "params"})
    CHECK(contains(help.out, command));
  // The help of every command: `vfbeam COMMAND` in the usage line (not the build path), a
  // value kind for every option instead of CLI11's TEXT, and the defaults.
  for (const char* command : {"beam", "posture", "shape", "sweep", "batch", "paper", "params"}) {
    INFO(command);
    for (const std::string& args : {std::string("help ") + command, std::string(command) + " --help"}) {
      const auto r = run_cli(args, dir);
      CHECK(r.exit_code == 0);
      CHECK(contains(r.out, std::string("Usage: vfbeam ") + command));
      CHECK_FALSE(contains(r.out, "TEXT"));
      CHECK_FALSE(contains(r.out, VFBEAM_EXECUTABLE));
    }
  }
  const auto beam = run_cli("help beam", dir);
  CHECK(contains(beam.out, "--elements N=100"));
  CHECK(contains(beam.out, "[1, 20000]"));
  CHECK(contains(beam.out, "[rad]"));
  const auto unknown = run_cli("bream --strain 0", dir);
  CHECK(unknown.exit_code == 2);
  CHECK(contains(unknown.err, "unknown command 'bream'"));
  CHECK(contains(unknown.err, "beam, posture, shape"));
  CHECK(unknown.out.empty());
  const auto topic = run_cli("help bream", dir);
  CHECK(topic.exit_code == 2);
  CHECK(contains(topic.err, "unknown command 'bream'"));
}

TEST_CASE("slopes beyond the small-deflection bound are warned of, in the JSON and on stderr", "[apps]") {
  TempDir dir;
  // All five muscles at 1 (|w'| about 4.2) and CT + TA (about 1.5): outside the model's
  // validity; the complete closure of (0.45, 0.45, 0, 0, 0.7) (|w'| about 0.07) is not.
  for (const std::string& args : {std::string("--lca 1 --ia 1 --pca 1 --ct 1 --ta 1"), std::string("--ct 1 --ta 1")}) {
    INFO(args);
    const auto r = run_cli("shape " + args, dir);
    REQUIRE(r.exit_code == 0);
    const auto j = nlohmann::json::parse(r.out);
    const double slope = j["beam"]["max_abs_slope"].get<double>();
    CHECK(slope > 0.3);
    CHECK(warnings_about(j["warnings"], "small-deflection") == 1);
    CHECK(warnings_about(j["beam"]["warnings"], "small-deflection") == 1);
    CHECK(contains(r.err, "warning: the largest slope"));
  }
  const auto ok = run_cli("shape --lca 0.45 --ia 0.45 --ta 0.7", dir);
  REQUIRE(ok.exit_code == 0);
  const auto j = nlohmann::json::parse(ok.out);
  CHECK(j["beam"]["max_abs_slope"].get<double>() < 0.3);
  CHECK(j["warnings"].empty());
  CHECK(j["beam"]["warnings"].empty());
  CHECK(j["posture"]["warnings"].empty());
  CHECK_FALSE(contains(ok.err, "warning"));
  // The beam command: the same bound.
  const auto b = run_cli("beam --strain 0 --theta-g 0.1 --a-ta 0.5", dir);
  REQUIRE(b.exit_code == 0);
  const auto jb = nlohmann::json::parse(b.out);
  CHECK((jb["max_abs_slope"].get<double>() > 0.3) == (warnings_about(jb["warnings"], "small-deflection") == 1));
}

TEST_CASE("options without effect are warned of, exit codes stay", "[apps]") {
  TempDir dir;
  const auto beam = run_cli("beam --strain -0.07556 --theta-g 0.03964 --a-ta 0 --set Titze2006", dir);
  CHECK(beam.exit_code == 0);
  CHECK(warnings_about(nlohmann::json::parse(beam.out)["warnings"], "--set has no effect") == 1);
  CHECK(contains(beam.err, "warning: --set has no effect"));
  // With --theta0 posture the set is used: no warning.
  const auto used = run_cli("beam --strain -0.07556 --theta-g 0.03964 --a-ta 0 --set Titze2006 --theta0 posture", dir);
  CHECK(used.exit_code == 0);
  CHECK(nlohmann::json::parse(used.out)["warnings"].empty());
  const auto posture = run_cli("posture --ta 0.5 --fs 9000 --duration 1 --collision off --collision-search closed-form", dir);
  CHECK(posture.exit_code == 0);
  const auto jp = nlohmann::json::parse(posture.out);
  CHECK(warnings_about(jp["warnings"], "--fs has no effect") == 1);
  CHECK(warnings_about(jp["warnings"], "--duration has no effect") == 1);
  CHECK(warnings_about(jp["warnings"], "--collision-search has no effect") == 1);
  const auto fixed = run_cli("posture --ta 0.5 --method fixed-step --fs 9000 --duration 0.5", dir);
  CHECK(fixed.exit_code <= 1);
  CHECK(nlohmann::json::parse(fixed.out)["warnings"].empty());
  const auto shape = run_cli("shape --ta 0.5 --collision off --collision-search closed-form", dir);
  CHECK(shape.exit_code == 0);
  CHECK(warnings_about(nlohmann::json::parse(shape.out)["warnings"], "--collision-search has no effect") == 1);
}

TEST_CASE("errors name the flags", "[apps]") {
  TempDir dir;
  // The command line's own parsers and, for --set, the library's validation (mapped from its
  // field name, see field_flags_test.cpp) name the flag to change.
  const auto lca = run_cli("shape --lca 1.5", dir);
  CHECK(lca.exit_code == 2);
  CHECK(contains(lca.err, "--lca"));
  const auto set = run_cli("shape --set Titze2007", dir);
  CHECK(set.exit_code == 2);
  CHECK(contains(set.err, "--set: 'Titze2007' is not a parameter set"));
  CHECK_FALSE(contains(set.err, "set: value"));
  const auto beam_set = run_cli("beam --strain 0 --theta-g 0.1 --a-ta 0.5 --set Foo", dir);
  CHECK(beam_set.exit_code == 2);
  CHECK(contains(beam_set.err, "--set: 'Foo' is not a parameter set"));
  const auto elements = run_cli("shape --ta 1 --elements 1000000", dir);
  CHECK(elements.exit_code == 2);
  CHECK(contains(elements.err, "--elements"));
  CHECK(contains(elements.err, "20000"));
  CHECK(elements.out.empty());
}

TEST_CASE("a sweep reports the branch points beyond the small-deflection bound", "[apps]") {
  TempDir dir;
  // TA 0 → 1 ends at |w'| = 0.63 (a posterior opening); (0.45, 0.45, 0, 0, 0.7 → 0.75) stays
  // in complete closure with |w'| below 0.1.
  const auto ta = run_cli("sweep --start ta=0 --end ta=1 -o '" + (dir / "ta").string() + "'", dir);
  REQUIRE(ta.exit_code == 0);
  const auto j = nlohmann::json::parse(ta.out);
  CHECK(warnings_about(j["warnings"], "small-deflection") == 1);
  CHECK(contains(ta.err, "warning: the largest slope"));
  const auto closed = run_cli("sweep --start lca=0.45,ia=0.45,ta=0.7 --end lca=0.45,ia=0.45,ta=0.75 -o '" +
                                  (dir / "closed").string() + "' --collision off --collision-search closed-form",
                              dir);
  REQUIRE(closed.exit_code == 0);
  const auto jc = nlohmann::json::parse(closed.out);
  CHECK(warnings_about(jc["warnings"], "small-deflection") == 0);
  CHECK(warnings_about(jc["warnings"], "--collision-search has no effect") == 1);
}

TEST_CASE("file options: an empty name and two outputs on standard output are bad input", "[apps]") {
  TempDir dir;
  const std::string grid = "batch --grid lca=0:1:3,ia=0:1:3 ";
  for (const auto& [args, message] : std::vector<std::pair<std::string, std::string>>{
           {grid + "--map '' -o '" + (dir / "b.csv").string() + "'", "--map: the name is empty"},
           {grid + "--map -", "--map: - would mix the map with the CSV"},
           {"posture --method dynamic --trajectory '' -o '" + (dir / "p.json").string() + "'",
            "--trajectory: the name is empty"},
           {"posture --method dynamic --trajectory -", "--trajectory: - would mix"}}) {
    INFO(args);
    const auto r = run_cli(args, dir);
    CHECK(r.exit_code == 2);
    CHECK(contains(r.err, message));
    CHECK(r.out.empty());
    CHECK_FALSE(std::filesystem::exists(dir / "b.csv"));
    CHECK_FALSE(std::filesystem::exists(dir / "p.json"));
  }
  // Usage errors of the argument parser read like vfbeam's own, with where to look.
  const auto typo = run_cli("beam --strain 0 --theta-g 0.1 --a-ta 0.5 --elemnts 200", dir);
  CHECK(typo.exit_code == 2);
  CHECK(contains(typo.err, "vfbeam: error: "));
  CHECK(contains(typo.err, "--elemnts"));
  CHECK(contains(typo.err, "vfbeam help beam"));
}

TEST_CASE("messages for near misses: a file as the output folder, a missing folder, a misspelt keyword", "[apps]") {
  TempDir dir;
  std::ofstream(dir / "target.json") << "{}";
  const auto file = run_cli("sweep --start ta=0 --end ta=0.1 -o '" + (dir / "target.json").string() + "'", dir);
  CHECK(file.exit_code == 3);
  CHECK(contains(file.err, "it is a file, not a folder"));
  const auto params = run_cli("params -o '" + (dir / "nowhere" / "p.json").string() + "'", dir);
  CHECK(params.exit_code == 3);
  CHECK(contains(params.err, "does not exist"));
  const auto theta0 = run_cli("shape --theta0 Posture", dir);
  CHECK(theta0.exit_code == 2);
  CHECK(contains(theta0.err, "nor the word posture"));
  // Blanks after the commas of an activation list are accepted.
  const auto spaced = run_cli("sweep --start 'lca=0, ia=0' --end 'lca=0.2, ia=0.2' -o '" + (dir / "s").string() + "'", dir);
  CHECK(spaced.exit_code == 0);
}
