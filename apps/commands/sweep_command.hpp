#pragma once
/// \file sweep_command.hpp
/// `vfbeam sweep`: glottal shapes traced by continuation along a straight activation path.
#include <functional>

#include <CLI/CLI.hpp>

namespace vfbeam::cli {

/// Adds the `sweep` subcommand to `app` and returns the function that runs it once parsed (its
/// exit code; bad input and output failures are thrown for the caller's handlers).
std::function<int()> add_sweep_command(CLI::App& app);

}  // namespace vfbeam::cli
