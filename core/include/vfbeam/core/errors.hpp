#pragma once
/// \file errors.hpp
/// The library's error hierarchy. Every exception vfbeam throws on purpose derives from
/// vfbeam::Error: bad input (InvalidInput, invalid_input.hpp, names the field), a computation
/// that cannot produce its result (SolverFailure) and an output that cannot be written
/// (OutputFailure), and a broken invariant of the library itself, a bug (InternalError). The
/// continuation engine, which knows nothing of vfbeam, throws std::invalid_argument for its own
/// bad options. A solve that does not converge is not an exception but a status of its
/// result. Front ends map each type to their own exit status or exception.
#include <stdexcept>
#include <string>

namespace vfbeam {

/// The base of every vfbeam error.
class Error : public std::runtime_error {
public:
  explicit Error(const std::string& message) : std::runtime_error(message) {}
};

/// A solve that cannot give a result, where no status can carry the failure (e.g. the rest
/// posture needed for another quantity does not converge, or the sparse analysis fails).
class SolverFailure : public Error {
public:
  explicit SolverFailure(const std::string& message) : Error(message) {}
};

/// An output file or folder that cannot be written; the message names the path.
class OutputFailure : public Error {
public:
  explicit OutputFailure(const std::string& message) : Error(message) {}
};

/// A broken invariant of the library (a bug, not bad input): e.g. a matrix entry outside the
/// sparsity pattern the library built, or a solve before its factorisation.
class InternalError : public Error {
public:
  explicit InternalError(const std::string& message) : Error(message) {}
};

}  // namespace vfbeam
