#pragma once
// Forwarding header, kept for existing users of the old flat path vfbeam/solvers/parameter_file.hpp: the header is vfbeam/io/parameter_file.hpp.
#include "vfbeam/io/parameter_file.hpp"
