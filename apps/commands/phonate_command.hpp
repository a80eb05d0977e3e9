#pragma once
/// \file phonate_command.hpp
/// `vfbeam phonate`: a phonation run from five muscle activations (the triangular body-cover
/// model driven by the posture), or the replay of a per-sample parameter trace.
#include <functional>

#include <CLI/CLI.hpp>

namespace vfbeam::cli {

/// Adds the `phonate` subcommand to `app` and returns the function that runs it once parsed
/// (its exit code: 0 success, 1 a run that failed or became unstable; bad input and output
/// failures are thrown as InvalidInput and OutputFailure for the caller's handlers).
std::function<int()> add_phonate_command(CLI::App& app);

}  // namespace vfbeam::cli
