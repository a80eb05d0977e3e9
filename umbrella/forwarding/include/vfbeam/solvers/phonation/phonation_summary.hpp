#pragma once
// Forwarding header, kept for existing users of the old path vfbeam/solvers/phonation/phonation_summary.hpp:
// the header is vfbeam/io/phonation_summary.hpp.
#include "vfbeam/io/phonation_summary.hpp"
