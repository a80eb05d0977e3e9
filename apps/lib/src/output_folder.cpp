#include "vfbeam/cli/output_folder.hpp"

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <system_error>

#include "vfbeam/cli/output_file.hpp"
#include "vfbeam/core/errors.hpp"

namespace vfbeam::cli {
namespace {

namespace fs = std::filesystem;

/// A manifest entry that stays inside the folder: relative, without "..".
bool inside(const std::string& entry) {
  const fs::path p(entry);
  if (entry.empty() || p.is_absolute()) return false;
  for (const fs::path& part : p)
    if (part == "..") return false;
  return true;
}

/// The entries of the folder's manifest (none when there is none).
std::set<std::string> previous_files(const fs::path& dir) {
  std::set<std::string> files;
  std::ifstream in(dir / kManifestName);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (inside(line)) files.insert(line);
  }
  return files;
}

}  // namespace

std::vector<std::string> write_files(const std::string& dir, const std::map<std::string, std::string>& files,
                                     const std::string& command) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (!fs::is_directory(dir, ec))
    throw OutputFailure("cannot write '" + dir + "': not a writable folder" + (ec ? " (" + ec.message() + ")" : ""));
  const std::set<std::string> before = previous_files(dir);
  std::string manifest = "# the files " + command + " wrote here; the next vfbeam run into this folder removes those it does not write\n";
  for (const auto& [name, content] : files) {
    const fs::path path = fs::path(dir) / name;
    fs::create_directories(path.parent_path(), ec);
    write_file_in_folder(path.string(), content);
    manifest += name + "\n";
  }
  write_file_in_folder((fs::path(dir) / kManifestName).string(), manifest);
  std::vector<std::string> removed;
  for (const std::string& name : before) {
    if (files.count(name) != 0) continue;
    const fs::path path = fs::path(dir) / name;
    const fs::file_status st = fs::symlink_status(path, ec);
    if (ec || !(fs::is_regular_file(st) || fs::is_symlink(st))) continue;
    if (fs::remove(path, ec)) removed.push_back(name);
    // The subfolders the removal leaves empty (vfbeam created them for its own files).
    for (fs::path parent = fs::path(name).parent_path(); !parent.empty(); parent = parent.parent_path()) {
      const fs::path folder = fs::path(dir) / parent;
      if (!fs::is_directory(fs::symlink_status(folder, ec)) || !fs::is_empty(folder, ec) || ec) break;
      fs::remove(folder, ec);
    }
  }
  return removed;
}

}  // namespace vfbeam::cli
