#pragma once
// Forwarding header, kept for existing users of the old flat path vfbeam/solvers/solver_status.hpp: the header is vfbeam/solvers/base/solver_status.hpp.
#include "vfbeam/solvers/base/solver_status.hpp"
