#pragma once
// Forwarding header, kept for existing users of the old flat path vfbeam/solvers/glottis_observation.hpp. It
// declared the observation and the features file's reader: the observation is
// vfbeam/solvers/inverse/glottis_observation.hpp, the reader (read_features_json)
// vfbeam/io/observation_json.hpp (included where the includer links vfbeam::io).
#include "vfbeam/solvers/inverse/glottis_observation.hpp"
#if __has_include("vfbeam/io/observation_json.hpp")
#include "vfbeam/io/observation_json.hpp"
#endif
