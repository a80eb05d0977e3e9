#pragma once
/// \file voice_command.hpp
/// `vfbeam voice -o DIR`: the beam paper's question answered — what a bowed, a
/// posterior-opening, an hourglass and a completely closed rest glottis do to the voice, under
/// the beam glottis and the triangular one at the same length and vocal-process gap
/// (docs/phonation.md §1 choice 7): measures side by side, threshold pressures, waveform and
/// spectrum figures and summary.md.
#include <functional>

#include <CLI/CLI.hpp>

namespace vfbeam::cli {

/// Adds the `voice` subcommand to `app` and returns the function that runs it once parsed.
std::function<int()> add_voice_command(CLI::App& app);

}  // namespace vfbeam::cli
