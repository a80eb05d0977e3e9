#pragma once
// Forwarding header, kept for existing users of the old flat path vfbeam/solvers/beam_run.hpp. It declared
// the run and its JSON/CSV writers; vfbeam/io/beam_summary.hpp declares the writers and includes the run
// (vfbeam/solvers/beam/beam_run.hpp).
#include "vfbeam/io/beam_summary.hpp"
