#pragma once
/// What one run or one file read may take of the machine's memory: refuse what would need more
/// than half of it before allocating, with the figure (issue 13, item 7: the simulate cap of
/// 5e7 samples meant about 12.8 GB; a file is read whole into memory, so one larger than the
/// machine can hold is refused from its size alone, before a byte is read).

#include <cstdint>
#include <cstdio>
#include <string>
#include <unistd.h>

namespace rotortwin::model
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
/// whatever else runs), else the sentence to refuse with; `use` names what the half is for.
inline std::string memoryProblem(double bytes, const char* use = "one run")
{
  const double budget = 0.5 * physicalMemoryBytes();
  if (budget <= 0.0 || bytes <= budget)
    return {};
  return "would need about " + memoryText(bytes) + " of memory; this machine has " +
         memoryText(2.0 * budget) + " (at most half of it is used for " + use + ")";
}

/// Empty when a file of `fileBytes`, which its reader holds in memory at up to
/// `bytesPerFileByte` bytes per byte of the file (its text and what is parsed from it), fits in
/// half the machine's memory; else "the file is 60 GB; reading it would need about ...".
inline std::string fileSizeProblem(std::uintmax_t fileBytes, double bytesPerFileByte)
{
  const std::string problem =
    memoryProblem(static_cast<double>(fileBytes) * bytesPerFileByte, "one file");
  if (problem.empty())
    return {};
  return "the file is " + memoryText(static_cast<double>(fileBytes)) + "; reading it " + problem;
}

} // namespace rotortwin::model
