#pragma once
// One function per subcommand. Each parses its own options with Args and throws UsageError,
// InputError or another exception; Cli.cpp maps those to exit statuses.

#include <string>
#include <vector>

#include "core/util/Progress.h"

namespace sw::cli {

int runInfo(const std::vector<std::string>& args, Progress& progress);
int runSimulate(const std::vector<std::string>& args, Progress& progress);
int runImportCloud(const std::vector<std::string>& args, Progress& progress);
int runFuse(const std::vector<std::string>& args, Progress& progress);
int runMesh(const std::vector<std::string>& args, Progress& progress);
int runSlice(const std::vector<std::string>& args, Progress& progress);
int runAlign(const std::vector<std::string>& args, Progress& progress);
int runDiff(const std::vector<std::string>& args, Progress& progress);
int runInspect(const std::vector<std::string>& args, Progress& progress);

}  // namespace sw::cli
