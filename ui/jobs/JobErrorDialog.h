#pragma once
// How a failed job is told to the user: a message box that says what failed, and the problem
// as core reported it (an InputError reads "FILE: LOCATION: PROBLEM", so the file is named).

#include <QString>

class QMessageBox;
class QWidget;

namespace sw::ui {

// Shows the box window-modal and returns at once; the box deletes itself when closed. Long
// paths wrap at their slashes; a long message is cut in the box and shown whole under "Show
// Details...", where it can be copied.
QMessageBox* showJobError(QWidget* parent, const QString& title, const QString& message);

class JobRunner;

// Shows a box for every job of `runner` that fails, as long as `parent` exists.
void showJobErrorsFrom(JobRunner* runner, QWidget* parent);

// The text shown in the box: `message` with a break opportunity after each '/' and cut after
// `max_chars` characters (at a word boundary when there is one).
QString wrappableMessage(const QString& message, int max_chars);

}  // namespace sw::ui
