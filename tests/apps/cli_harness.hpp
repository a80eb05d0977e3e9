#pragma once
// Runs the vfbeam executable in a shell and captures exit code, stdout and stderr.
// Include after catch.hpp.
#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace vfbeam::test {

struct CliRun {
  int exit_code = -1;
  std::string out, err;
};

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// A fresh temporary folder, removed at scope exit.
struct TempDir {
  std::filesystem::path path;
  TempDir() {
    std::string tmpl = (std::filesystem::temp_directory_path() / "vfbeam-test-XXXXXX").string();
    path = ::mkdtemp(tmpl.data());
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
  std::filesystem::path operator/(const std::string& name) const { return path / name; }
};

inline CliRun run_cli(const std::string& args, const TempDir& dir) {
  const auto out = dir / ".stdout", err = dir / ".stderr";
  const std::string cmd = std::string("'") + VFBEAM_EXECUTABLE + "' " + args + " > '" + out.string() +
                          "' 2> '" + err.string() + "' < /dev/null";
  const int status = std::system(cmd.c_str());
  CliRun r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(out);
  r.err = slurp(err);
  std::filesystem::remove(out);
  std::filesystem::remove(err);
  return r;
}

/// Every case (arguments, the parameter its message must name) run with "-o out" must be bad
/// input: exit code 2, the parameter named on stderr, nothing on stdout and `out` not written.
inline void check_rejected(const std::vector<std::pair<std::string, std::string>>& cases,
                           const std::filesystem::path& out, const TempDir& dir) {
  for (const auto& [args, name] : cases) {
    INFO(args);
    const auto r = run_cli(args + " -o '" + out.string() + "'", dir);
    CHECK(r.exit_code == 2);
    CHECK(r.err.find(name) != std::string::npos);
    CHECK(r.out.empty());
    CHECK_FALSE(std::filesystem::exists(out));
  }
}

/// `args` must be an output error found before any computation: exit code 3, `message` on
/// stderr, and no progress line (nothing on stderr containing `progress`).
inline void check_output_refused(const std::string& args, const std::string& message, const std::string& progress,
                                 const TempDir& dir) {
  INFO(args);
  const auto r = run_cli(args, dir);
  CHECK(r.exit_code == 3);
  CHECK(r.err.find(message) != std::string::npos);
  CHECK(r.err.find(progress) == std::string::npos);
}

}  // namespace vfbeam::test
