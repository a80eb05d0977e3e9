#pragma once
/// \file errors.hpp
/// The error types besides InvalidInput (bad input, invalid_input.hpp): a computation that
/// cannot produce its result (SolverFailure) and an output that cannot be written
/// (OutputFailure). Front ends map each type to its own exit status.
#include <stdexcept>
#include <string>

namespace vfbeam {

/// A solve that cannot give a result, where no status can carry the failure (e.g. the rest
/// posture needed for another quantity does not converge, or the sparse analysis fails).
class SolverFailure : public std::runtime_error {
public:
  explicit SolverFailure(const std::string& message) : std::runtime_error(message) {}
};

/// An output file or folder that cannot be written; the message names the path.
class OutputFailure : public std::runtime_error {
public:
  explicit OutputFailure(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace vfbeam
