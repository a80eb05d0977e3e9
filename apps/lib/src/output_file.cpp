#include "vfbeam/cli/output_file.hpp"

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include "vfbeam/core/errors.hpp"
#include "vfbeam/core/invalid_input.hpp"

namespace vfbeam::cli {
namespace {

namespace fs = std::filesystem;

std::string quoted(const std::string& s) { return "'" + s + "'"; }

/// "cannot write <shown>: <reason>", `shown` already quoted.
OutputFailure write_error(const std::string& shown, const std::string& reason) {
  return OutputFailure("cannot write " + shown + ": " + reason);
}
OutputFailure write_error(const std::string& shown, int err) { return write_error(shown, std::strerror(err)); }

/// Error numbers of O_TMPFILE on a file system that does not support it.
bool no_tmpfile_support(int err) { return err == EOPNOTSUPP || err == EISDIR || err == EINVAL; }

/// A named output once symbolic links are followed.
struct Target {
  enum class Kind { replace, in_place, folder };
  Kind kind = Kind::replace;
  fs::path path;      ///< the file to write: the end of the chain of links
  std::string shown;  ///< how messages name it: the name given, and the target if different
};

/// Names of an already open file: /dev/stdout, /dev/stderr, /dev/fd/N, /proc/PID/fd/N. Their
/// links lead to the file behind the descriptor, which must be written, never replaced.
bool names_a_descriptor(const std::string& name) {
  const std::string n = fs::path(name).lexically_normal().string();
  if (n == "/dev/stdout" || n == "/dev/stderr" || n.rfind("/dev/fd/", 0) == 0) return true;
  if (n.rfind("/proc/", 0) != 0) return false;
  const auto fd = n.find("/fd/", 6);
  return fd != std::string::npos && n.find('/', 6) == fd;
}

Target resolve(const std::string& name) {
  Target t;
  t.path = name;
  if (names_a_descriptor(name)) {
    t.kind = Target::Kind::in_place;
    t.shown = quoted(name);
    return t;
  }
  struct stat st {};
  if (::stat(name.c_str(), &st) == 0) {
    if (S_ISDIR(st.st_mode)) {
      t.kind = Target::Kind::folder;
    } else if (!S_ISREG(st.st_mode)) {
      t.kind = Target::Kind::in_place;  // open() follows any links
    } else {
      std::error_code ec;
      if (fs::is_symlink(t.path, ec)) {
        t.path = fs::canonical(t.path, ec);
        if (ec) throw write_error(quoted(name), ec.value());
      }
    }
  } else if (errno != ENOENT) {
    throw write_error(quoted(name), errno);
  } else {
    // Missing: a new file, or the missing end of a chain of (dangling) links. A cycle of links
    // fails stat() with ELOOP above; the bound (the kernel's own) only guards against links
    // changed meanwhile.
    for (int hops = 0; hops < 40; ++hops) {
      std::error_code ec;
      const fs::path next = fs::read_symlink(t.path, ec);
      if (ec) break;
      t.path = next.is_absolute() ? next : t.path.parent_path() / next;
    }
  }
  t.shown = quoted(name);
  if (t.path != fs::path(name)) t.shown += " (its target " + quoted(t.path.string()) + ")";
  return t;
}

/// Writes all of `content` to `fd`, retrying short writes.
bool write_all(int fd, const std::string& content) {
  const char* p = content.data();
  std::size_t left = content.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    if (n == 0) {  // no progress and no error: give up rather than spin
      errno = EIO;
      return false;
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  return true;
}

/// The file `fd` written (and with `sync` flushed to disk) and closed; throws, after closing,
/// on any failure.
void finish_file(int fd, const std::string& content, const std::string& shown, bool sync) {
  const bool ok = write_all(fd, content) && (!sync || ::fsync(fd) == 0);
  const int err = errno;
  const bool closed = ::close(fd) == 0;
  if (!ok) throw write_error(shown, err);
  if (!closed) throw write_error(shown, errno);
}

/// The permissions a replacement of `path` gets: those of the file it replaces, or for a new
/// file 0666 less the umask (as open(O_CREAT) gives).
mode_t replacement_mode(const fs::path& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode)) return st.st_mode & 07777;
  const mode_t mask = ::umask(0);
  ::umask(mask);
  return 0666 & ~mask;
}

/// Removes the temporary names ".<file>.tmp-<pid>-<n>" of `path` left by a vfbeam process that
/// no longer runs. Between naming its finished temporary file and renaming it over the target a
/// process can only be stopped by SIGKILL; no scheme that replaces an existing file closes that
/// window, so the next write of the same file clears what such a kill left.
void remove_stale_temporaries(const fs::path& dir, const std::string& prefix) {
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string n = it->path().filename().string();
    if (n.size() <= prefix.size() || n.compare(0, prefix.size(), prefix) != 0) continue;
    const std::string rest = n.substr(prefix.size());  // "<pid>-<n>"
    const auto dash = rest.find('-');
    if (dash == std::string::npos || dash == 0 || dash + 1 == rest.size()) continue;
    if (rest.find_first_not_of("0123456789-") != std::string::npos) continue;
    const long pid = std::strtol(rest.substr(0, dash).c_str(), nullptr, 10);
    if (pid <= 0 || pid == static_cast<long>(::getpid())) continue;
    if (::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH) {
      std::error_code rm;
      fs::remove(it->path(), rm);
    }
  }
}

/// A regular (or new) file `path` replaced atomically, through a temporary file in its folder.
void write_atomically(const fs::path& path, const std::string& shown, const std::string& content) {
  const mode_t mode = replacement_mode(path);
  fs::path dir = path.parent_path();
  if (dir.empty()) dir = ".";
  std::string name = ".";  // (not "." + …, which GCC 12 misreports under -Wrestrict)
  name += path.filename().string();
  name += ".tmp-";  // the temporary files' prefix: then "<pid>-<n>" (O_TMPFILE named) or mkstemp's six
  const std::string prefix = name;
  name += "XXXXXX";
  std::string tmp = (dir / name).string();

  // Preferred: an unnamed file (O_TMPFILE) that vanishes if the process dies before it is
  // complete; it gets a name only once fully written, and is then renamed over the target.
  int fd = ::open(dir.c_str(), O_TMPFILE | O_WRONLY | O_CLOEXEC, 0600);
  if (fd >= 0) {
    const bool ok = ::fchmod(fd, mode) == 0 && write_all(fd, content) && ::fsync(fd) == 0;
    if (!ok) {
      const int err = errno;
      ::close(fd);
      throw write_error(shown, err);
    }
    const std::string proc = "/proc/self/fd/" + std::to_string(fd);
    bool linked = false;
    for (int attempt = 0; attempt < 100 && !linked; ++attempt) {
      const std::string candidate = (dir / (prefix + std::to_string(::getpid()) + "-" + std::to_string(attempt))).string();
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
        throw write_error(shown, err);
      }
      remove_stale_temporaries(dir, prefix);
      return;
    }
    if (link_err != ENOENT && link_err != EXDEV && link_err != EPERM && link_err != EOPNOTSUPP)
      throw write_error(shown, link_err);
    // /proc/self/fd is not available: a named temporary file instead.
  } else if (!no_tmpfile_support(errno)) {
    throw write_error(shown, errno);
  }

  fd = ::mkstemp(tmp.data());
  if (fd < 0) throw write_error(shown, errno);
  try {
    if (::fchmod(fd, mode) != 0) {
      const int err = errno;
      ::close(fd);
      throw write_error(shown, err);
    }
    finish_file(fd, content, shown, true);
  } catch (...) {
    ::unlink(tmp.c_str());
    throw;
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const int err = errno;
    ::unlink(tmp.c_str());
    throw write_error(shown, err);
  }
}

/// A device, FIFO or open descriptor written where it is: no O_CREAT, no fsync (which devices
/// and FIFOs refuse); a regular file behind a descriptor's name is truncated first, as the
/// shell's `>` would.
void write_in_place(const fs::path& path, const std::string& shown, const std::string& content) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CLOEXEC | O_NOCTTY);
  if (fd < 0) throw write_error(shown, errno);
  struct stat st {};
  if (::fstat(fd, &st) == 0 && S_ISREG(st.st_mode) && ::ftruncate(fd, 0) != 0) {
    const int err = errno;
    ::close(fd);
    throw write_error(shown, err);
  }
  finish_file(fd, content, shown, false);
}

/// Can files be created in the existing folder `dir` (or, with `as_parent`, a folder below
/// it)? O_TMPFILE creates nothing; without it, a named probe is created and removed at once.
/// Returns 0 or the error number.
int probe_folder(const fs::path& dir, bool as_parent) {
  const int fd = ::open(dir.c_str(), O_TMPFILE | O_WRONLY | O_CLOEXEC, 0600);
  if (fd >= 0) {
    ::close(fd);
    return 0;
  }
  if (!no_tmpfile_support(errno)) return errno;
  std::string probe = (dir / ".vfbeam-probe-XXXXXX").string();
  if (as_parent) {
    if (::mkdtemp(probe.data()) == nullptr) return errno;
    ::rmdir(probe.c_str());
    return 0;
  }
  const int named = ::mkstemp(probe.data());
  if (named < 0) return errno;
  ::close(named);
  ::unlink(probe.c_str());
  return 0;
}

void require_name(const std::string& option, const std::string& name, const char* what) {
  if (name.empty())
    throw InvalidInput(option, std::string("the name is empty; give ") + what);
}

/// Our own standard output under another name.
bool names_standard_output(const std::string& name) {
  const std::string n = fs::path(name).lexically_normal().string();
  return n == "/dev/stdout" || n == "/dev/fd/1" || n == "/proc/self/fd/1";
}

}  // namespace

void write_output(const std::string& option, const std::string& path, const std::string& content) {
  require_name(option, path, "a file name, or - for standard output");
  if (path != "-" && !names_standard_output(path)) {
    write_file(path, content);
    return;
  }
  errno = 0;
  const bool ok = std::fwrite(content.data(), 1, content.size(), stdout) == content.size();
  if (std::fflush(stdout) != 0 || !ok) {
    if (errno == EPIPE) throw StandardOutputClosed();
    throw write_error("standard output", errno);
  }
}

void write_file(const std::string& path, const std::string& content) {
  const Target t = resolve(path);
  switch (t.kind) {
    case Target::Kind::folder: throw write_error(t.shown, "it is a folder");
    case Target::Kind::in_place: write_in_place(t.path, t.shown, content); return;
    case Target::Kind::replace: write_atomically(t.path, t.shown, content); return;
  }
}

void write_file_in_folder(const std::string& path, const std::string& content) {
  struct stat st {};
  if (::lstat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode)) throw write_error(quoted(path), "it is a folder");
  write_atomically(path, quoted(path), content);
}

void check_output_folder(const std::string& option, const std::string& dir) {
  require_name(option, dir, "a folder name");
  if (dir == "-")
    throw InvalidInput(option, "'-' (standard output) cannot take the several files this command writes; give a folder name");
  std::error_code ec;
  fs::path p = fs::absolute(fs::path(dir), ec);
  if (ec) throw write_error(quoted(dir), ec.value());
  // The folder itself, or the nearest existing one above it.
  bool missing = false;
  while (!fs::exists(p, ec) && p.has_parent_path() && p.parent_path() != p) {
    p = p.parent_path();
    missing = true;
  }
  if (!fs::is_directory(p, ec))
    throw write_error(quoted(dir), missing ? "not a writable folder (" + quoted(p.string()) + " is a file)"
                                           : "it is a file, not a folder (this command writes several files into a folder)");
  if (const int err = probe_folder(p, missing)) {
    const std::string reason = missing ? "a folder cannot be created in " + quoted(p.string()) : "not a writable folder";
    throw write_error(quoted(dir), reason + " (" + std::strerror(err) + ")");
  }
}

void check_output_file(const std::string& option, const std::string& path) {
  require_name(option, path, "a file name, or - for standard output");
  if (path == "-") return;
  const Target t = resolve(path);
  if (t.kind == Target::Kind::folder) throw write_error(t.shown, "it is a folder (" + option + " names a file)");
  if (t.kind == Target::Kind::in_place) return;
  fs::path folder = t.path.parent_path();
  if (folder.empty()) folder = ".";
  std::error_code ec;
  if (!fs::is_directory(folder, ec))
    throw write_error(t.shown, "the folder " + quoted(folder.string()) +
                                   (fs::exists(folder, ec) ? " is not a folder" : " does not exist"));
  if (const int err = probe_folder(folder, false))
    throw write_error(t.shown, std::string("its folder is not writable (") + std::strerror(err) + ")");
}

}  // namespace vfbeam::cli
