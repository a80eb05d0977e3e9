#pragma once
/// \file fit_command.hpp
/// `vfbeam fit`: the inverse problem, the muscle activations that explain an observed glottis.
#include <functional>

#include <CLI/CLI.hpp>

namespace vfbeam::cli {

/// Adds the `fit` subcommand to `app` and returns the function that runs it once parsed (its
/// exit code; bad input and output failures are thrown for the caller's handlers).
std::function<int()> add_fit_command(CLI::App& app);

}  // namespace vfbeam::cli
