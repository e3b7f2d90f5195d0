// libFuzzer target for the truth.json reader used by the scorers (docs/fuzzing.md).
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "core/sim/Truth.h"
#include "core/util/Error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    (void)sw::sim::parseTruth(text, "fuzz/truth.json");
  } catch (const sw::InputError&) {
  }
  return 0;
}
