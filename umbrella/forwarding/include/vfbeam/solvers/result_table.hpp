#pragma once
// Forwarding header, kept for existing users of the old flat path vfbeam/solvers/result_table.hpp: the header is vfbeam/io/result_table.hpp.
#include "vfbeam/io/result_table.hpp"
