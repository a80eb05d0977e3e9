#pragma once
// Forwarding header, kept for existing users of the old flat path vfbeam/solvers/posture_run.hpp. It declared
// the run and its JSON/CSV writers: the run is vfbeam/solvers/posture/posture_run.hpp, the writers
// vfbeam/io/posture_summary.hpp (included where the includer links vfbeam::io).
#include "vfbeam/solvers/posture/posture_run.hpp"
#if __has_include("vfbeam/io/posture_summary.hpp")
#include "vfbeam/io/posture_summary.hpp"
#endif
