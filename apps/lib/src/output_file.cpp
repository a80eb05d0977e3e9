#include "vfbeam/cli/output_file.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <string>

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

bool write_all(int fd, const std::string& content) {
  const char* p = content.data();
  std::size_t left = content.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  return ::fsync(fd) == 0;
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
  std::string tmp = (dir / name).string();

  // Preferred: an unnamed file (O_TMPFILE) that vanishes if the process dies before it is
  // complete; it gets a name only once fully written, and is then renamed over the target.
  int fd = ::open(dir.c_str(), O_TMPFILE | O_WRONLY | O_CLOEXEC, 0644);
  if (fd >= 0) {
    if (!write_all(fd, content)) {
      const int err = errno;
      ::close(fd);
      throw std::runtime_error(write_error(path, err));
    }
    const std::string proc = "/proc/self/fd/" + std::to_string(fd);
    bool linked = false;
    for (int attempt = 0; attempt < 100 && !linked; ++attempt) {
      std::string candidate = tmp;
      const std::string suffix = std::to_string(::getpid()) + "-" + std::to_string(attempt);
      candidate.replace(candidate.size() - 6, 6, suffix);
      if (::linkat(AT_FDCWD, proc.c_str(), AT_FDCWD, candidate.c_str(), AT_SYMLINK_FOLLOW) == 0) {
        tmp = candidate;
        linked = true;
      } else if (errno != EEXIST) {
        break;
      }
    }
    const int link_err = errno;
    ::close(fd);
    if (linked) {
      if (std::rename(tmp.c_str(), path.c_str()) != 0) {
        const int err = errno;
        ::unlink(tmp.c_str());
        throw std::runtime_error(write_error(path, err));
      }
      return;
    }
    if (link_err != ENOENT && link_err != EXDEV && link_err != EPERM && link_err != EOPNOTSUPP)
      throw std::runtime_error(write_error(path, link_err));
    // Fall through: /proc unavailable; use a named temporary file.
  } else if (errno != EOPNOTSUPP && errno != EISDIR && errno != EINVAL) {
    throw std::runtime_error(write_error(path, errno));
  }

  fd = ::mkstemp(tmp.data());
  if (fd < 0) throw std::runtime_error(write_error(path, errno));
  bool ok = write_all(fd, content);
  int err = errno;
  ok = (::close(fd) == 0) && ok;
  if (ok) {
    ::chmod(tmp.c_str(), 0644);
    ok = std::rename(tmp.c_str(), path.c_str()) == 0;
    if (!ok) err = errno;
  }
  if (!ok) {
    ::unlink(tmp.c_str());
    throw std::runtime_error(write_error(path, err ? err : EIO));
  }
}

void check_output_folder(const std::string& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::path p = fs::absolute(fs::path(dir.empty() ? "." : dir), ec);
  if (ec) throw std::runtime_error(write_error(dir, ec.value()));
  // The folder itself, or the nearest existing one above it.
  while (!fs::exists(p, ec) && p.has_parent_path() && p.parent_path() != p) p = p.parent_path();
  if (!fs::is_directory(p, ec)) throw std::runtime_error("cannot write '" + dir + "': not a writable folder");
  const int fd = ::open(p.c_str(), O_TMPFILE | O_WRONLY | O_CLOEXEC, 0600);
  if (fd >= 0) {
    ::close(fd);  // never linked: nothing was created
    return;
  }
  const int err = errno;
  // File systems without O_TMPFILE: the permission bits.
  if ((err == EOPNOTSUPP || err == EISDIR || err == EINVAL) && ::access(p.c_str(), W_OK | X_OK) == 0) return;
  throw std::runtime_error("cannot write '" + dir + "': not a writable folder (" + std::strerror(err) + ")");
}

void check_output_file(const std::string& option, const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::is_directory(path, ec))
    throw std::runtime_error("cannot write '" + path + "': it is a folder (" + option + " names a file)");
  const fs::path folder = fs::path(path).parent_path();
  check_output_folder(folder.empty() ? "." : folder.string());
}

}  // namespace vfbeam::cli
