// The shaftwatch executable: the command line when called with a subcommand, otherwise the GUI.
#include "core/cli/Cli.h"

#ifdef SHAFTWATCH_WITH_GUI
#include "ui/Application.h"
#endif

int main(int argc, char** argv) {
  if (sw::cli::wantsCommandLine(argc, argv)) return sw::cli::run(argc, argv);
#ifdef SHAFTWATCH_WITH_GUI
  return sw::ui::runApplication(argc, argv);
#else
  return sw::cli::run(argc, argv);
#endif
}
