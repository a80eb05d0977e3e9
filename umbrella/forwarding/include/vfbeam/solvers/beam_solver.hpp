#pragma once
// Forwarding header, kept for existing users of the old flat path vfbeam/solvers/beam_solver.hpp: the header is vfbeam/solvers/beam/beam_solver.hpp.
#include "vfbeam/solvers/beam/beam_solver.hpp"
