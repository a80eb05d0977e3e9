// Ctrl-C on the long commands: what is complete is written, stderr says so, the exit status is
// 130; and the folder commands leave exactly their own run's files. The signal is sent once the
// command's progress shows that it is under way (its stderr), not after a fixed time.
#include <catch2/catch.hpp>
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli_harness.hpp"

using vfbeam::test::run_cli;
using vfbeam::test::slurp;
using vfbeam::test::TempDir;

namespace {

bool contains(const std::string& text, const std::string& what) { return text.find(what) != std::string::npos; }

struct Interrupted {
  int exit_code = -1;
  std::string out, err;
  bool signalled = false;  ///< the marker appeared and SIGINT was sent before the process ended
};

/// Runs vfbeam with `args` (split at spaces), sends SIGINT once `marker` appears on its stderr,
/// and waits for it to end.
Interrupted run_and_interrupt(const std::string& args, const std::string& marker, const TempDir& dir) {
  std::vector<std::string> words{VFBEAM_EXECUTABLE};
  for (std::size_t b = 0, e; b < args.size(); b = e + 1) {
    e = args.find(' ', b);
    if (e == std::string::npos) e = args.size();
    if (e > b) words.push_back(args.substr(b, e - b));
  }
  const std::string out = (dir / ".out").string(), err = (dir / ".err").string();
  const pid_t pid = fork();
  if (pid == 0) {
    const int o = ::open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int e = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(o, 1);
    dup2(e, 2);
    ::chdir(dir.path.c_str());
    std::vector<char*> argv;
    for (std::string& w : words) argv.push_back(w.data());
    argv.push_back(nullptr);
    execv(argv[0], argv.data());
    _exit(127);
  }
  Interrupted r;
  int status = 0;
  for (;;) {
    if (waitpid(pid, &status, WNOHANG) == pid) break;
    if (!r.signalled && contains(slurp(err), marker)) {
      kill(pid, SIGINT);
      r.signalled = true;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(out);
  r.err = slurp(err);
  return r;
}

}  // namespace

TEST_CASE("Ctrl-C on batch writes the rows solved, the others with status interrupted, and exits 130", "[apps]") {
  TempDir dir;
  const auto r = run_and_interrupt("batch --grid lca=0:1:101,ia=0:1:101,ta=0:1:21 --threads 1 -o rows.csv",
                                   "vfbeam batch: ", dir);
  REQUIRE(r.signalled);
  CHECK(r.exit_code == 130);
  CHECK(contains(r.err, "interrupted: the "));
  const std::string csv = slurp(dir / "rows.csv");
  std::size_t rows = 0, interrupted = 0, converged = 0;
  for (std::size_t b = csv.find('\n') + 1, e; b < csv.size(); b = e + 1) {
    e = csv.find('\n', b);
    const std::string line = csv.substr(b, e - b);
    ++rows;
    interrupted += contains(line, ",interrupted,") ? 1 : 0;
    converged += contains(line, ",converged,") ? 1 : 0;
  }
  CHECK(rows == 101u * 101u * 21u);  // every row is there
  CHECK(converged > 0);              // the finished ones with their results
  CHECK(interrupted > 0);            // the rest marked
}

TEST_CASE("Ctrl-C on sweep writes the branch traced so far and exits 130", "[apps]") {
  TempDir dir;
  const auto r = run_and_interrupt("sweep --start lca=0.5,ia=0.5 --end lca=1,ia=1 --max-step 1e-4 --elements 400 -o out",
                                   "lambda = ", dir);
  REQUIRE(r.signalled);
  CHECK(r.exit_code == 130);
  CHECK(contains(r.err, "interrupted at lambda = "));
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["status"] == "stopped_by_callback");
  CHECK(std::filesystem::exists(dir / "out" / "branch.csv"));
}

TEST_CASE("Ctrl-C on fit writes the minima so far and exits 130", "[apps]") {
  TempDir dir;
  const auto shape = run_cli("shape --lca 0.6 --ia 0.6 --ta 0.1 --format csv", dir);
  REQUIRE(shape.exit_code == 0);
  {
    std::ofstream f(dir / "obs.csv");
    f << "x1,x2\n";
    std::size_t line = 0;
    for (std::size_t b = shape.out.find('\n') + 1, e; b < shape.out.size(); b = e + 1, ++line) {
      e = shape.out.find('\n', b);
      if (line % 10 != 0) continue;
      std::vector<std::string> cols;
      const std::string row = shape.out.substr(b, e - b);
      for (std::size_t c = 0, d; c <= row.size(); c = d + 1) {
        d = row.find(',', c);
        if (d == std::string::npos) d = row.size();
        cols.push_back(row.substr(c, d - c));
      }
      f << cols[6] << "," << cols[7] << "\n";
    }
  }
  const auto r = run_and_interrupt("fit --observed obs.csv --starts 400 --threads 1 -o fit.json", "start 2/", dir);
  REQUIRE(r.signalled);
  CHECK(r.exit_code == 130);
  const auto j = nlohmann::json::parse(slurp(dir / "fit.json"));
  CHECK(j["status"] == "interrupted");
  CHECK(j["solutions"].size() >= 1);
}

TEST_CASE("Ctrl-C on boundaries and compare writes what was traced and exits 130", "[apps]") {
  TempDir dir;
  const auto b = run_and_interrupt("boundaries --resolution 0.002 -o map", "vfbeam boundaries: ", dir);
  INFO(b.err);
  REQUIRE(b.signalled);
  CHECK(b.exit_code == 130);
  CHECK(std::filesystem::exists(dir / "map" / "boundaries.csv"));
  const auto c = run_and_interrupt("compare --elements 1000 -o cmp", "vfbeam compare: ", dir);
  REQUIRE(c.signalled);
  CHECK(c.exit_code == 130);
  CHECK(contains(c.err, "interrupted"));
  CHECK(std::filesystem::exists(dir / "cmp" / "summary.md"));
}

TEST_CASE("a folder command leaves exactly its own run's files and never touches others", "[apps]") {
  TempDir dir;
  const auto first = run_cli("sweep --start lca=0.5,ia=0.5 --end lca=1,ia=1 --at 0.5,1 --figures -o '" +
                                 (dir / "out").string() + "'", dir);
  REQUIRE(first.exit_code == 0);
  REQUIRE(std::filesystem::exists(dir / "out" / "shapes.svg"));
  REQUIRE(std::filesystem::exists(dir / "out" / "profile_lambda_1.000000.csv"));
  { std::ofstream f(dir / "out" / "notes.txt"); f << "mine\n"; }
  const auto second = run_cli("sweep --start lca=0.5,ia=0.5 --end lca=1,ia=1 --at 0.25 -o '" + (dir / "out").string() + "'", dir);
  REQUIRE(second.exit_code == 0);
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(dir / "out")) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  CHECK(names == std::vector<std::string>{".vfbeam-manifest", "branch.csv", "events.csv", "notes.txt",
                                          "profile_lambda_0.250000.csv"});
  // A point limit: the branch so far, status max_points, exit 1.
  const auto limited = run_cli("sweep --start lca=0.5,ia=0.5 --end lca=1,ia=1 --max-points 5 -o '" + (dir / "out").string() + "'", dir);
  CHECK(limited.exit_code == 1);
  CHECK(contains(limited.err, "point limit (--max-points 5)"));
  const auto j = nlohmann::json::parse(limited.out);
  CHECK(j["status"] == "max_points");
  CHECK(j["points"] == 5);
}
