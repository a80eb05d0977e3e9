#pragma once
// Forwarding header, kept for existing users of the old flat path vfbeam/solvers/posture_run.hpp: the header is vfbeam/solvers/posture/posture_run.hpp.
#include "vfbeam/solvers/posture/posture_run.hpp"
