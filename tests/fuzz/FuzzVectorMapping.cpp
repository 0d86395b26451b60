// libFuzzer target for the VectorMapping parser (see FuzzEntryPoints.h).
#include "FuzzEntryPoints.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  rotortwin::fuzz::fuzzVectorMapping(data, size);
  return 0;
}
