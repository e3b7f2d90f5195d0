// libFuzzer target for the XYZ/CSV/PTS text reader (docs/fuzzing.md).
#include "CloudFuzzTarget.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return sw::fuzz::fuzzCloudParser(&sw::parseXyz, "fuzz/cloud.xyz", data, size);
}
