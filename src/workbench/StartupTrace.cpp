#include "workbench/StartupTrace.h"

#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <unistd.h>

namespace rotortwin::workbench
{
namespace
{
/// Seconds since boot when the process started (/proc/self/stat field 22), or a negative
/// number when it cannot be read.
double processStartSinceBootS()
{
  std::FILE* f = std::fopen("/proc/self/stat", "r");
  if (!f)
    return -1.0;
  char buffer[2048];
  const std::size_t n = std::fread(buffer, 1, sizeof buffer - 1, f);
  std::fclose(f);
  buffer[n] = '\0';
  // The command name (field 2) may hold spaces: count fields after its closing parenthesis.
  const char* p = nullptr;
  for (const char* c = buffer; *c; ++c)
    if (*c == ')')
      p = c;
  if (!p)
    return -1.0;
  int field = 2;
  unsigned long long start = 0;
  for (const char* c = p + 1; *c; ++c)
    if (*c == ' ' && ++field == 22)
    {
      start = std::strtoull(c + 1, nullptr, 10);
      break;
    }
  return static_cast<double>(start) / static_cast<double>(sysconf(_SC_CLK_TCK));
}

double secondsOf(clockid_t clock)
{
  timespec t{};
  clock_gettime(clock, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}
} // namespace

void traceStartup(const char* phase)
{
  static const bool enabled = std::getenv("ROTORTWIN_STARTUP_TRACE") != nullptr;
  if (!enabled)
    return;
  static const double startS = processStartSinceBootS();
  const double wallMs = 1e3 * (secondsOf(CLOCK_BOOTTIME) - startS);
  const double cpuMs = 1e3 * secondsOf(CLOCK_THREAD_CPUTIME_ID);
  std::fprintf(stderr, "startup %8.1f ms wall %8.1f ms cpu  %s\n", wallMs, cpuMs, phase);
}

} // namespace rotortwin::workbench
