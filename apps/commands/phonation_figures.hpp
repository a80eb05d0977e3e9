#pragma once
/// \file phonation_figures.hpp
/// Pieces shared by the phonation commands (`phonate`, `voice`): their option helper, the
/// flow spectrum as a plot series and plots stacked into one SVG.
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "vfbeam/cli/svg_plot.hpp"
#include "vfbeam/solvers/phonation/phonation_run.hpp"

namespace vfbeam::cli {

/// An option taking a value, shown in the help with `meta` and, when not empty, its default.
CLI::Option* add_phonation_option(CLI::App* cmd, const std::string& flags, std::string& var, const std::string& meta,
                                  const std::string& text);

/// The Hann-windowed spectrum of the total flow over the run's last `analysis_s` seconds, at
/// df, 2df, … ≤ fmax [Hz], in dB re its maximum.
PlotSeries flow_spectrum_series(const phonation::PhonationSignals& s, double analysis_s, double fmax_hz, double df_hz,
                                const std::string& name, const char* color, bool dashed = false);

/// The plots one above the other in one SVG, each `height_px` high.
std::string stacked_svg(const std::vector<Plot>& plots, double height_px = 300);

}  // namespace vfbeam::cli
