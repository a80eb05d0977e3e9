#pragma once
/// \file boundaries_command.hpp
/// `vfbeam boundaries`: the boundaries between glottal patterns in a plane of two activations.
#include <functional>

#include <CLI/CLI.hpp>

namespace vfbeam::cli {

/// Adds the `boundaries` subcommand to `app` and returns the function that runs it once parsed (its
/// exit code; bad input and output failures are thrown for the caller's handlers).
std::function<int()> add_boundaries_command(CLI::App& app);

}  // namespace vfbeam::cli
