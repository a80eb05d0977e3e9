#pragma once
/// \file output_file.hpp
/// Output that is written whole or not at all: content goes to a temporary file in the target
/// folder, is flushed and closed, then renamed over the target. A failure leaves the target
/// as it was and removes the temporary file.
#include <string>

namespace vfbeam::cli {

/// Throws std::runtime_error naming the path when the file cannot be written.
void write_file_atomically(const std::string& path, const std::string& content);

/// Fails early, before a long computation, when the folder `dir` could not take the output:
/// `dir` must be a writable folder, or be missing below a writable folder (where it would be
/// created). Writability is probed with an unnamed temporary file (O_TMPFILE) that is never
/// linked, so nothing is created. Throws std::runtime_error naming `dir`, with the same
/// message the later write would give.
void check_output_folder(const std::string& dir);

/// The same check for a file `path` named by `option`: it must not be a folder, and its folder
/// must pass check_output_folder.
void check_output_file(const std::string& option, const std::string& path);

}  // namespace vfbeam::cli
