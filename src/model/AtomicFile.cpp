#include "model/AtomicFile.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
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

void writeFileAtomically(const std::string& path, std::string_view data)
{
  if (path.empty())
    throw FileWriteError("", "no output file name given");
  std::string temp = temporaryPatternFor(path);
  const int fd = ::mkostemp(temp.data(), O_CLOEXEC);
  if (fd < 0)
  {
    const int err = errno;
    throw FileWriteError(
      path, std::string("cannot create a temporary file beside it: ") + std::strerror(err));
  }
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
