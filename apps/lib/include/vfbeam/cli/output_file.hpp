#pragma once
/// \file output_file.hpp
/// Writing the outputs a user names on the command line. By what the name is:
/// - "-": standard output; "" names nothing and is bad input;
/// - a regular file, or a name that does not exist yet: written whole or not at all. The
///   content goes to a temporary file in the same folder (unnamed, O_TMPFILE, where the file
///   system has it), is flushed and closed, then renamed over the target. A failure leaves the
///   target as it was and removes the temporary file;
/// - a symbolic link: followed (relative links against the link's folder, chains of links to
///   the end), and its target written as above in the target's folder, so the link stays a
///   link; a dangling link creates its target;
/// - anything else that is not a folder (a device such as /dev/null, a FIFO): opened for
///   writing and written in place, neither created nor truncated nor replaced. A FIFO blocks
///   until a reader opens it. Such a target cannot be written whole or not at all.
/// Every failure throws vfbeam::OutputFailure (or InvalidInput for an empty name) with a
/// message that names the path.
#include <string>

#include "vfbeam/core/errors.hpp"

namespace vfbeam::cli {

/// Standard output was closed by its reader (EPIPE: `vfbeam … | head`). Not a failure of the
/// program: the front end ends quietly with the status of a SIGPIPE death (141).
class StandardOutputClosed : public OutputFailure {
public:
  StandardOutputClosed() : OutputFailure("standard output was closed by its reader") {}
};

/// Writes `content` to the output `path` given to `option` (e.g. "-o"): "-" is standard
/// output (so are /dev/stdout, /dev/fd/1 and /proc/self/fd/1), "" is InvalidInput(option, …),
/// anything else goes to write_file. Standard output closed by its reader throws
/// StandardOutputClosed.
void write_output(const std::string& option, const std::string& path, const std::string& content);

/// Writes `content` to the file `path` by its kind, as above.
void write_file(const std::string& path, const std::string& content);

/// A file the program names itself inside its output folder (sweep, paper): always replaced
/// atomically, a symbolic link or FIFO at that name included, never followed (a link planted
/// in a shared folder must not redirect the write). Throws OutputFailure.
void write_file_in_folder(const std::string& path, const std::string& content);

/// Fails early, before a long computation, when the folder `dir` given to `option` could not
/// take the output: `dir` must be a writable folder, or be missing below a writable folder
/// (where it would be created). "" and "-" (a folder output cannot go to standard output) are
/// InvalidInput. Writability is probed with an unnamed temporary file (O_TMPFILE) that is
/// never linked; where the file system has no O_TMPFILE (e.g. /proc), with a named file or
/// folder removed at once, so nothing is left behind. Throws OutputFailure naming `dir`.
void check_output_folder(const std::string& option, const std::string& dir);

/// The same check for a file `path` given to `option`: "-" passes, "" is InvalidInput; the
/// name (after following symbolic links) must not be a folder, and when it would be replaced
/// (a regular or a new file) its folder must exist (files do not create folders) and pass the
/// probe of check_output_folder.
void check_output_file(const std::string& option, const std::string& path);

}  // namespace vfbeam::cli
