// libFuzzer target for the PCD reader, including its LZF decompressor (docs/fuzzing.md).
#include "CloudFuzzTarget.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return sw::fuzz::fuzzCloudParser(&sw::parsePcd, "fuzz/cloud.pcd", data, size);
}
