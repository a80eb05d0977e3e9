#pragma once
/// \file paper_command.hpp
/// `vfbeam paper`: the paper's Section 4 reproduced: figures, data and summary.md.
#include <functional>

#include <CLI/CLI.hpp>

namespace vfbeam::cli {

/// Adds the `paper` subcommand to `app` and returns the function that runs it once parsed (its
/// exit code; bad input and output failures are thrown for the caller's handlers).
std::function<int()> add_paper_command(CLI::App& app);

}  // namespace vfbeam::cli
