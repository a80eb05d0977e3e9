#pragma once
// Forwarding header, kept for existing users of the old flat path vfbeam/solvers/posture_fixed_step.hpp: the header is vfbeam/solvers/posture/posture_fixed_step.hpp.
#include "vfbeam/solvers/posture/posture_fixed_step.hpp"
