// libFuzzer target for the model reader (see FuzzEntryPoints.h).
#include "FuzzEntryPoints.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  rotortwin::fuzz::fuzzModel(data, size);
  return 0;
}
