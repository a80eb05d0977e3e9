#pragma once
// Forwarding header, kept for existing users of the old flat path vfbeam/solvers/beam_solution.hpp: the header is vfbeam/solvers/beam/beam_solution.hpp.
#include "vfbeam/solvers/beam/beam_solution.hpp"
