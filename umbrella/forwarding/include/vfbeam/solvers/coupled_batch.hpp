#pragma once
// Forwarding header, kept for existing users of the old flat path vfbeam/solvers/coupled_batch.hpp: the header is vfbeam/solvers/coupled/coupled_batch.hpp.
#include "vfbeam/solvers/coupled/coupled_batch.hpp"
