#pragma once
/// \file fit_figure.hpp
/// The figure of `vfbeam fit --figure`: the observed points, the fitted half-gap of each
/// distinct solution (at most five, best first) and the best one's one-sigma band.
#include <string>

#include "vfbeam/solvers/inverse/glottis_fit.hpp"

namespace vfbeam::cli {

/// SVG text; x1 and x2 in mm.
std::string fit_figure_svg(const GlottisObservation& observation, const FitResult& result);

}  // namespace vfbeam::cli
