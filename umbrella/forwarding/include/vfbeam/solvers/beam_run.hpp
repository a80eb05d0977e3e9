#pragma once
// Forwarding header, kept for existing users of the old flat path vfbeam/solvers/beam_run.hpp. It declared
// the run and its JSON/CSV writers: the run is vfbeam/solvers/beam/beam_run.hpp, the writers
// vfbeam/io/beam_summary.hpp (included where the includer links vfbeam::io).
#include "vfbeam/solvers/beam/beam_run.hpp"
#if __has_include("vfbeam/io/beam_summary.hpp")
#include "vfbeam/io/beam_summary.hpp"
#endif
