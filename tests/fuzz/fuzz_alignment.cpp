// libFuzzer target for the alignment.json reader of the report (docs/fuzzing.md): every accepted
// file gives finite figures.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "core/report/ReportData.h"
#include "core/util/Error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const sw::ReportAlignment a = sw::parseReportAlignment(text, "fuzz/alignment.json");
    for (const sw::ReportAlignmentFrame& f : a.frames) {
      bool finite = std::isfinite(f.depth_m) && std::isfinite(f.correction_m) &&
                    std::isfinite(f.correction_deg) && std::isfinite(f.rms_m);
      for (const double t : f.translation_m)
        finite = finite && std::isfinite(t);
      if (!finite) std::abort();
    }
    if (!std::isfinite(a.median_rms_m) || !std::isfinite(a.max_correction_m) ||
        !std::isfinite(a.pool_m) || a.degenerate < 0 || a.pooled < 0)
      std::abort();
  } catch (const sw::InputError&) {
  }
  return 0;
}
