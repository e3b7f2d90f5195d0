// shaftwatch inspect REFERENCE CURRENT --out DIR [change options] [--voxel M] [--projection NAME]
//
// The command line of the inspection pipeline (core/pipeline/Inspection.h): parses the options,
// runs the steps that are not up to date, prints what each step did on stderr and the summary
// on stdout.
#include <cstdio>
#include <string>

#include "core/cli/Args.h"
#include "core/cli/ChangeOptions.h"
#include "core/cli/Commands.h"
#include "core/cli/CommonOptions.h"
#include "core/pipeline/Inspection.h"
#include "core/util/Log.h"

namespace sw::cli {

int runInspect(const std::vector<std::string>& args, Progress& progress) {
  std::vector<OptionSpec> options = {
      {"--out", "DIR", "output directory (resumed when it holds an earlier run)"},
      {"--voxel", "M", "voxel size, metres (0.02)"},
      {"--projection", "NAME",
       "points campaigns: auto (default: cylindrical for profiles), cube-map or cylindrical"}};
  appendChangeOptions(options);
  const Args a(args, options, 2, 2);
  InspectionConfig config;
  config.out_dir = a.required("--out");
  config.reference = a.positional()[0];
  config.current = a.positional()[1];
  config.change = changeConfigFrom(a);
  config.align.fuse.projection = projectionOption(a);
  config.align.fuse.volume = voxelOption(a);

  // The steps' messages are part of this command's output (the default sink shows warnings
  // only).
  setLogSink([](LogLevel level, std::string_view message) {
    if (level == LogLevel::Debug) return;
    const char* prefix = level == LogLevel::Error     ? "error: "
                         : level == LogLevel::Warning ? "warning: "
                                                      : "";
    std::fprintf(stderr, "shaftwatch inspect: %s%.*s\n", prefix, static_cast<int>(message.size()),
                 message.data());
  });
  const InspectionResult result = runInspection(config, progress);
  std::fputs(result.summary.c_str(), stdout);
  std::printf("\nwrote %s\n", result.paths.changes.string().c_str());
  return 0;
}

}  // namespace sw::cli
