#pragma once
/// \file help_command.hpp
/// `vfbeam help [COMMAND]`: the program's help, or a command's.
#include <functional>

#include <CLI/CLI.hpp>

namespace vfbeam::cli {

/// Adds the `help` subcommand to `app` (declare it after the other commands) and returns the
/// function that prints the help once parsed; an unknown COMMAND throws InvalidInput.
std::function<int()> add_help_command(CLI::App& app);

/// The subcommand of `app` called `name`, or null.
const CLI::App* find_command(const CLI::App& app, const std::string& name);

}  // namespace vfbeam::cli
