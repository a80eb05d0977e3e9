#pragma once
// Forwarding header, kept for existing users of the old flat path vfbeam/solvers/posture_relaxation.hpp: the header is vfbeam/solvers/posture/posture_relaxation.hpp.
#include "vfbeam/solvers/posture/posture_relaxation.hpp"
