// The smallest change found reliably (issue 5): a sweep over the footprint and the depth of wall
// changes, on simulated shafts with 5 mm range noise and the default detection settings.
//
// Each run simulates the demo shaft (its drift, buntons, rails, pipe and wall texture) with one
// depth (displacement) for all its changes and every footprint of the sweep several times: half
// bulges (gains), half spalls (losses), at bearings clear of the installations and at least
// 0.8 m from a bunton level. Both campaigns are fused, the current either from the poses a
// perfect alignment gives (the detector alone, the default) or aligned by the inspect pipeline
// (--aligned), and compared. A truth change counts as found when a detection matches it as the
// scorer of the tests matches (centre in the box inflated by 0.25 m, one to one); every
// detection that matches nothing is a false change.
//
//   bench_change_sweep [--aligned] [--seeds N] [--false-rate N] [--json FILE]
//
// --false-rate sets ChangeConfig::false_rate_per_100m (0: no false-alarm limit), to see what the
// limit costs; the default is the detector's.
//
// Prints one table of found / placed per footprint and depth, the false changes per run, and the
// smallest footprint and depth at which every change of that size and all larger ones was found.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "core/campaign/Campaign.h"
#include "core/change/ChangesFile.h"
#include "core/pipeline/Inspection.h"
#include "core/sim/Presets.h"
#include "core/sim/Simulator.h"
#include "core/sim/Truth.h"
#include "support/ChangeScenes.h"
#include "support/ChangeScorer.h"
#include "support/TestSupport.h"

namespace {

const std::vector<double> kFootprints = {0.1, 0.15, 0.2, 0.3, 0.5};   // m, square on the wall
const std::vector<double> kDepths = {0.01, 0.015, 0.02, 0.03, 0.05};  // m
constexpr int kRepeats = 4;  // per footprint and run: two bulges, two spalls

// Wall changes in pairs on opposite sides of the shaft, three pairs between two bunton levels.
sw::sim::SimConfig sweepConfig(double depth_m, std::uint64_t seed) {
  sw::sim::SimConfig c = sw::sim::presetConfig("demo", seed);
  c.preset = "sweep";
  c.changes.clear();
  // Bearings away from the bunton ends (30, 150, 210, 330 deg), the shadows of the guide rails
  // (90, 270 deg) and of the pipe column (243 deg).
  const double pairs[][2] = {{0, 180}, {100, 280}, {60, 120}, {300, 200}};
  const double slots[] = {0.8, 1.6, 2.4, 3.2};  // below a level (levels every 4 m)
  int k = 0;
  for (double footprint : kFootprints)
    for (int r = 0; r < kRepeats; ++r, ++k) {
      const int pair = k / 2, side = k % 2;
      const int level = pair / 4;
      sw::sim::ChangeSpec s;
      s.type = r % 2 == 0 ? sw::sim::ChangeType::Bulge : sw::sim::ChangeType::Spall;
      s.depth_m = c.bunton_first_depth_m + level * c.bunton_spacing_m + slots[pair % 4];
      s.bearing_deg = pairs[pair % 4][side];
      s.width_m = s.height_m = footprint;
      s.displacement_m = depth_m;
      c.changes.push_back(s);
    }
  const double deepest = c.changes.back().depth_m;
  c.shaft_length_m = deepest + 3;
  return c;
}

struct Run {
  double depth_m;
  std::uint64_t seed;
  std::map<double, int> found;  // per footprint
  std::size_t false_changes = 0;
  double lod_m = 0, seconds = 0;
};

sw::ChangeSet compareAligned(const sw::sim::SimConfig& config, const sw::ChangeConfig& change,
                             sw::sim::Truth* truth) {
  sw::test::TempDir dir;
  sw::sim::simulate(config, dir.path());
  *truth = sw::sim::loadTruth(dir / "truth.json");
  sw::InspectionConfig ic;
  ic.reference = dir / "reference";
  ic.current = dir / "current";
  ic.out_dir = dir / "inspection";
  ic.change = change;
  sw::runInspection(ic);
  return sw::loadChanges(dir / "inspection" / "changes.json").set;
}

int sweep(int argc, char** argv) {
  bool aligned = false;
  int seeds = 2;
  std::string json_path;
  sw::ChangeConfig change;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--aligned") {
      aligned = true;
    } else if (a == "--seeds" && i + 1 < argc) {
      seeds = std::atoi(argv[++i]);
    } else if (a == "--json" && i + 1 < argc) {
      json_path = argv[++i];
    } else if (a == "--false-rate" && i + 1 < argc) {
      change.false_rate_per_100m = std::atof(argv[++i]);
    } else {
      std::fprintf(stderr,
                   "usage: bench_change_sweep [--aligned] [--seeds N] [--false-rate N] [--json "
                   "FILE]\n");
      return 2;
    }
  }
  if (seeds < 1) {
    std::fprintf(stderr, "bench_change_sweep: --seeds must be at least 1\n");
    return 2;
  }

  std::vector<Run> runs;
  for (double depth : kDepths)
    for (int s = 1; s <= seeds; ++s) {
      const auto start = std::chrono::steady_clock::now();
      const sw::sim::SimConfig config = sweepConfig(depth, static_cast<std::uint64_t>(s));
      sw::sim::Truth truth;
      sw::ChangeSet set;
      if (aligned) {
        set = compareAligned(config, change, &truth);
      } else {
        sw::test::ComparedScene scene = sw::test::simulateAndCompare(
            config, "sweep " + std::to_string(depth * 1000) + " mm, seed " + std::to_string(s),
            change);
        truth = scene.truth;
        set = std::move(scene.changes);
      }
      // Every placed change counts (no filter): the footprint and depth are the sweep's.
      const sw::test::ScoreReport score = sw::test::scoreChanges(set.changes, truth.changes);
      Run run{depth, static_cast<std::uint64_t>(s), {}, score.fp, set.limit.threshold_m, 0};
      for (double f : kFootprints)
        run.found[f] = 0;
      std::vector<bool> matched(truth.changes.size(), false);
      for (const sw::test::MatchedPair& m : score.matches)
        matched[m.truth] = true;
      // The truth changes are in the order of config.changes (the simulator keeps it).
      for (std::size_t t = 0; t < truth.changes.size(); ++t)
        if (matched[t]) ++run.found[kFootprints[t / kRepeats]];
      run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      std::printf("depth %4.1f mm seed %d: %zu detections, %zu false, threshold %.1f mm, %.1f s\n",
                  depth * 1e3, s, set.changes.size(), score.fp, run.lod_m * 1e3, run.seconds);
      std::fflush(stdout);
      runs.push_back(run);
    }

  // found / placed per cell over the seeds.
  std::map<std::pair<double, double>, std::pair<int, int>> cell;
  std::map<double, std::size_t> false_per_depth;
  for (const Run& r : runs) {
    for (double f : kFootprints) {
      auto& c = cell[{f, r.depth_m}];
      c.first += r.found.at(f);
      c.second += kRepeats;
    }
    false_per_depth[r.depth_m] += r.false_changes;
  }
  std::printf("\nfound / placed (%s), %d seed%s\nfootprint", aligned ? "aligned" : "true poses",
              seeds, seeds == 1 ? "" : "s");
  for (double d : kDepths)
    std::printf("  %5.1f mm", d * 1e3);
  std::printf("\n");
  for (double f : kFootprints) {
    std::printf("%6.2f m ", f);
    for (double d : kDepths) {
      const auto& c = cell[{f, d}];
      std::printf("  %4d/%-3d", c.first, c.second);
    }
    std::printf("\n");
  }
  std::printf("false   ");
  for (double d : kDepths)
    std::printf("  %8zu", false_per_depth[d]);
  std::printf("\n");
  // Reliable: every change of this footprint and depth and of every larger one found.
  auto reliable = [&](double f0, double d0) {
    for (double f : kFootprints)
      for (double d : kDepths)
        if (f >= f0 && d >= d0 && cell[{f, d}].first < cell[{f, d}].second) return false;
    return true;
  };
  // Reliability grows with size, so the answer is the staircase of minimal corners.
  std::printf("smallest found reliably (every change of that size and larger):");
  bool any = false;
  for (std::size_t i = 0; i < kFootprints.size(); ++i)
    for (std::size_t j = 0; j < kDepths.size(); ++j) {
      const double f = kFootprints[i], d = kDepths[j];
      if (!reliable(f, d) || (i > 0 && reliable(kFootprints[i - 1], d)) ||
          (j > 0 && reliable(f, kDepths[j - 1])))
        continue;
      std::printf(" %.2f m x %.1f mm;", f, d * 1e3);
      any = true;
    }
  if (!any) std::printf(" none");
  std::printf("\n");

  if (!json_path.empty()) {
    std::ofstream out(json_path);
    out << "{\"mode\": \"" << (aligned ? "aligned" : "true poses") << "\", \"seeds\": " << seeds
        << ", \"repeats\": " << kRepeats << ", \"cells\": [";
    bool first = true;
    for (double f : kFootprints)
      for (double d : kDepths) {
        const auto& c = cell[{f, d}];
        out << (first ? "" : ", ") << "{\"footprint_m\": " << f << ", \"depth_m\": " << d
            << ", \"found\": " << c.first << ", \"placed\": " << c.second << "}";
        first = false;
      }
    out << "], \"false_changes\": [";
    first = true;
    for (const Run& r : runs) {
      out << (first ? "" : ", ") << "{\"depth_m\": " << r.depth_m << ", \"seed\": " << r.seed
          << ", \"false\": " << r.false_changes << ", \"threshold_m\": " << r.lod_m
          << ", \"seconds\": " << r.seconds << "}";
      first = false;
    }
    out << "]}\n";
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return sweep(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_change_sweep: %s\n", e.what());
    return 1;
  }
}
