#pragma once
// Forwarding header, kept for existing users of the old flat path vfbeam/solvers/energy_ray.hpp: the header is vfbeam/solvers/beam/energy_ray.hpp.
#include "vfbeam/solvers/beam/energy_ray.hpp"
