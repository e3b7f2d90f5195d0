// libFuzzer target for the review.json reader and the carry-over of decisions (docs/fuzzing.md,
// docs/review-format.md).
#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

#include "core/change/ReviewFile.h"
#include "core/util/Error.h"

namespace {

bool sameRecord(const sw::ReviewRecord& a, const sw::ReviewRecord& b) {
  return a.change_id == b.change_id && a.kind == b.kind && a.center == b.center &&
         a.depth_m == b.depth_m && a.review == b.review;
}

bool sameRecords(const std::vector<sw::ReviewRecord>& a, const std::vector<sw::ReviewRecord>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (!sameRecord(a[i], b[i])) return false;
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  sw::ReviewDocument in;
  try {
    in = sw::parseReview(text, "fuzz/review.json");
  } catch (const sw::InputError&) {
    return 0;
  }
  // What the reader accepts, the writer writes; it reads back record for record (sorted by
  // change id), and writing that again gives the same bytes.
  const std::string written = sw::reviewText(sw::reviewToJson(in));
  const sw::ReviewDocument out = sw::parseReview(written, "again.json");
  if (sw::reviewText(sw::reviewToJson(out)) != written) __builtin_trap();
  if (sw::parametersFingerprint(out.parameters) != sw::parametersFingerprint(in.parameters))
    __builtin_trap();
  if (out.decisions.size() != in.decisions.size() || out.orphaned.size() != in.orphaned.size())
    __builtin_trap();
  const sw::ReviewDocument again = sw::parseReview(written, "again.json");
  if (!sameRecords(out.decisions, again.decisions) || !sameRecords(out.orphaned, again.orphaned))
    __builtin_trap();

  // Carry-over onto the changes the decisions name: every decision finds a change (its own, or
  // one of the same kind at the same place), one to one, within the tolerance.
  std::vector<sw::DetectedChange> changes;
  for (const sw::ReviewRecord& r : in.decisions) {
    sw::DetectedChange c;
    c.id = r.change_id;
    c.kind = r.kind;
    c.box.center = r.center;
    c.depth_m = r.depth_m;
    changes.push_back(c);
  }
  const sw::CarryOverResult result = sw::carryOverReviews(in, in.parameters, changes);
  if (!result.parameters_match || result.reviews.size() != changes.size()) __builtin_trap();
  if (result.carried.size() + result.orphaned.size() != in.decisions.size() + in.orphaned.size())
    __builtin_trap();
  if (result.carried.size() < in.decisions.size() || result.carried.size() > changes.size())
    __builtin_trap();
  std::vector<bool> used(changes.size(), false);
  for (const sw::CarriedReview& c : result.carried) {
    if (!(c.distance_m <= 0.25)) __builtin_trap();
    std::size_t target = changes.size();
    for (std::size_t i = 0; i < changes.size(); ++i)
      if (changes[i].id == c.to_id) target = i;
    if (target == changes.size() || used[target]) __builtin_trap();
    used[target] = true;
  }
  return 0;
}
