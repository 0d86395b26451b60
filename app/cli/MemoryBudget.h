#pragma once
/// What a CLI run may allocate: refuse an option that would need more memory than the machine
/// has before allocating, with the figure (issue 13: the simulate cap of 5e7 samples meant
/// about 12.8 GB).

#include <cstdio>
#include <string>
#include <unistd.h>

namespace rotortwin::cli
{

/// Physical memory of the machine in bytes (0 if unknown).
inline double physicalMemoryBytes()
{
  const long pages = ::sysconf(_SC_PHYS_PAGES);
  const long pageSize = ::sysconf(_SC_PAGESIZE);
  return pages > 0 && pageSize > 0 ? static_cast<double>(pages) * static_cast<double>(pageSize)
                                   : 0.0;
}

/// "4.8 GB" (decimal units).
inline std::string memoryText(double bytes)
{
  const char* units[] = { "bytes", "KB", "MB", "GB", "TB", "PB" };
  int u = 0;
  while (bytes >= 1000.0 && u < 5)
  {
    bytes /= 1000.0;
    ++u;
  }
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.3g %s", bytes, units[u]);
  return buffer;
}

/// Empty when `bytes` fits in half the machine's memory (the rest is the program, the OS and
/// whatever else runs), else the sentence to refuse with.
inline std::string memoryProblem(double bytes)
{
  const double budget = 0.5 * physicalMemoryBytes();
  if (budget <= 0.0 || bytes <= budget)
    return {};
  return "would need about " + memoryText(bytes) + " of memory; this machine has " +
         memoryText(2.0 * budget) + " (at most half of it is used for one run)";
}

} // namespace rotortwin::cli
