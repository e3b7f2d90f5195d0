// libFuzzer target for the PLY reader (ascii and binary) (docs/fuzzing.md).
#include "CloudFuzzTarget.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return sw::fuzz::fuzzCloudParser(&sw::parsePly, "fuzz/cloud.ply", data, size);
}
