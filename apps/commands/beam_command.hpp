#pragma once
/// \file beam_command.hpp
/// `vfbeam beam`: the contact beam for a given strain, glottal angle and TA activation.
#include <functional>

#include <CLI/CLI.hpp>

namespace vfbeam::cli {

/// Adds the `beam` subcommand to `app` and returns the function that runs it once parsed (its
/// exit code; bad input and output failures are thrown for the caller's handlers).
std::function<int()> add_beam_command(CLI::App& app);

}  // namespace vfbeam::cli
