// libFuzzer target for the WAV reader (see FuzzEntryPoints.h).
#include "FuzzEntryPoints.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  rotortwin::fuzz::fuzzWav(data, size);
  return 0;
}
