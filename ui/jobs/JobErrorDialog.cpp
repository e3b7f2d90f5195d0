#include "ui/jobs/JobErrorDialog.h"

#include <QCoreApplication>
#include <QMessageBox>

#include "ui/jobs/JobRunner.h"

namespace sw::ui {
namespace {

constexpr int kShownChars = 400;  // more goes to the details
constexpr int kShownLines = 8;

}  // namespace

QString wrappableMessage(const QString& message, int max_chars) {
  QString shown = message.trimmed();
  if (shown.size() > max_chars) {
    qsizetype cut = shown.lastIndexOf(QLatin1Char(' '), max_chars);
    if (cut < max_chars / 2) cut = max_chars;
    shown = shown.left(cut) + QChar(0x2026);  // ellipsis
  }
  // A zero-width space lets the label break a long path between its components.
  shown.replace(QLatin1Char('/'), QStringLiteral("/\u200b"));
  return shown;
}

QMessageBox* showJobError(QWidget* parent, const QString& title, const QString& message) {
  auto* box = new QMessageBox(parent);
  box->setAttribute(Qt::WA_DeleteOnClose);
  box->setObjectName(QStringLiteral("jobError"));
  box->setIcon(QMessageBox::Critical);
  box->setWindowTitle(
      QCoreApplication::translate("sw::ui::JobErrorDialog", "%1 failed").arg(title));
  box->setTextFormat(Qt::PlainText);
  box->setText(QCoreApplication::translate("sw::ui::JobErrorDialog", "%1 could not be completed.")
                   .arg(title));
  const QString text =
      message.trimmed().isEmpty()
          ? QCoreApplication::translate("sw::ui::JobErrorDialog", "No reason was given.")
          : message;
  const bool long_text = text.size() > kShownChars || text.count(QLatin1Char('\n')) >= kShownLines;
  box->setInformativeText(wrappableMessage(text, kShownChars));
  if (long_text) box->setDetailedText(text);
  box->setStandardButtons(QMessageBox::Ok);
  // QMessageBox sizes itself to the shortest line; a path-sized minimum keeps the problem on a
  // few readable lines instead of a narrow column.
  box->setStyleSheet(QStringLiteral(
      "QLabel#qt_msgbox_label, QLabel#qt_msgbox_informativelabel { min-width: 460px; }"));
  box->setWindowModality(parent != nullptr ? Qt::WindowModal : Qt::ApplicationModal);
  box->open();
  return box;
}

void showJobErrorsFrom(JobRunner* runner, QWidget* parent) {
  QObject::connect(runner, &JobRunner::failed, parent,
                   [parent](const QString& title, const QString& message) {
                     showJobError(parent, title, message);
                   });
}

}  // namespace sw::ui
