#pragma once
// Forwarding header, kept for existing users of the old flat path vfbeam/solvers/hermite_beam.hpp: the header is vfbeam/solvers/beam/hermite_beam.hpp.
#include "vfbeam/solvers/beam/hermite_beam.hpp"
