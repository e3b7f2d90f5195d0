// Scaffolding while the commands are written; removed before the first landing.
#include <stdexcept>

#include "core/cli/Commands.h"

namespace sw::cli {}  // namespace sw::cli
