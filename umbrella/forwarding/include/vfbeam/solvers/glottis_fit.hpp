#pragma once
// Forwarding header, kept for existing users of the old flat path vfbeam/solvers/glottis_fit.hpp: the header is vfbeam/solvers/inverse/glottis_fit.hpp.
#include "vfbeam/solvers/inverse/glottis_fit.hpp"
