#pragma once
// Forwarding header, kept for existing users of the old flat path vfbeam/solvers/beam_run.hpp: the header is vfbeam/solvers/beam/beam_run.hpp.
#include "vfbeam/solvers/beam/beam_run.hpp"
