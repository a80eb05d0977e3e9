#pragma once
/// \file params_command.hpp
/// `vfbeam params`: the full default parameter file (JSON).
#include <functional>

#include <CLI/CLI.hpp>

namespace vfbeam::cli {

/// Adds the `params` subcommand to `app` and returns the function that runs it once parsed (its
/// exit code; bad input and output failures are thrown for the caller's handlers).
std::function<int()> add_params_command(CLI::App& app);

}  // namespace vfbeam::cli
