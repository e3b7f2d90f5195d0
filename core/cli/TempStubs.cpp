// Scaffolding while the commands are written; removed before the first landing.
#include <stdexcept>

#include "core/cli/Commands.h"

namespace sw::cli {
int runInfo(const std::vector<std::string>&, Progress&) { throw std::runtime_error("wip"); }
int runSimulate(const std::vector<std::string>&, Progress&) { throw std::runtime_error("wip"); }
int runImportCloud(const std::vector<std::string>&, Progress&) { throw std::runtime_error("wip"); }
}  // namespace sw::cli
