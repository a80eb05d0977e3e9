#pragma once
// Forwarding header, kept for existing users of the old flat path vfbeam/solvers/shape_summary.hpp: the header is vfbeam/io/shape_summary.hpp.
#include "vfbeam/io/shape_summary.hpp"
