#pragma once
// Forwarding header, kept for existing users of the old flat path vfbeam/solvers/coupled_model.hpp: the header is vfbeam/solvers/coupled/coupled_model.hpp.
#include "vfbeam/solvers/coupled/coupled_model.hpp"
