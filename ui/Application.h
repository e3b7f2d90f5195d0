#pragma once

namespace sw::ui {

// Creates the QApplication and the main window and runs the event loop.
int runApplication(int argc, char** argv);

}  // namespace sw::ui
