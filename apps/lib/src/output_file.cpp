#include "vfbeam/cli/output_file.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <system_error>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace vfbeam::cli {
namespace {
std::string write_error(const std::string& path, int err) {
  std::string m = "cannot write '";
  m += path;
  m += "': ";
  m += std::strerror(err);
  return m;
}
}  // namespace

void write_file_atomically(const std::string& path, const std::string& content) {
  namespace fs = std::filesystem;
  const fs::path target(path);
  fs::path dir = target.parent_path();
  if (dir.empty()) dir = ".";
  std::string name = ".";
  name += target.filename().string();
  name += ".tmp-XXXXXX";
  std::string tmpl = (dir / name).string();
  int fd = ::mkstemp(tmpl.data());
  if (fd < 0)
    throw std::runtime_error(write_error(path, errno));
  const char* p = content.data();
  std::size_t left = content.size();
  bool ok = true;
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      ok = false;
      break;
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  const int saved = errno;
  ok = ok && ::fsync(fd) == 0;
  ok = (::close(fd) == 0) && ok;
  if (ok) {
    ::chmod(tmpl.c_str(), 0644);
    ok = std::rename(tmpl.c_str(), path.c_str()) == 0;
  }
  if (!ok) {
    const int err = errno ? errno : saved;
    ::unlink(tmpl.c_str());
    throw std::runtime_error(write_error(path, err));
  }
}

}  // namespace vfbeam::cli
