#pragma once
// Forwarding header, kept for existing users of the old flat path vfbeam/solvers/identifiability.hpp: the header is vfbeam/solvers/inverse/identifiability.hpp.
#include "vfbeam/solvers/inverse/identifiability.hpp"
