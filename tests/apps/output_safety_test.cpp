// Output safety and determinism (issue 5).
#include <catch2/catch.hpp>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <algorithm>
#include <chrono>
#include <map>
#include <vector>
#include <string>

#include <fcntl.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <sys/wait.h>
#include <unistd.h>

#include "cli_harness.hpp"
#include "vfbeam/cli/output_file.hpp"
#include "vfbeam/core/errors.hpp"
#include "vfbeam/core/invalid_input.hpp"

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
  CHECK_NOTHROW(check_output_folder("-o", dir.path.string()));
  CHECK_NOTHROW(check_output_folder("-o", (dir / "a" / "b" / "c").string()));  // would be created
  CHECK_FALSE(fs::exists(dir / "a"));
  CHECK(count_files(dir.path) == 0);  // the probe leaves no file behind
  std::ofstream(dir / "file") << "x";
  CHECK_THROWS_WITH(check_output_folder("-o", (dir / "file").string()), Catch::Contains("it is a file, not a folder"));
  CHECK_THROWS_WITH(check_output_folder("-o", (dir / "file" / "sub").string()), Catch::Contains("not a writable folder"));
  // /proc takes no new files or folders, though its permission bits say it does (for root).
  CHECK_THROWS_AS(check_output_folder("-o", "/proc/x"), vfbeam::OutputFailure);
  CHECK_THROWS_AS(check_output_folder("-o", "/proc/x/y"), vfbeam::OutputFailure);
  CHECK_THROWS_AS(check_output_folder("-o", ""), vfbeam::InvalidInput);
  CHECK_THROWS_AS(check_output_folder("-o", "-"), vfbeam::InvalidInput);
}

TEST_CASE("check_output_file: the folder of the file must exist and be writable, devices and stdout pass", "[apps]") {
  using vfbeam::cli::check_output_file;
  TempDir dir;
  CHECK_NOTHROW(check_output_file("-o", (dir / "new.csv").string()));
  CHECK_NOTHROW(check_output_file("-o", "-"));
  CHECK_NOTHROW(check_output_file("-o", "/dev/null"));
  CHECK_THROWS_WITH(check_output_file("--map", (dir / "nodir" / "m.svg").string()), Catch::Contains("does not exist"));
  CHECK_THROWS_WITH(check_output_file("--map", dir.path.string()), Catch::Contains("it is a folder (--map names a file)"));
  CHECK_THROWS_AS(check_output_file("-o", "/proc/x"), vfbeam::OutputFailure);
  CHECK_THROWS_AS(check_output_file("-o", ""), vfbeam::InvalidInput);
  CHECK(count_files(dir.path) == 0);
}

TEST_CASE("an interrupted run leaves every file complete: the previous version or the new one", "[apps]") {
  TempDir dir;
  const auto out = dir / "paper";
  // A complete run first, so that every later run replaces existing files. The output is
  // deterministic, so after any interruption each file must still equal this version byte
  // for byte: a partial or missing file, or a left-over temporary file, fails the test.
  const auto t0 = std::chrono::steady_clock::now();
  REQUIRE(run_cli("paper -o '" + out.string() + "'", dir).exit_code == 0);
  const auto run_us = std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::steady_clock::now() - t0).count();
  std::map<std::string, std::string> complete;
  for (const auto& e : fs::recursive_directory_iterator(out))
    if (e.is_regular_file()) complete[fs::relative(e.path(), out).string()] = slurp(e.path());
  REQUIRE(complete.size() > 40);
  // Kill runs at 16 moments spread over the length of a run, so that some land while files
  // are being written (at the end of a run).
  for (int k = 1; k <= 16; ++k) {
    const auto delay_us = static_cast<useconds_t>(run_us * k / 12);
    INFO("killed after " << delay_us << " us of a " << run_us << " us run");
    const pid_t pid = ::fork();
    REQUIRE(pid >= 0);
    if (pid == 0) {
      const int null = ::open("/dev/null", O_WRONLY);
      ::dup2(null, 1);
      ::dup2(null, 2);
      ::execl(VFBEAM_EXECUTABLE, VFBEAM_EXECUTABLE, "paper", "-o", out.c_str(), static_cast<char*>(nullptr));
      ::_exit(127);
    }
    ::usleep(delay_us);
    ::kill(pid, SIGKILL);
    int st = 0;
    ::waitpid(pid, &st, 0);
    std::size_t found = 0;
    for (const auto& e : fs::recursive_directory_iterator(out)) {
      if (!e.is_regular_file()) continue;
      const std::string rel = fs::relative(e.path(), out).string();
      INFO(rel);
      const auto it = complete.find(rel);
      if (it == complete.end()) {
        // Only a finished temporary file, named ".<file>.tmp-<pid>-<n>" with the killed pid,
        // may be left: SIGKILL between its naming and its rename (the next write removes it).
        const std::string name = e.path().filename().string();
        const std::string tail = ".tmp-" + std::to_string(pid) + "-";
        REQUIRE(name.size() > 1);
        REQUIRE(name[0] == '.');
        const auto at = name.find(tail);
        REQUIRE(at != std::string::npos);
        const fs::path target = e.path().parent_path() / name.substr(1, at - 1);
        REQUIRE(complete.count(fs::relative(target, out).string()) == 1);
        CHECK(slurp(e.path()) == complete[fs::relative(target, out).string()]);
        continue;
      }
      CHECK(slurp(e.path()) == it->second);
      ++found;
    }
    CHECK(found == complete.size());
  }
  // A complete run afterwards: every file as before, and no temporary file left.
  REQUIRE(run_cli("paper -o '" + out.string() + "'", dir).exit_code == 0);
  std::size_t files = 0;
  for (const auto& e : fs::recursive_directory_iterator(out)) {
    if (!e.is_regular_file()) continue;
    const std::string rel = fs::relative(e.path(), out).string();
    INFO(rel);
    REQUIRE(complete.count(rel) == 1);
    CHECK(slurp(e.path()) == complete[rel]);
    ++files;
  }
  CHECK(files == complete.size());
}


namespace {

/// The output of `args` written to stdout, the reference for the same output written elsewhere.
std::string stdout_of(const std::string& args, const TempDir& dir) {
  const auto r = run_cli(args, dir);
  REQUIRE(r.exit_code == 0);
  REQUIRE_FALSE(r.out.empty());
  return r.out;
}

std::vector<std::string> entries(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

const char* const kParams = "params";
const char* const kBeam = "beam --strain -0.2 --theta-g 0.05 --a-ta 0.3 --format csv";

}  // namespace

TEST_CASE("output onto a symbolic link replaces the link's target and keeps the link", "[apps]") {
  TempDir dir;
  const std::string expected = stdout_of(kBeam, dir);
  fs::create_directory(dir / "data");
  fs::create_directory(dir / "links");
  std::ofstream(dir / "data" / "profile.csv") << "previous";
  // A relative link, resolved against the link's folder, and a link to that link.
  fs::create_symlink("../data/profile.csv", dir / "links" / "latest.csv");
  fs::create_symlink("latest.csv", dir / "links" / "chain.csv");
  for (const char* name : {"latest.csv", "chain.csv"}) {
    INFO(name);
    std::ofstream(dir / "data" / "profile.csv") << "previous";
    const auto link = dir / "links" / name;
    const auto r = run_cli(std::string(kBeam) + " -o '" + link.string() + "'", dir);
    REQUIRE(r.exit_code == 0);
    CHECK(fs::is_symlink(link));
    CHECK(fs::read_symlink(dir / "links" / "latest.csv") == fs::path("../data/profile.csv"));
    CHECK(fs::is_regular_file(fs::symlink_status(dir / "data" / "profile.csv")));
    CHECK(slurp(dir / "data" / "profile.csv") == expected);
    // No temporary file is left in either folder.
    CHECK(entries(dir / "data") == std::vector<std::string>{"profile.csv"});
    CHECK(entries(dir / "links") == std::vector<std::string>{"chain.csv", "latest.csv"});
  }
}

TEST_CASE("output onto a dangling symbolic link creates its target, a target in a missing folder fails before solving",
          "[apps]") {
  TempDir dir;
  const std::string expected = stdout_of(kParams, dir);
  fs::create_directory(dir / "data");
  const auto link = dir / "params.json";
  fs::create_symlink("data/new.json", link);
  const auto r = run_cli(std::string(kParams) + " -o '" + link.string() + "'", dir);
  REQUIRE(r.exit_code == 0);
  CHECK(fs::is_symlink(link));
  CHECK(slurp(dir / "data" / "new.json") == expected);
  CHECK(entries(dir / "data") == std::vector<std::string>{"new.json"});

  const auto lost = dir / "lost.csv";
  fs::create_symlink("nodir/x.csv", lost);
  const auto bad = run_cli(std::string(kBeam) + " -o '" + lost.string() + "'", dir);
  CHECK(bad.exit_code == 3);
  CHECK(bad.err.find("nodir") != std::string::npos);
  CHECK(fs::is_symlink(lost));
  CHECK_FALSE(fs::exists(dir / "nodir"));
}

TEST_CASE("output onto a FIFO writes into the FIFO for its reader and leaves it a FIFO", "[apps]") {
  TempDir dir;
  const std::string expected = stdout_of(kBeam, dir);
  const auto fifo = dir / "pipe";
  REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
  // The reader is this process: with the FIFO open for reading, the writer's open() does not
  // block, and the output (about 16 KiB) fits in the pipe's buffer until it is read below.
  const int reader = ::open(fifo.c_str(), O_RDONLY | O_NONBLOCK);
  REQUIRE(reader >= 0);
  const auto r = run_cli(std::string(kBeam) + " -o '" + fifo.string() + "'", dir);
  CHECK(r.exit_code == 0);
  std::string got;
  char buf[4096];
  for (ssize_t n; (n = ::read(reader, buf, sizeof buf)) > 0;) got.append(buf, static_cast<std::size_t>(n));
  ::close(reader);
  CHECK(got == expected);
  struct stat st {};
  REQUIRE(::lstat(fifo.c_str(), &st) == 0);
  CHECK(S_ISFIFO(st.st_mode));
}

TEST_CASE("output onto a character device writes to the device and leaves it a device", "[apps]") {
  TempDir dir;
  // A device node of our own with /dev/null's numbers (creating one needs root, who could also
  // replace the host's /dev/null: the test never risks that). Without root, the real /dev/null,
  // which a user cannot replace.
  std::vector<fs::path> devices;
  if (::mknod((dir / "null").c_str(), S_IFCHR | 0666, ::makedev(1, 3)) == 0) devices.push_back(dir / "null");
  else devices.push_back("/dev/null");
  for (const auto& device : devices) {
    for (const char* args : {kParams, kBeam}) {
      INFO(args << " -o " << device);
      const auto r = run_cli(std::string(args) + " -o '" + device.string() + "'", dir);
      CHECK(r.exit_code == 0);
      CHECK(r.out.empty());
      struct stat st {};
      REQUIRE(::lstat(device.c_str(), &st) == 0);
      CHECK(S_ISCHR(st.st_mode));
    }
  }
}

TEST_CASE("output to -o - is standard output, -o '' is bad input", "[apps]") {
  TempDir dir;
  // Run in the temporary folder, where a file named "-" would show.
  const fs::path cwd = fs::current_path();
  fs::current_path(dir.path);
  struct Restore {
    fs::path path;
    ~Restore() { fs::current_path(path); }
  } restore{cwd};
  for (const std::string& args : {std::string(kParams), std::string(kBeam), std::string("beam --strain -0.2 --theta-g 0.05 --a-ta 0.3"),
                                  std::string("shape --lca 0.5 --ia 0.5 --format csv"), std::string("posture --ta 0.5"),
                                  std::string("batch --grid lca=0:1:3,ta=0.2")}) {
    INFO(args);
    const std::string expected = stdout_of(args, dir);
    const auto r = run_cli(args + " -o -", dir);
    CHECK(r.exit_code == 0);
    CHECK(r.out == expected);
    CHECK_FALSE(fs::exists("-"));
    const auto empty = run_cli(args + " -o ''", dir);
    CHECK(empty.exit_code == 2);
    CHECK(empty.err.find("-o: the name is empty") != std::string::npos);
    CHECK(empty.out.empty());
  }
  // The folder outputs cannot go to standard output.
  for (const std::string args : {"sweep --start lca=0 --end lca=0.2", "paper"}) {
    for (const std::string name : {"-", "''"}) {
      INFO(args << " -o " << name);
      const auto r = run_cli(args + " -o " + name, dir);
      CHECK(r.exit_code == 2);
      CHECK(r.err.find("-o: ") != std::string::npos);
      CHECK(r.out.empty());
      CHECK_FALSE(fs::exists("-"));
    }
  }
}

TEST_CASE("a replaced file keeps its permissions, a new one gets 0666 less the umask", "[apps]") {
  TempDir dir;
  const auto kept = dir / "private.json";
  std::ofstream(kept) << "old";
  ::chmod(kept.c_str(), 0600);
  REQUIRE(run_cli("params -o '" + kept.string() + "'", dir).exit_code == 0);
  struct stat st {};
  REQUIRE(::stat(kept.c_str(), &st) == 0);
  CHECK((st.st_mode & 07777) == 0600);
  CHECK(slurp(kept) != "old");
  const mode_t mask = ::umask(0);
  ::umask(mask);
  const auto fresh = dir / "new.json";
  REQUIRE(run_cli("params -o '" + fresh.string() + "'", dir).exit_code == 0);
  REQUIRE(::stat(fresh.c_str(), &st) == 0);
  CHECK((st.st_mode & 07777) == (0666 & ~mask));
}

TEST_CASE("links inside an output folder are replaced, never followed", "[apps]") {
  // A link planted in a shared output folder under a name the program writes must not redirect
  // the write to its target.
  TempDir dir;
  fs::create_directories(dir / "shared");
  fs::create_directories(dir / "victim");
  std::ofstream(dir / "victim" / "config") << "keep";
  fs::create_symlink("../victim/config", dir / "shared" / "events.csv");
  const auto r = run_cli("sweep --start ta=0 --end ta=0.1 -o '" + (dir / "shared").string() + "'", dir);
  REQUIRE(r.exit_code == 0);
  CHECK(slurp(dir / "victim" / "config") == "keep");
  CHECK_FALSE(fs::is_symlink(dir / "shared" / "events.csv"));
  CHECK(slurp(dir / "shared" / "events.csv").rfind("kind,lambda", 0) == 0);
}

TEST_CASE("output to /dev/stdout goes to standard output, never replaces the file behind it", "[apps]") {
  TempDir dir;
  const auto log = dir / "log";
  std::ofstream(log) << "PRECIOUS\n";
  const std::string cmd = std::string("'") + VFBEAM_EXECUTABLE + "' params -o /dev/stdout >> '" + log.string() + "'";
  REQUIRE(std::system(cmd.c_str()) == 0);
  const std::string text = slurp(log);
  CHECK(text.rfind("PRECIOUS\n{", 0) == 0);  // appended, as the shell's >> asked
}

TEST_CASE("a standard output closed by its reader ends the program quietly with status 141", "[apps]") {
  TempDir dir;
  // 2000 elements: about 200 kB of CSV, more than a pipe holds, so the write meets the closed pipe.
  const std::string cmd = std::string("bash -c \"'") + VFBEAM_EXECUTABLE +
                          "' beam --strain 0 --theta-g 0.1 --a-ta 0.2 --elements 2000 --format csv 2> '" +
                          (dir / "err").string() + "' | head -2 > '" + (dir / "head").string() +
                          "'; exit \\${PIPESTATUS[0]}\"";
  const int status = std::system(cmd.c_str());
  REQUIRE(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 141);
  const std::string err = vfbeam::test::slurp(dir / "err");  // warnings only: no "Broken pipe", no error
  CHECK(err.find("error") == std::string::npos);
  CHECK(err.find("Broken pipe") == std::string::npos);
  CHECK(vfbeam::test::slurp(dir / "head").rfind("x,w,dw,d2w,Mc,q,x1,x2\n", 0) == 0);
}

TEST_CASE("a write removes the temporary files of its target left by a killed vfbeam process, and no others",
          "[apps]") {
  TempDir dir;
  const fs::path target = dir / "beam.csv";
  const std::string expected = stdout_of(kBeam, dir);
  // A pid that no process has: a child that has exited and been reaped.
  const pid_t gone = ::fork();
  REQUIRE(gone >= 0);
  if (gone == 0) ::_exit(0);
  int st = 0;
  ::waitpid(gone, &st, 0);
  const std::string stale = ".beam.csv.tmp-" + std::to_string(gone) + "-0";
  const std::string alive = ".beam.csv.tmp-" + std::to_string(::getpid()) + "-0";  // this test's own: running
  const std::string other = ".other.csv.tmp-" + std::to_string(gone) + "-0";         // another file's
  for (const std::string& n : {stale, alive, other}) std::ofstream(dir / n) << "partial";
  REQUIRE(run_cli(std::string(kBeam) + " -o '" + target.string() + "'", dir).exit_code == 0);
  CHECK(slurp(target) == expected);
  CHECK_FALSE(fs::exists(dir / stale));
  CHECK(fs::exists(dir / alive));
  CHECK(fs::exists(dir / other));
}
