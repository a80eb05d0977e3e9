#pragma once
/// \file activation_path.hpp
/// Parsers of the sweep's command-line lists: activation vectors "lca=0.6,ia=0.6,ta=0.1"
/// (keys lca, ia, pca, ct, ta; omitted keys are 0; each key at most once; values in [0, 1])
/// and λ lists "0,0.2,0.5" (values in [0, 1]).
#include <string>
#include <vector>

#include "vfbeam/core/posture_equations.hpp"

namespace vfbeam::cli {

/// Throws InvalidInput(option, …) for anything malformed.
Activations parse_activation_list(const std::string& option, const std::string& text);
std::vector<double> parse_lambda_list(const std::string& option, const std::string& text);

}  // namespace vfbeam::cli
