#pragma once
// Forwarding header, kept for existing users of the old flat path vfbeam/solvers/posture_static_solver.hpp: the header is vfbeam/solvers/posture/posture_static_solver.hpp.
#include "vfbeam/solvers/posture/posture_static_solver.hpp"
