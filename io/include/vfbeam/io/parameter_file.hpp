#pragma once
/// \file parameter_file.hpp
/// The JSON parameter file: {"beam": {...}, "posture": {...}}. Every key is optional (missing
/// keys keep the defaults: the paper's tables for the beam, the chosen set for the posture);
/// unknown keys, a key given twice in the same object, wrong types and values outside the
/// file's ranges (physically reasoned, see parameter_file.cpp and the README) are errors that
/// name the key path ("beam.L0_m", "posture.TA.sigma_m_Pa").
///
/// The posture object holds an optional "set" (the name of the parameter set the values
/// replace), the global constants by name ("M_a_kg", …) and one object per tissue ("LCA",
/// "IA", "PCA", "CT", "TA", "LIG", "MUC") with its fields ("L0_m", "sigma_m_Pa", …): the keys
/// of PostureOverrides (posture_parameters.hpp).
#include <string>

#include <nlohmann/json.hpp>

#include "vfbeam/core/beam_parameters.hpp"
#include "vfbeam/core/posture_parameters.hpp"

namespace vfbeam {

struct ParameterFile {
  BeamParameters beam;
  std::string posture_set;     ///< the posture object's "set"; empty when the file names none
  PostureOverrides posture;    ///< the posture values the file gives
};

/// The parameter file's beam object (nlohmann to_json, found by argument-dependent lookup):
/// {"L0_m" [m], "b_m" [m], "theta0_rad", "K_col_N_per_m2", "K_r_N_m_per_rad",
/// "foundation_N_per_m2", "K_p_N_m_per_rad", "theory", "poisson", "shear_correction",
/// "layers": {"muc", "lig", "ta"}}, and a layer's {"area_m2", "m_Pa", "n", "sigma_a_max_Pa"}.
/// These keys are the ones the reader accepts.
void to_json(nlohmann::json& j, const LayerParameters& p);
void to_json(nlohmann::json& j, const BeamParameters& b);
/// `json.get<ParameterFile>()`: parameter_file_from_json (the same errors).
void from_json(const nlohmann::json& j, ParameterFile& f);

/// The full parameter file with every key: the beam's parameters, and the posture set
/// `posture_set` with every value (`vfbeam params`).
nlohmann::json to_json(const BeamParameters& beam, const std::string& posture_set = "Alzamendi2020");

/// Parse a parameter file from JSON text. Throws InvalidInput naming the key, or "params" for
/// malformed JSON. The result is validated (the posture values against posture_set, or
/// against the default set Alzamendi2020 when the file names none).
ParameterFile parse_parameter_file(const std::string& text);
/// The same from a parsed JSON value (a Python dict, say).
ParameterFile parameter_file_from_json(const nlohmann::json& root);

/// Read and parse a file (throws InvalidInput("params", …) when it cannot be read).
ParameterFile load_parameter_file(const std::string& path);

/// The posture set to use when a caller chose `set` (its default when `set_given` is false)
/// and the file names `file.posture_set`: the file's when the caller did not choose, the
/// caller's when the file names none. Throws InvalidInput("set", …) when both name a set and
/// the two differ.
std::string posture_set_with_file(const ParameterFile& file, const std::string& set, bool set_given);

}  // namespace vfbeam
