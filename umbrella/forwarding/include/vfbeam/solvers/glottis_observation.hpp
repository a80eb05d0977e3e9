#pragma once
// Forwarding header, kept for existing users of the old flat path vfbeam/solvers/glottis_observation.hpp: the header is vfbeam/solvers/inverse/glottis_observation.hpp.
#include "vfbeam/solvers/inverse/glottis_observation.hpp"
