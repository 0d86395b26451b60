// libFuzzer target for the project file (see FuzzProjectEntryPoint.h).
#include "FuzzProjectEntryPoint.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  rotortwin::fuzz::fuzzProject(data, size);
  return 0;
}
