#include "core/cli/ChangeOptions.h"

#include "core/change/PointCheck.h"

namespace sw::cli {

void appendChangeOptions(std::vector<OptionSpec>& options) {
  options.push_back(
      {"--threshold", "M", "fixed detection threshold, metres (default: the level of detection)"});
  options.push_back({"--registration", "M",
                     "registration error for the level of detection, metres (default: measured)"});
  options.push_back({"--min-area", "M2", "smallest change reported, square metres (0.02)"});
  options.push_back({"--false-rate", "N",
                     "false changes from noise allowed per 100 m of shaft, expected (0.05; 0: "
                     "no such limit)"});
  options.push_back(
      {"--merge-gap", "M", "fragments closer than this form one change, metres (0.2)"});
  options.push_back(
      {"--join-gap", "M", "changes of one kind closer than this are one finding, metres (0.5)"});
  options.push_back({"--no-point-check", "",
                     "keep the changes of the volumes that the campaigns' own points do not show"});
}

ChangeConfig changeConfigFrom(const Args& a) {
  ChangeConfig c;
  if (a.value("--threshold")) c.threshold_m = a.number("--threshold", 0, 1e-4, 1.0);
  if (a.value("--registration")) c.registration_m = a.number("--registration", 0, 0.0, 1.0);
  c.min_area_m2 = a.number("--min-area", c.min_area_m2, 0.0, 100.0);
  c.false_rate_per_100m = a.number("--false-rate", c.false_rate_per_100m, 0.0, 100.0);
  c.merge_gap_m = a.number("--merge-gap", c.merge_gap_m, 0.0, 5.0);
  c.join_gap_m = a.number("--join-gap", c.join_gap_m, 0.0, 5.0);
  c.point_check = !a.flag("--no-point-check");
  return c;
}

void printChangeSummary(std::FILE* to, const ChangeSet& set) {
  const DetectionLimit& l = set.limit;
  std::fprintf(to,
               "compared %.0f m2 of wall in %.1f s; detection limit %.1f mm (%s: surface noise "
               "%.1f mm, registration %.1f mm %s)\n",
               set.coverage.compared_m2, set.seconds, l.threshold_m * 1e3,
               l.fixed ? "fixed" : "LoD95", l.surface_noise_m * 1e3, l.registration_m * 1e3,
               l.registration_source.c_str());
  std::fprintf(to, "  seen by one campaign only: %.0f m2 reference, %.0f m2 current (%zu areas)\n",
               set.coverage.reference_only_m2, set.coverage.current_only_m2, set.uncovered.size());
  std::fprintf(to, "  seen by both too few times to compare: %.0f m2\n", set.coverage.sparse_m2);
  if (const std::string w = describeMinWeight(l); !w.empty()) std::fprintf(to, "  %s\n", w.c_str());
  std::fprintf(to, "  %s\n", describeExcessLimit(l).c_str());
  std::fprintf(to, "  %s\n", describePointCheck(set).c_str());
  std::fprintf(to, "  %zu change%s\n", set.changes.size(), set.changes.size() == 1 ? "" : "s");
  for (const DetectedChange& c : set.changes)
    std::fprintf(to,
                 "  #%-3d %-4s depth %7.2f m  bearing %5.1f deg  %5.2f m2  max %5.1f mm  "
                 "mean %5.1f mm  score %.2f\n",
                 c.id, toString(c.kind), c.depth_m, c.bearing_deg, c.area_m2,
                 c.max_displacement_m * 1e3, c.mean_displacement_m * 1e3, c.score);
  for (const DetectedChange& c : set.dismissed)
    std::fprintf(to,
                 "  dismissed %-4s depth %7.2f m  bearing %5.1f deg  max %5.1f mm, but it stands "
                 "out of the points by %.1f mm\n",
                 toString(c.kind), c.depth_m, c.bearing_deg, c.max_displacement_m * 1e3,
                 c.point_standout_m.value_or(0) * 1e3);
}

}  // namespace sw::cli
