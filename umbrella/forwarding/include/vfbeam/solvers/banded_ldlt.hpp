#pragma once
// Forwarding header, kept for existing users of the old flat path vfbeam/solvers/banded_ldlt.hpp: the header is vfbeam/solvers/beam/banded_ldlt.hpp.
#include "vfbeam/solvers/beam/banded_ldlt.hpp"
