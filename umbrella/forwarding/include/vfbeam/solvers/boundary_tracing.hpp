#pragma once
// Forwarding header, kept for existing users of the old flat path vfbeam/solvers/boundary_tracing.hpp: the header is vfbeam/solvers/maps/boundary_tracing.hpp.
#include "vfbeam/solvers/maps/boundary_tracing.hpp"
