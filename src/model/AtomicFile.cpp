#include "model/AtomicFile.h"

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

namespace rotortwin::model
{

namespace
{

/// The process umask, read without changing it for good (umask() only sets; read it from
/// /proc where available, else assume the common 022).
mode_t currentUmask()
{
  if (std::FILE* f = std::fopen("/proc/self/status", "r"))
  {
    char line[256];
    unsigned mask = 022;
    while (std::fgets(line, sizeof line, f))
      if (std::sscanf(line, "Umask: %o", &mask) == 1)
        break;
    std::fclose(f);
    return static_cast<mode_t>(mask);
  }
  return 022;
}

} // namespace

std::string temporaryPatternFor(const std::string& path)
{
  return path + ".tmp-XXXXXX";
}

void removeStaleTemporaries(const std::string& path)
{
  namespace fs = std::filesystem;
  const fs::path target(path);
  const std::string prefix = target.filename().string() + ".tmp-";
  const std::size_t nameLength = prefix.size() + 6; // mkstemp's six characters
  const fs::path folder = target.has_parent_path() ? target.parent_path() : fs::path(".");
  std::error_code ec;
  fs::directory_iterator it(folder, ec);
  if (ec)
    return;
  const auto now = fs::file_time_type::clock::now();
  for (const fs::directory_entry& entry : it)
  {
    const std::string name = entry.path().filename().string();
    if (name.size() != nameLength || name.compare(0, prefix.size(), prefix) != 0)
      continue;
    std::error_code e;
    if (!entry.is_regular_file(e) || entry.is_symlink(e))
      continue;
    const auto changed = fs::last_write_time(entry.path(), e);
    if (e || now - changed < std::chrono::seconds(kStaleTemporaryAgeS))
      continue;
    const int fd = ::open(entry.path().c_str(), O_RDONLY | O_CLOEXEC | O_NOFOLLOW);
    if (fd < 0)
      continue;
    // Held by a live writer: LOCK_NB fails with EWOULDBLOCK and the file stays.
    if (::flock(fd, LOCK_EX | LOCK_NB) == 0)
      ::unlink(entry.path().c_str());
    ::close(fd);
  }
}

void writeFileAtomically(const std::string& path, std::string_view data)
{
  if (path.empty())
    throw FileWriteError("", "no output file name given");
  removeStaleTemporaries(path);
  std::string temp = temporaryPatternFor(path);
  const int fd = ::mkostemp(temp.data(), O_CLOEXEC);
  if (fd < 0)
  {
    const int err = errno;
    throw FileWriteError(
      path, std::string("cannot create a temporary file beside it: ") + std::strerror(err));
  }
  // Marks the temporary as in use until the rename (removeStaleTemporaries); released by the
  // kernel when this process dies. Where flock is not supported the age alone protects it.
  ::flock(fd, LOCK_EX | LOCK_NB);
  // Every failure below: keep errno before anything else can change it, remove the temporary.
  const auto fail = [&](const char* what, int err, bool open)
  {
    if (open)
      ::close(fd);
    ::unlink(temp.c_str());
    throw FileWriteError(path, std::string(what) + ": " + std::strerror(err));
  };
  std::size_t written = 0;
  while (written < data.size())
  {
    const ssize_t n = ::write(fd, data.data() + written, data.size() - written);
    if (n < 0)
    {
      if (errno == EINTR)
        continue;
      fail("cannot write", errno, true);
    }
    written += static_cast<std::size_t>(n);
  }
  // mkstemp creates the file 0600; an output file is an ordinary document.
  if (::fchmod(fd, 0666 & ~currentUmask()) != 0)
    fail("cannot set the file's permissions", errno, true);
  if (::fsync(fd) != 0)
    fail("cannot flush to disk", errno, true);
  if (::close(fd) != 0)
    fail("cannot close", errno, false);
  if (std::rename(temp.c_str(), path.c_str()) != 0)
    fail("cannot replace the file", errno, false);
}

} // namespace rotortwin::model
