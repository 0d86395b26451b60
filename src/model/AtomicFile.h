#pragma once
/// Writing a file so that a reader never sees half of it and a failure leaves the old file as it
/// was: the text goes to a temporary file beside the target, made by mkstemp (a unique name,
/// created with O_EXCL, so it never follows a symlink planted at that name and two writers never
/// share one), is flushed to disk, then renamed over the target (rename replaces a symlink at
/// the target itself, it does not write through it). On any failure the temporary file is
/// removed and the error names the file and the system's reason.
///
/// The one atomic writer of the project: the model file, the vector table, the channel map, UFF,
/// recovery files and every file the CLI writes go through it. It lives in the lowest layer that
/// writes files (model) so that every layer above can use it; io re-exports it (io/AtomicFile.h).

#include <stdexcept>
#include <string>
#include <string_view>

namespace rotortwin::model
{

/// Thrown when an output file cannot be written; what() is "PATH: what failed: reason".
class FileWriteError : public std::runtime_error
{
public:
  FileWriteError(const std::string& path, const std::string& reason)
    : std::runtime_error(path.empty() ? reason : path + ": " + reason)
    , m_reason(reason)
  {
  }
  /// What failed and the system's reason, without the file name.
  const std::string& reason() const { return m_reason; }

private:
  std::string m_reason;
};

/// Replace (or create) `path` with `data` atomically. The new file gets mode 0644 less the
/// process umask. Throws FileWriteError. Removes the temporaries of earlier writes of `path`
/// that were killed before their rename (removeStaleTemporaries).
void writeFileAtomically(const std::string& path, std::string_view data);

/// How long a temporary must have been left unchanged before a later write may remove it [s].
inline constexpr int kStaleTemporaryAgeS = 60;

/// A write killed before its rename (kill -9, a crash, power loss) leaves its temporary
/// "<path>.tmp-XXXXXX" beside the file. A writer holds an exclusive flock on its temporary
/// from its creation to its rename, and the kernel releases it when the writer dies, so a
/// temporary nobody holds a lock on and unchanged for kStaleTemporaryAgeS is such a leftover
/// (the age also covers the instant between a writer's mkstemp and its flock). Those are
/// removed; temporaries in use and anything not named like one are left alone. Errors
/// (an unreadable folder) are ignored: this only tidies.
void removeStaleTemporaries(const std::string& path);

/// The temporary name pattern beside `path` (for tests): "<path>.tmp-XXXXXX".
std::string temporaryPatternFor(const std::string& path);

} // namespace rotortwin::model
