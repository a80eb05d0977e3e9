#pragma once
/// \file shape_command.hpp
/// `vfbeam shape`: the coupled model, muscle activations to the glottal shape.
#include <functional>

#include <CLI/CLI.hpp>

namespace vfbeam::cli {

/// Adds the `shape` subcommand to `app` and returns the function that runs it once parsed (its
/// exit code; bad input and output failures are thrown for the caller's handlers).
std::function<int()> add_shape_command(CLI::App& app);

}  // namespace vfbeam::cli
