#include "vfbeam/cli/input_file.hpp"

#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "vfbeam/core/invalid_input.hpp"

namespace vfbeam::cli {

std::string read_input_file(const std::string& option, const std::string& path) {
  if (path == "-") {
    std::ostringstream ss;
    ss << std::cin.rdbuf();
    if (std::cin.bad()) throw InvalidInput(option, "error reading standard input");
    return ss.str();
  }
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw InvalidInput(option, "cannot read file '" + path + "': it is a folder");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InvalidInput(option, "cannot read file '" + path + "'");
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw InvalidInput(option, "error reading file '" + path + "'");
  return ss.str();
}

}  // namespace vfbeam::cli
