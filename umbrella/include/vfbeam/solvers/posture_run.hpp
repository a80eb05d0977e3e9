#pragma once
// Forwarding header, kept for existing users of the old flat path vfbeam/solvers/posture_run.hpp. It declared
// the run and its JSON/CSV writers; vfbeam/io/posture_summary.hpp declares the writers and includes the run
// (vfbeam/solvers/posture/posture_run.hpp).
#include "vfbeam/io/posture_summary.hpp"
