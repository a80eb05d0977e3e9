#pragma once
/// \file fit_profile.hpp
/// `vfbeam fit --profile FILE.csv`: the fitted half-gap of every reported minimum along its
/// fold with the one-sigma band, for plotting in other tools.
#include <string>

#include "vfbeam/solvers/inverse/glottis_fit.hpp"

namespace vfbeam::cli {

/// CSV with the header `solution,x1_m,x2_m,band_lo_m,band_hi_m`: one row per band point
/// (FitOptions::band_points along the fold) of each minimum, `solution` numbered from 1 as in
/// the JSON's `solutions` (1 is the best). x2 is the model's half-gap [m]; band_lo and band_hi
/// are x2 ∓ σ, the one-sigma band of the activations' linearised covariance [m], empty where σ
/// is not defined (a direction of the activations is undetermined there).
std::string fit_profile_csv(const FitResult& r);

}  // namespace vfbeam::cli
