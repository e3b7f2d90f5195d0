#pragma once
// alignment.json: what `shaftwatch align` measured, per frame and in summary
// (docs/alignment-format.md).
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "core/align/CampaignAlignment.h"

namespace sw {

struct AlignmentSources {
  std::string reference;   // path or name of the reference campaign or volume
  std::string current;     // path or name of the current campaign
  std::string created_by;  // "shaftwatch 0.1.0"
};

nlohmann::json alignmentToJson(const AlignResult& result, const AlignConfig& config,
                               const AlignmentSources& sources);

// The aligned campaign as it is saved in `directory`: the same frames, read from where they
// are (file paths rewritten relative to `directory`, or absolute when no relative path exists).
Campaign campaignReferencedFrom(const Campaign& campaign, const std::filesystem::path& directory);

}  // namespace sw
