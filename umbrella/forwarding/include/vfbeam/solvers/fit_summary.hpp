#pragma once
// Forwarding header, kept for existing users of the old flat path vfbeam/solvers/fit_summary.hpp: the header is vfbeam/io/fit_summary.hpp.
#include "vfbeam/io/fit_summary.hpp"
