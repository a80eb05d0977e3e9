#pragma once
/// \file compare_command.hpp
/// `vfbeam compare`: the paper's maneuvers and CT alone under each model refinement.
#include <functional>

#include <CLI/CLI.hpp>

namespace vfbeam::cli {

/// Adds the `compare` subcommand to `app` and returns the function that runs it once parsed (its
/// exit code; bad input and output failures are thrown for the caller's handlers).
std::function<int()> add_compare_command(CLI::App& app);

}  // namespace vfbeam::cli
