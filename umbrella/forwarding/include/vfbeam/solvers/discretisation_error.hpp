#pragma once
// Forwarding header, kept for existing users of the old flat path vfbeam/solvers/discretisation_error.hpp: the header is vfbeam/solvers/beam/discretisation_error.hpp.
#include "vfbeam/solvers/beam/discretisation_error.hpp"
