#pragma once
/// \file warnings.hpp
/// The warnings a result reports, a list of sentences: the result's own, then a caller's (a front
/// end's options without effect), in one list for the JSON summary and stderr.
#include <string>
#include <vector>

namespace vfbeam {

/// `own` followed by `extra`.
inline std::vector<std::string> joined(std::vector<std::string> own, const std::vector<std::string>& extra) {
  own.insert(own.end(), extra.begin(), extra.end());
  return own;
}

}  // namespace vfbeam
