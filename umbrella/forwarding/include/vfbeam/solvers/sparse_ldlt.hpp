#pragma once
// Forwarding header, kept for existing users of the old flat path vfbeam/solvers/sparse_ldlt.hpp: the header is vfbeam/solvers/beam/sparse_ldlt.hpp.
#include "vfbeam/solvers/beam/sparse_ldlt.hpp"
