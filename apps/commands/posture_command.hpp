#pragma once
/// \file posture_command.hpp
/// `vfbeam posture`: the posture model, five muscle activations to strain and glottal angle.
#include <functional>

#include <CLI/CLI.hpp>

namespace vfbeam::cli {

/// Adds the `posture` subcommand to `app` and returns the function that runs it once parsed (its
/// exit code; bad input and output failures are thrown for the caller's handlers).
std::function<int()> add_posture_command(CLI::App& app);

}  // namespace vfbeam::cli
