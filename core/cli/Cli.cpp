#include "core/cli/Cli.h"

#include <algorithm>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <iostream>
#include <span>
#include <string>
#include <vector>

#include "core/cli/Args.h"
#include "core/cli/Commands.h"
#include "core/cli/ConsoleProgress.h"
#include "core/util/Error.h"

namespace sw::cli {
namespace {

struct Command {
  const char* name;
  const char* synopsis;
  const char* summary;
  int (*run)(const std::vector<std::string>& args, Progress& progress);
  // Empty when the engine exists; otherwise what it needs ("a build with the GUI (Qt)").
  const char* pending;
};

const std::vector<Command>& commands() {
  static const std::vector<Command> table = {
      {"info", "info PATH", "describe and validate a campaign, cloud or Tiff3D file", &runInfo, ""},
      {"simulate", "simulate --preset NAME --out DIR [--seed N] [--config FILE]",
       "write a simulated reference and current campaign with truth.json", &runSimulate, ""},
      {"import-cloud", "import-cloud CLOUD --out DIR [--slice-height M]",
       "turn one world-frame cloud into a campaign of depth slices", &runImportCloud, ""},
      {"fuse",
       "fuse CAMPAIGN --out VOLUME [--voxel M] [--truncation M] [--free-space M] [--max-weight N]\n"
       "                   [--projection auto|cube-map|cylindrical] [--slice-height M] [--color]",
       "fuse a campaign into a TSD volume file", &runFuse, ""},
      {"mesh", "mesh VOLUME --out MESH.ply [--relative]", "extract the surface of a volume",
       &runMesh, ""},
      {"slice", "slice VOLUME --depth D --out PNG [--size PX] [--no-annotations]",
       "draw the red/blue slice at depth D", &runSlice, ""},
      {"align",
       "align REFERENCE CURRENT --out DIR [--voxel M] [--projection auto|cube-map|cylindrical]\n"
       "                   [--free-tilt] [--search M] [--pool M] [--scene VOLUME]",
       "correct the drift of CURRENT against REFERENCE (a campaign or a volume)", &runAlign, ""},
      {"diff",
       "diff REFERENCE CURRENT --out changes.json [--threshold M] [--registration M]\n"
       "                   [--min-area M2] [--voxel M] [--projection auto|cube-map|cylindrical]",
       "compare two volumes, or two campaigns already aligned", &runDiff, ""},
      {"inspect",
       "inspect REFERENCE CURRENT --out DIR [--threshold M] [--registration M]\n"
       "                   [--min-area M2] [--voxel M] [--projection auto|cube-map|cylindrical]",
       "fuse, align, fuse and compare; resumes in DIR", &runInspect, ""},
      // Needs Qt for the PDF: main() supplies it when built with the GUI (ui/report).
      {"report",
       "report PROJECT_OR_DIR --out report.pdf [--csv findings.csv] [--json findings.json]\n"
       "                   [--language en|de]",
       "write the inspection report", nullptr, "a build with the GUI (Qt)"},
  };
  return table;
}

// Core's commands with `extra` put in: one of the same name replaces core's entry (which says
// the command is not available in this build), others are appended.
std::vector<Command> commandsWith(std::span<const ExternalCommand> extra) {
  std::vector<Command> table = commands();
  for (const ExternalCommand& e : extra) {
    const Command c{e.name, e.synopsis, e.summary, e.run, ""};
    const auto it = std::find_if(table.begin(), table.end(),
                                 [&](const Command& t) { return std::string(t.name) == e.name; });
    if (it != table.end())
      *it = c;
    else
      table.push_back(c);
  }
  return table;
}

void printHelp(std::FILE* to, const std::vector<Command>& table) {
  std::fprintf(to,
               "ShaftWatch %s: change detection in vertical mine shafts.\n\n"
               "usage: shaftwatch                 open the desktop application\n"
               "       shaftwatch COMMAND [ARGS]  run headless\n"
               "       shaftwatch --help | --version\n\ncommands:\n",
               SHAFTWATCH_VERSION);
  for (const Command& c : table) {
    std::fprintf(to, "  %-14s %s%s\n", c.name, c.summary,
                 c.run == nullptr ? "  [not yet available]" : "");
    std::fprintf(to, "  %-14s   shaftwatch %s\n", "", c.synopsis);
  }
  std::fprintf(to,
               "\ncommon options: --quiet (no progress on stderr), --help\n"
               "exit status: 0 success, 1 failure while running, 2 bad usage or bad input\n");
}

const Command* findCommand(const std::vector<Command>& table, const std::string& name) {
  const auto it =
      std::find_if(table.begin(), table.end(), [&](const Command& c) { return name == c.name; });
  return it == table.end() ? nullptr : &*it;
}

}  // namespace

bool wantsCommandLine(int argc, char** argv, std::span<const ExternalCommand> extra) {
  if (argc < 2) return false;
  const std::string first = argv[1];
  if (first == "--help" || first == "-h" || first == "--version" || first == "help") return true;
  if (findCommand(commandsWith(extra), first) != nullptr) return true;
  // `shaftwatch REFERENCE [CURRENT]` opens the window on two campaign directories, and options
  // (--screenshot, Qt's -platform ...) go to the GUI, which reports unknown ones itself. Any
  // other word is an unknown command: a usage error, not a reason to open a window.
  std::error_code ec;
  if (std::filesystem::exists(first, ec)) return false;
  return first.empty() || first[0] != '-';
}

int run(int argc, char** argv, std::span<const ExternalCommand> extra) {
  const std::vector<Command> table = commandsWith(extra);
  std::vector<std::string> args(argv + std::min(argc, 1), argv + argc);
  if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    printHelp(stdout, table);
    return args.empty() ? 2 : 0;
  }
  if (args[0] == "--version") {
    std::printf("shaftwatch %s\n", SHAFTWATCH_VERSION);
    return 0;
  }
  const Command* command = findCommand(table, args[0]);
  if (command == nullptr) {
    std::fprintf(stderr, "shaftwatch: unknown command '%s' (see shaftwatch --help)\n",
                 args[0].c_str());
    return 2;
  }
  std::vector<std::string> rest(args.begin() + 1, args.end());
  if (std::find(rest.begin(), rest.end(), "--help") != rest.end()) {
    std::printf("usage: shaftwatch %s\n%s\n", command->synopsis, command->summary);
    return 0;
  }
  if (command->run == nullptr) {
    std::fprintf(stderr, "shaftwatch %s: not available in this build; it needs %s.\n",
                 command->name, command->pending);
    return 1;
  }
  const bool quiet = std::find(rest.begin(), rest.end(), "--quiet") != rest.end();
  std::erase(rest, std::string("--quiet"));
  ConsoleProgress progress(quiet);
  try {
    const int status = command->run(rest, progress);
    progress.finish();
    return status;
  } catch (const UsageError& e) {
    progress.finish();
    std::fprintf(stderr, "shaftwatch %s: %s\nusage: shaftwatch %s\n", command->name, e.what(),
                 command->synopsis);
    return 2;
  } catch (const InputError& e) {
    progress.finish();
    std::fprintf(stderr, "shaftwatch %s: error: %s\n", command->name, e.what());
    return 2;
  } catch (const Cancelled&) {
    progress.finish();
    std::fprintf(stderr, "shaftwatch %s: cancelled\n", command->name);
    return 1;
  } catch (const std::exception& e) {
    progress.finish();
    std::fprintf(stderr, "shaftwatch %s: failed: %s\n", command->name, e.what());
    return 1;
  }
}

}  // namespace sw::cli
