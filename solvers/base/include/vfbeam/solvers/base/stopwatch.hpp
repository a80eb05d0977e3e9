#pragma once
/// \file stopwatch.hpp
/// Wall-clock time of a solve, for the `seconds` fields of every result.
#include <chrono>

namespace vfbeam {

/// Seconds of steady-clock time since t0 [s].
inline double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace vfbeam
