#pragma once
/// \file batch_command.hpp
/// `vfbeam batch`: coupled point solves for many muscle combinations, one CSV row each.
#include <functional>

#include <CLI/CLI.hpp>

namespace vfbeam::cli {

/// Adds the `batch` subcommand to `app` and returns the function that runs it once parsed (its
/// exit code; bad input and output failures are thrown for the caller's handlers).
std::function<int()> add_batch_command(CLI::App& app);

}  // namespace vfbeam::cli
