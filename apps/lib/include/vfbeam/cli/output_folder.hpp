#pragma once
/// \file output_folder.hpp
/// The folder of results of a folder command (sweep, paper, compare, boundaries): after a run
/// it holds exactly this run's files, plus any file vfbeam did not write. The folder's manifest
/// (kManifestName, one relative path per line) lists the files of the last run; the next run
/// into the folder removes those of them it does not write itself. Files the manifest does not
/// list are never touched.
#include <map>
#include <string>
#include <vector>

namespace vfbeam::cli {

/// The manifest's name inside an output folder.
inline constexpr const char* kManifestName = ".vfbeam-manifest";

/// Write every file of `files` (relative path → content) into `dir` (created if missing), each
/// with write_file_in_folder (whole or not at all); then the manifest; then remove the files
/// of the previous manifest that this run did not write, and the subfolders that leaves empty.
/// A manifest entry that is absolute or climbs out of `dir` ("..") is ignored. `command` names
/// the run in the manifest's first line. Returns the stale files removed (relative paths).
/// Throws OutputFailure naming the path.
std::vector<std::string> write_files(const std::string& dir, const std::map<std::string, std::string>& files,
                                     const std::string& command = "vfbeam");

}  // namespace vfbeam::cli
