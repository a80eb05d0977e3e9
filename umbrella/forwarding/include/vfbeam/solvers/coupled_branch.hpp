#pragma once
// Forwarding header, kept for existing users of the old flat path vfbeam/solvers/coupled_branch.hpp: the header is vfbeam/solvers/coupled/coupled_branch.hpp.
#include "vfbeam/solvers/coupled/coupled_branch.hpp"
