#pragma once
// The change-detection options that `diff` and `inspect` share, and their printed summary.
#include <cstdio>
#include <vector>

#include "core/change/ChangeDetection.h"
#include "core/cli/Args.h"

namespace sw::cli {

void appendChangeOptions(std::vector<OptionSpec>& options);
// Throws UsageError for values out of range.
ChangeConfig changeConfigFrom(const Args& a);
// A few lines: the detection limit, coverage and one line per change.
void printChangeSummary(std::FILE* to, const ChangeSet& set);

}  // namespace sw::cli
