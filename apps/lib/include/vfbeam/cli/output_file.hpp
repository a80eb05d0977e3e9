#pragma once
/// \file output_file.hpp
/// Output that is written whole or not at all: content goes to a temporary file in the target
/// folder, is flushed and closed, then renamed over the target. A failure leaves the target
/// as it was and removes the temporary file.
#include <string>

namespace vfbeam::cli {

/// Throws std::runtime_error naming the path when the file cannot be written.
void write_file_atomically(const std::string& path, const std::string& content);

}  // namespace vfbeam::cli
