// libFuzzer target for the MAT reader (see FuzzEntryPoints.h).
#include "FuzzEntryPoints.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  rotortwin::fuzz::fuzzMat(data, size);
  return 0;
}
