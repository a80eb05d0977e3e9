#pragma once
/// \file phonation_figures.hpp
/// A piece shared by the phonation commands (`phonate`, `voice`): the flow spectrum as a plot
/// series (their figures stack plots with svg_plot.hpp's Figure).
#include <string>

#include "vfbeam/cli/svg_plot.hpp"
#include "vfbeam/solvers/phonation/phonation_run.hpp"

namespace vfbeam::cli {

/// The Hann-windowed spectrum of the total flow over the run's last `analysis_s` seconds, at
/// df, 2df, … ≤ fmax [Hz], in dB re its maximum.
PlotSeries flow_spectrum_series(const phonation::PhonationSignals& s, double analysis_s, double fmax_hz, double df_hz,
                                const std::string& name, const char* color, bool dashed = false);

}  // namespace vfbeam::cli
