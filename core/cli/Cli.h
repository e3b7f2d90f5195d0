#pragma once
// The shaftwatch command line (DESIGN.md, "Command line"). Headless: needs no display.

namespace sw::cli {

// True when argv names a subcommand or a global flag (--help, --version), so main() runs the CLI
// rather than opening the main window.
bool wantsCommandLine(int argc, char** argv);

// Runs the command line; returns the exit status: 0 success, 1 failure while running, 2 bad usage
// or bad input.
int run(int argc, char** argv);

}  // namespace sw::cli
