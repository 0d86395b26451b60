#include "io/MatIsolatedReader.h"

#include "io/RigLogError.h"

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <limits>
#include <new>
#include <poll.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

// Address space cannot be limited under AddressSanitizer (its shadow memory is reserved up front).
#if defined(__SANITIZE_ADDRESS__)
#define ROTORTWIN_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define ROTORTWIN_ASAN 1
#endif
#endif

#ifndef ROTORTWIN_MAT73_READER_FROM_BINDIR
#define ROTORTWIN_MAT73_READER_FROM_BINDIR "../libexec/rotortwin/rotortwin-mat73-reader"
#endif

namespace rotortwin::io
{
namespace
{

constexpr char kMagic[8] = { 'R', 'T', 'M', 'A', 'T', '7', '3', '\n' };
constexpr std::uint32_t kProtocolVersion = 1;
/// Longest name, warning or message the parent takes (far above anything matio gives).
constexpr std::uint32_t kMaxText = 1u << 20;
/// Most variable names the parent takes in one file.
constexpr std::uint32_t kMaxNames = 1u << 20;

// ---- the child's end ----------------------------------------------------------------------

/// Buffered writes to a file descriptor; remembers a failed write (the parent went away).
class FdWriter
{
public:
  explicit FdWriter(int fd)
    : m_fd(fd)
  {
  }
  void bytes(const void* data, std::size_t n)
  {
    const auto* p = static_cast<const char*>(data);
    while (n > 0)
    {
      if (m_used == sizeof m_buffer)
        flush();
      if (m_failed)
        return;
      const std::size_t take = std::min(n, sizeof m_buffer - m_used);
      std::memcpy(m_buffer + m_used, p, take);
      m_used += take;
      p += take;
      n -= take;
    }
  }
  template<class T>
  void value(T v)
  {
    bytes(&v, sizeof v);
  }
  void text(const std::string& s)
  {
    const std::size_t n = std::min<std::size_t>(s.size(), kMaxText);
    value(static_cast<std::uint32_t>(n));
    bytes(s.data(), n);
  }
  void flush()
  {
    std::size_t done = 0;
    while (!m_failed && done < m_used)
    {
      const ssize_t w = ::write(m_fd, m_buffer + done, m_used - done);
      if (w < 0 && errno == EINTR)
        continue;
      if (w <= 0)
        m_failed = true;
      else
        done += static_cast<std::size_t>(w);
    }
    m_used = 0;
  }
  bool failed() const { return m_failed; }

private:
  int m_fd;
  char m_buffer[1 << 16];
  std::size_t m_used = 0;
  bool m_failed = false;
};

/// Sends what readMatContents finds as records.
class StreamingSink : public MatContentsSink
{
public:
  explicit StreamingSink(FdWriter& out)
    : m_out(out)
  {
  }
  void names(const std::vector<std::string>& n) override
  {
    m_out.value('N');
    m_out.value(static_cast<std::uint32_t>(std::min<std::size_t>(n.size(), kMaxNames)));
    for (std::size_t i = 0; i < n.size() && i < kMaxNames; ++i)
      m_out.text(n[i]);
  }
  void variable(MatVariable&& v) override
  {
    m_out.value('V');
    m_out.text(v.name);
    m_out.value(static_cast<std::uint8_t>(v.complex ? 1 : 0));
    m_out.value(static_cast<std::uint64_t>(v.rows));
    m_out.value(static_cast<std::uint64_t>(v.cols));
    m_out.bytes(v.re.data(), v.re.size() * sizeof(double));
    if (v.complex)
      m_out.bytes(v.im.data(), v.im.size() * sizeof(double));
  }
  void warning(const std::string& text) override
  {
    m_out.value('W');
    m_out.text(text);
  }

private:
  FdWriter& m_out;
};

void writeError(FdWriter& out,
                RigLogProblem problem,
                const FileLocation& where,
                const std::string& reason)
{
  out.value('E');
  out.value(static_cast<std::uint8_t>(problem));
  out.value(static_cast<std::uint64_t>(where.line));
  out.value(static_cast<std::uint64_t>(where.column));
  out.value(static_cast<std::int64_t>(where.byteOffset));
  out.text(reason);
}

// ---- the parent's end ---------------------------------------------------------------------

/// The child and its pipe; a child still running when this goes away is killed and reaped.
class ChildProcess
{
public:
  ChildProcess() = default;
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;
  ~ChildProcess()
  {
    closePipe();
    if (m_pid > 0)
    {
      ::kill(m_pid, SIGKILL);
      int status = 0;
      while (::waitpid(m_pid, &status, 0) < 0 && errno == EINTR)
      {
      }
    }
  }

  /// Starts `program` with `args` (argv[0] included); false when it could not be started.
  bool start(const std::string& program, const std::vector<std::string>& args)
  {
    int fds[2];
    if (::pipe2(fds, O_CLOEXEC) != 0)
      return false;
    m_fd = fds[0];
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_adddup2(&actions, fds[1], 1);
    posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
    posix_spawnattr_t attributes;
    posix_spawnattr_init(&attributes);
    // Default handling of the signals that end the child when something goes wrong, and none
    // blocked, whatever the calling thread has set.
    sigset_t none, defaults;
    sigemptyset(&none);
    sigemptyset(&defaults);
    for (int s : { SIGPIPE, SIGXCPU, SIGSEGV, SIGBUS, SIGABRT, SIGTERM })
      sigaddset(&defaults, s);
    posix_spawnattr_setsigmask(&attributes, &none);
    posix_spawnattr_setsigdefault(&attributes, &defaults);
    posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);
    std::vector<char*> argv;
    for (const auto& a : args)
      argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    const int rc =
      ::posix_spawn(&m_pid, program.c_str(), &actions, &attributes, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    posix_spawnattr_destroy(&attributes);
    ::close(fds[1]);
    if (rc != 0)
    {
      m_pid = -1;
      errno = rc;
      return false;
    }
    return true;
  }

  int fd() const { return m_fd; }
  void closePipe()
  {
    if (m_fd >= 0)
      ::close(m_fd);
    m_fd = -1;
  }

  /// Waits for the child to end (its pipe is closed first, so a writing child ends too); one
  /// still running after graceMs is killed. Returns its wait status (-1 if unknown).
  int wait(int graceMs)
  {
    closePipe();
    int status = 0;
    for (int waitedMs = 0;; ++waitedMs)
    {
      const pid_t r = ::waitpid(m_pid, &status, waitedMs < graceMs ? WNOHANG : 0);
      if (r == m_pid)
        break;
      if (r < 0 && errno != EINTR)
      {
        status = -1;
        break;
      }
      if (r == 0)
      {
        if (waitedMs + 1 == graceMs)
          ::kill(m_pid, SIGKILL);
        ::usleep(1000);
      }
    }
    m_pid = -1;
    return status;
  }

private:
  pid_t m_pid = -1;
  int m_fd = -1;
};

/// Reads exact byte counts from the child's pipe, checking for cancel while it waits.
class PipeReader
{
public:
  PipeReader(int fd, const std::string& path, const ReadOptions& options, std::uint64_t fileBytes)
    : m_fd(fd)
    , m_path(path)
    , m_options(options)
    , m_fileBytes(fileBytes)
    , m_lastProgress(std::chrono::steady_clock::now())
  {
  }

  /// Fills `n` bytes; false when the pipe ends first (the child stopped).
  bool bytes(void* data, std::size_t n)
  {
    auto* p = static_cast<char*>(data);
    while (n > 0)
    {
      if (m_begin == m_end && !fill())
        return false;
      const std::size_t take = std::min(n, m_end - m_begin);
      std::memcpy(p, m_buffer + m_begin, take);
      m_begin += take;
      p += take;
      n -= take;
    }
    return true;
  }
  template<class T>
  bool value(T& v)
  {
    return bytes(&v, sizeof v);
  }
  bool text(std::string& s)
  {
    std::uint32_t n = 0;
    if (!value(n) || n > kMaxText)
      return false;
    s.resize(n);
    return bytes(s.data(), n);
  }

private:
  bool fill()
  {
    m_begin = m_end = 0;
    while (true)
    {
      checkCancel();
      pollfd pfd{ m_fd, POLLIN, 0 };
      const int ready = ::poll(&pfd, 1, 100);
      if (ready < 0 && errno == EINTR)
        continue;
      if (ready < 0)
        return false;
      if (ready == 0)
        continue;
      const ssize_t r = ::read(m_fd, m_buffer, sizeof m_buffer);
      if (r < 0 && (errno == EINTR || errno == EAGAIN))
        continue;
      if (r <= 0)
        return false;
      m_end = static_cast<std::size_t>(r);
      return true;
    }
  }

  void checkCancel()
  {
    if (m_options.cancel && m_options.cancel->load())
      throw ImportCancelled(m_path);
    const auto now = std::chrono::steady_clock::now();
    if (m_options.progress && now - m_lastProgress > std::chrono::milliseconds(100))
    {
      m_lastProgress = now;
      // The child reports no position in the file: the bar stays at its start until the end.
      if (!m_options.progress(0, m_fileBytes))
        throw ImportCancelled(m_path);
    }
  }

  int m_fd;
  const std::string& m_path;
  const ReadOptions& m_options;
  std::uint64_t m_fileBytes;
  std::chrono::steady_clock::time_point m_lastProgress;
  char m_buffer[1 << 16];
  std::size_t m_begin = 0, m_end = 0;
};

/// The child's answer as far as it was well formed.
struct ChildAnswer
{
  bool complete = false; ///< the 'Z' record arrived
  bool malformed = false;
  bool hasError = false;
  RigLogProblem problem = RigLogProblem::General;
  FileLocation where;
  std::string reason;
};

bool readDoubles(PipeReader& in,
                 std::uint64_t n,
                 std::uint64_t reserveLimit,
                 std::vector<double>& out)
{
  out.clear();
  out.reserve(static_cast<std::size_t>(std::min(n, reserveLimit)));
  constexpr std::uint64_t kChunk = 1u << 16;
  for (std::uint64_t done = 0; done < n;)
  {
    const std::uint64_t take = std::min(kChunk, n - done);
    out.resize(static_cast<std::size_t>(done + take));
    if (!in.bytes(out.data() + done, static_cast<std::size_t>(take) * sizeof(double)))
      return false;
    done += take;
  }
  return true;
}

ChildAnswer readAnswer(PipeReader& in, std::uint64_t fileBytes, MatContentsSink& sink)
{
  ChildAnswer answer;
  char magic[sizeof kMagic];
  std::uint32_t version = 0;
  if (!in.bytes(magic, sizeof magic) || std::memcmp(magic, kMagic, sizeof kMagic) != 0 ||
      !in.value(version) || version != kProtocolVersion)
  {
    answer.malformed = true;
    return answer;
  }
  const double maxBytes = maxMatVariableBytes(static_cast<double>(fileBytes));
  // Reserve no more than a plausible amount up front (data beyond 16 x the file size arrives
  // before it is allocated).
  const std::uint64_t reserveLimit = fileBytes * 2 + 65536;
  while (true)
  {
    char tag = 0;
    if (!in.value(tag))
    {
      answer.malformed = true;
      return answer;
    }
    switch (tag)
    {
      case 'N':
      {
        std::uint32_t count = 0;
        if (!in.value(count) || count > kMaxNames)
        {
          answer.malformed = true;
          return answer;
        }
        std::vector<std::string> names(count);
        for (auto& n : names)
          if (!in.text(n))
          {
            answer.malformed = true;
            return answer;
          }
        sink.names(names);
        break;
      }
      case 'W':
      {
        std::string text;
        if (!in.text(text))
        {
          answer.malformed = true;
          return answer;
        }
        sink.warning(text);
        break;
      }
      case 'V':
      {
        MatVariable v;
        std::uint8_t complex = 0;
        std::uint64_t rows = 0, cols = 0;
        if (!in.text(v.name) || !in.value(complex) || complex > 1 || !in.value(rows) ||
            !in.value(cols) || rows == 0 || cols == 0 ||
            static_cast<double>(rows) * static_cast<double>(cols) * sizeof(double) *
                (complex ? 2.0 : 1.0) >
              maxBytes)
        {
          answer.malformed = true;
          return answer;
        }
        v.rows = static_cast<std::size_t>(rows);
        v.cols = static_cast<std::size_t>(cols);
        v.complex = complex != 0;
        const std::uint64_t n = rows * cols;
        if (!readDoubles(in, n, reserveLimit, v.re) ||
            (v.complex && !readDoubles(in, n, reserveLimit, v.im)))
        {
          answer.malformed = true;
          return answer;
        }
        sink.variable(std::move(v));
        break;
      }
      case 'E':
      {
        std::uint8_t problem = 0;
        std::uint64_t line = 0, column = 0;
        std::int64_t offset = -1;
        if (!in.value(problem) || problem > static_cast<std::uint8_t>(RigLogProblem::Truncated) ||
            !in.value(line) || !in.value(column) || !in.value(offset) || !in.text(answer.reason))
        {
          answer.malformed = true;
          return answer;
        }
        answer.hasError = true;
        answer.problem = static_cast<RigLogProblem>(problem);
        answer.where.line = static_cast<std::size_t>(line);
        answer.where.column = static_cast<std::size_t>(column);
        answer.where.byteOffset = offset;
        break;
      }
      case 'Z':
        answer.complete = true;
        return answer;
      default:
        answer.malformed = true;
        return answer;
    }
  }
}

std::string findMat73Reader()
{
  if (const char* env = std::getenv("ROTORTWIN_MAT73_READER"); env && *env)
    return env;
  char exe[4096];
  const ssize_t n = ::readlink("/proc/self/exe", exe, sizeof exe - 1);
  if (n > 0)
  {
    const std::filesystem::path installed =
      std::filesystem::path(std::string(exe, static_cast<std::size_t>(n))).parent_path() /
      ROTORTWIN_MAT73_READER_FROM_BINDIR;
    if (::access(installed.c_str(), X_OK) == 0)
      return installed.lexically_normal().string();
  }
#ifdef ROTORTWIN_MAT73_READER_BUILD_PATH
  if (::access(ROTORTWIN_MAT73_READER_BUILD_PATH, X_OK) == 0)
    return ROTORTWIN_MAT73_READER_BUILD_PATH;
#endif
  return {};
}

/// What the wait status of a child that gave no complete answer says, in the user's words.
std::string whyTheChildStopped(int status)
{
  if (status != -1 && WIFSIGNALED(status))
  {
    const int sig = WTERMSIG(status);
    if (sig == SIGXCPU)
      return "the HDF5 library did not finish reading it within " +
             std::to_string(kMat73ReaderCpuSeconds) + " s";
    const char* name = ::strsignal(sig);
    return std::string("the HDF5 library failed on it (") + (name ? name : "signal") + ")";
  }
  if (status != -1 && WIFEXITED(status) && WEXITSTATUS(status) != 0)
    return "the HDF5 library failed on it (the reader stopped with code " +
           std::to_string(WEXITSTATUS(status)) + ")";
  return "the reader's answer was incomplete";
}

} // namespace

void readMatContentsIsolated(const std::string& path,
                             const ReadOptions& options,
                             MatContentsSink& sink)
{
  const std::string program = findMat73Reader();
  if (program.empty())
    throw RigLogError(path,
                      "cannot read MAT v7.3 files: the program that reads them "
                      "(rotortwin-mat73-reader) is not installed with RotorTwin");
  std::error_code ec;
  const std::uint64_t fileBytes = std::filesystem::file_size(path, ec);
  if (ec)
    throw RigLogError(path, "cannot open file: " + ec.message());

  ChildProcess child;
  std::vector<std::string> args{ program };
  if (options.skipUnsupported)
    args.emplace_back("--skip-unsupported");
  args.emplace_back("--");
  args.push_back(path);
  if (!child.start(program, args))
    throw RigLogError(path,
                      "cannot start the program that reads MAT v7.3 files (" + program +
                        "): " + std::strerror(errno));
  MatContents received;
  ChildAnswer answer;
  {
    PipeReader in(child.fd(), path, options, fileBytes);
    answer = readAnswer(in, fileBytes, received);
  }
  // After a complete answer or the end of the pipe the child is ending; one that is not within
  // 5 s (an answer that made no sense while it still ran) is killed.
  const int status = child.wait(5000);
  const bool clean = status != -1 && WIFEXITED(status) && WEXITSTATUS(status) == 0;
  if (!answer.complete || answer.malformed || !clean)
    throw RigLogError(path,
                      "the MAT v7.3 (HDF5) file is damaged: " + whyTheChildStopped(status) +
                        "; nothing was read from it");
  if (answer.hasError)
    throw RigLogError(path, answer.reason, answer.where, answer.problem);
  sink.names(received.variableNames);
  for (auto& v : received.variables)
    sink.variable(std::move(v));
  for (const auto& w : received.warnings)
    sink.warning(w);
}

int runMat73ReaderChild(int argc, char** argv)
{
  // In a sanitizer build this process's reports go where ASAN_OPTIONS / UBSAN_OPTIONS log_path
  // (inherited) say, named after this program: the sanitizer pass keeps one that lies inside
  // libhdf5 (a damaged file, which this process exists to contain) apart from one in RotorTwin's
  // or matio's code, which fails the pass (scripts/test.sh, contained_in_libhdf5).
  // A crash on a damaged file is expected here: no core file.
  const rlimit noCore{ 0, 0 };
  ::setrlimit(RLIMIT_CORE, &noCore);
  const rlimit cpu{ static_cast<rlim_t>(kMat73ReaderCpuSeconds),
                    static_cast<rlim_t>(kMat73ReaderCpuSeconds + 5) };
  ::setrlimit(RLIMIT_CPU, &cpu);
  bool skipUnsupported = false;
  std::string path;
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    if (a == "--skip-unsupported")
      skipUnsupported = true;
    else if (a == "--" && i + 1 < argc)
    {
      path = argv[i + 1];
      break;
    }
    else
      path = a;
  }
  if (path.empty())
    return 2;
  // Memory: libhdf5 sizes buffers from the file's own headers (fuzz_mat: a damaged 4.4 KB file
  // made it take 4.2 GB and 42 s). The child may use 1 GiB plus 32 times the file's size (a
  // whole uncompressed variable, matio's copy of it and ours, with room for compression up to
  // about 16:1), at most three quarters of the computer's memory.
  std::uint64_t limitBytes = 0;
  struct stat st
  {
  };
  if (::stat(path.c_str(), &st) == 0)
  {
    limitBytes = (1ull << 30) + 32ull * static_cast<std::uint64_t>(st.st_size);
    const long pages = ::sysconf(_SC_PHYS_PAGES), pageBytes = ::sysconf(_SC_PAGESIZE);
    if (pages > 0 && pageBytes > 0)
      limitBytes = std::min<std::uint64_t>(limitBytes,
                                           static_cast<std::uint64_t>(pages) *
                                             static_cast<std::uint64_t>(pageBytes) / 4 * 3);
#ifndef ROTORTWIN_ASAN
    const rlimit memory{ static_cast<rlim_t>(limitBytes), static_cast<rlim_t>(limitBytes) };
    ::setrlimit(RLIMIT_AS, &memory);
#endif
  }
  FdWriter out(1);
  out.bytes(kMagic, sizeof kMagic);
  out.value(kProtocolVersion);
  StreamingSink sink(out);
  try
  {
    readMatContents(path, skipUnsupported, sink);
  }
  catch (const RigLogError& e)
  {
    FileLocation where;
    where.line = e.line();
    where.column = e.column();
    where.byteOffset = e.byteOffset();
    writeError(out, e.problem(), where, e.reason());
  }
  catch (const std::bad_alloc&)
  {
    writeError(out,
               RigLogProblem::General,
               {},
               "reading it needs more than the " + std::to_string(limitBytes >> 20) +
                 " MB allowed for a file of its size (a damaged file, or data compressed more "
                 "than about 16:1)");
  }
  catch (const std::exception& e)
  {
    writeError(out, RigLogProblem::General, {}, std::string("cannot read it: ") + e.what());
  }
  out.value('Z');
  out.flush();
  // A one-shot process: the system takes back its memory. Leaving through _exit skips the
  // static destructors and LeakSanitizer's exit check, which would count libhdf5's own cache
  // entries left by a damaged file (tests/sanitizers/lsan.supp) as this program's failure.
  ::_exit(out.failed() ? 3 : 0);
}

} // namespace rotortwin::io
