#include "CommandOutput.h"

#include <cmath>
#include <cstdio>

namespace rotortwin::cli
{

std::string fmt(const char* format, double value)
{
  if (!std::isfinite(value))
    return "-";
  char buffer[128];
  std::snprintf(buffer, sizeof buffer, format, value);
  return buffer;
}

} // namespace rotortwin::cli
