#pragma once
/// \file parameter_file.hpp
/// The JSON parameter file: {"beam": {...}}. Every key is optional (missing keys keep the
/// paper's defaults); unknown keys, a key given twice in the same object, wrong types and
/// values outside the file's ranges (physically reasoned, see parameter_file.cpp and the
/// README) are errors that name the key path.
#include <string>

#include <nlohmann/json.hpp>

#include "vfbeam/core/beam_parameters.hpp"

namespace vfbeam::cli {

struct ParameterFile {
  BeamParameters beam;
};

/// The full parameter file with every key, for `vfbeam params`.
nlohmann::json to_json(const ParameterFile& file);

/// Parse a parameter file from text (throws InvalidInput naming the key, or "--params" for
/// malformed JSON). The result is validated.
ParameterFile parse_parameter_file(const std::string& text);

/// Read and parse a file (throws InvalidInput("--params", …) when it cannot be read).
ParameterFile load_parameter_file(const std::string& path);

}  // namespace vfbeam::cli
