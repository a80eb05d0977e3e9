#pragma once
/// \file command_output.hpp
/// How a command ends: the program's exit codes, its warnings on standard error, and its result
/// written to -o FILE or standard output.
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "vfbeam/cli/output_file.hpp"
#include "vfbeam/solvers/base/solver_status.hpp"

namespace vfbeam::cli {

/// Exit codes (also kExitInterrupted, vfbeam/cli/interrupt.hpp): 0 success.
inline constexpr int kExitNotConverged = 1;
inline constexpr int kExitBadInput = 2;
inline constexpr int kExitOutput = 3;
inline constexpr int kExitInternal = 4;
/// Standard output closed by its reader: quietly, with the status a shell shows for a process
/// ended by SIGPIPE (128 + 13).
inline constexpr int kExitStdoutClosed = 141;

/// Print each warning on stderr.
inline void print_warnings(const char* command, const std::vector<std::string>& warnings) {
  for (const std::string& w : warnings) std::fprintf(stderr, "vfbeam %s: warning: %s\n", command, w.c_str());
}

/// Send text to -o FILE or, with "-", stdout.
inline void emit(const std::string& out_path, const std::string& text) { write_output("-o", out_path, text); }

/// Print the result, or only a diagnosis when the solve did not converge (unless asked).
inline int report(const char* command, SolverStatus status, const std::string& message, bool allow_unconverged,
                  const std::string& output, const std::function<std::string()>& text) {
  const bool ok = succeeded(status);
  if (!ok) {
    std::fprintf(stderr, "vfbeam %s: the solve did not converge: %s (%s)\n", command, to_string(status), message.c_str());
    if (!allow_unconverged) {
      std::fprintf(stderr, "vfbeam %s: no output written; pass --allow-unconverged to print the best iterate\n", command);
      return kExitNotConverged;
    }
  }
  emit(output, text());
  return ok ? 0 : kExitNotConverged;
}

}  // namespace vfbeam::cli
