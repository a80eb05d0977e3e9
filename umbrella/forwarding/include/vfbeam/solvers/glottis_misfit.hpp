#pragma once
// Forwarding header, kept for existing users of the old flat path vfbeam/solvers/glottis_misfit.hpp: the header is vfbeam/solvers/inverse/glottis_misfit.hpp.
#include "vfbeam/solvers/inverse/glottis_misfit.hpp"
