// Output safety and determinism (issue 5).
#include <catch2/catch.hpp>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <string>

#include <sys/wait.h>
#include <unistd.h>

#include "cli_harness.hpp"
#include "vfbeam/cli/output_file.hpp"

using vfbeam::test::run_cli;
using vfbeam::test::slurp;
using vfbeam::test::TempDir;
namespace fs = std::filesystem;

namespace {
int count_files(const fs::path& dir) {
  int n = 0;
  for (const auto& e : fs::recursive_directory_iterator(dir)) n += e.is_regular_file() ? 1 : 0;
  return n;
}
}  // namespace

TEST_CASE("the same inputs give byte-identical output", "[apps]") {
  TempDir dir;
  for (const char* args : {"beam --strain -0.23563 --theta-g 0.00929 --a-ta 0.2", "posture --lca 0.45 --ia 0.45 --ta 0.7",
                           "posture --ta 0.5 --method dynamic", "shape --lca 0.6 --ia 0.6 --ta 0.1 --format csv"}) {
    INFO(args);
    const auto a = run_cli(args, dir), b = run_cli(args, dir);
    REQUIRE(a.exit_code == 0);
    CHECK(a.out == b.out);
  }
  const auto p1 = dir / "p1", p2 = dir / "p2";
  REQUIRE(run_cli("paper -o '" + p1.string() + "'", dir).exit_code == 0);
  REQUIRE(run_cli("paper -o '" + p2.string() + "'", dir).exit_code == 0);
  int compared = 0;
  for (const auto& e : fs::recursive_directory_iterator(p1)) {
    if (!e.is_regular_file()) continue;
    const auto rel = fs::relative(e.path(), p1);
    INFO(rel.string());
    CHECK(slurp(e.path()) == slurp(p2 / rel));
    ++compared;
  }
  CHECK(compared == count_files(p2));
  CHECK(compared > 40);
}

TEST_CASE("a failed write leaves the previous file and no temporary files", "[apps]") {
  TempDir dir;
  const auto file = dir / "profile.csv";
  std::ofstream(file) << "previous";
  // A file-size limit of 1 KiB makes the write fail mid-way (the profile is ~20 KiB).
  const std::string cmd = "ulimit -f 1; '" + std::string(VFBEAM_EXECUTABLE) +
                          "' beam --strain -0.3 --theta-g 0.1 --a-ta 0.5 --format csv -o '" + file.string() +
                          "' 2> '" + (dir / "err").string() + "'";
  const int status = std::system(cmd.c_str());
  CHECK(WEXITSTATUS(status) == 3);
  CHECK(slurp(dir / "err").find("cannot write") != std::string::npos);
  CHECK(slurp(file) == "previous");
  fs::remove(dir / "err");
  CHECK(count_files(dir.path) == 1);
}

TEST_CASE("check_output_folder accepts writable or creatable folders, creates nothing, rejects the rest", "[apps]") {
  using vfbeam::cli::check_output_folder;
  TempDir dir;
  CHECK_NOTHROW(check_output_folder(dir.path.string()));
  CHECK_NOTHROW(check_output_folder((dir / "a" / "b" / "c").string()));  // would be created
  CHECK_FALSE(fs::exists(dir / "a"));
  CHECK(count_files(dir.path) == 0);  // the probe leaves no file behind
  std::ofstream(dir / "file") << "x";
  CHECK_THROWS_WITH(check_output_folder((dir / "file").string()), Catch::Contains("not a writable folder"));
  CHECK_THROWS_WITH(check_output_folder((dir / "file" / "sub").string()), Catch::Contains("not a writable folder"));
}

TEST_CASE("an interrupted run leaves no partial file", "[apps]") {
  TempDir dir;
  const auto out = dir / "paper";
  // Kill the paper run at several moments; whatever exists afterwards must be complete.
  for (int delay_ms : {5, 40, 120}) {
    const pid_t pid = ::fork();
    REQUIRE(pid >= 0);
    if (pid == 0) {
      ::execl(VFBEAM_EXECUTABLE, VFBEAM_EXECUTABLE, "paper", "-o", out.c_str(), static_cast<char*>(nullptr));
      ::_exit(127);
    }
    ::usleep(delay_ms * 1000);
    ::kill(pid, SIGKILL);
    int st = 0;
    ::waitpid(pid, &st, 0);
    if (!fs::exists(out)) continue;
    for (const auto& e : fs::recursive_directory_iterator(out)) {
      if (!e.is_regular_file()) continue;
      const std::string name = e.path().filename().string();
      INFO(e.path().string());
      CHECK(name.find(".tmp-") == std::string::npos);  // no temporary left behind
      const std::string text = slurp(e.path());
      if (name.size() > 4 && name.substr(name.size() - 4) == ".svg") CHECK(text.find("</svg>") != std::string::npos);
      if (name.size() > 4 && name.substr(name.size() - 4) == ".csv") CHECK((!text.empty() && text.back() == '\n'));
    }
  }
  // And a complete run afterwards replaces everything.
  REQUIRE(run_cli("paper -o '" + out.string() + "'", dir).exit_code == 0);
  CHECK(slurp(out / "summary.md").find("## The paper's claims") != std::string::npos);
}
