#pragma once
// Forwarding header, kept for existing users of the old flat path vfbeam/solvers/cubic.hpp: the header is vfbeam/solvers/beam/cubic.hpp.
#include "vfbeam/solvers/beam/cubic.hpp"
