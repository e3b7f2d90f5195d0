// libFuzzer target for the campaign.json parser (docs/fuzzing.md).
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "core/campaign/Campaign.h"
#include "core/util/Error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const sw::Campaign c = sw::parseCampaign(text, "fuzz/campaign.json", "fuzz");
    // Whatever parses must serialise and parse again to the same frames.
    const sw::Campaign again = sw::parseCampaign(sw::campaignToJson(c), "again.json", "fuzz");
    if (again.frames.size() != c.frames.size()) __builtin_trap();
  } catch (const sw::InputError&) {
  }
  return 0;
}
