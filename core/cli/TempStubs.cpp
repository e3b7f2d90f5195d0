// Scaffolding while the commands are written; removed before the first landing.
#include <stdexcept>

#include "core/cli/Commands.h"

namespace sw::cli {
int runSimulate(const std::vector<std::string>&, Progress&) { throw std::runtime_error("wip"); }
}  // namespace sw::cli
