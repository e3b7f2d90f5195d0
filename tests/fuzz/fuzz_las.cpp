// libFuzzer target for the LAS reader (docs/fuzzing.md).
#include "CloudFuzzTarget.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return sw::fuzz::fuzzCloudParser(&sw::parseLas, "fuzz/cloud.las", data, size);
}
