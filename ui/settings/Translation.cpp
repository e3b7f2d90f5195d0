#include "ui/settings/Translation.h"

#include <QApplication>
#include <QCoreApplication>
#include <QDir>
#include <QLibraryInfo>
#include <QLocale>
#include <QPointer>
#include <QTranslator>

#include "core/util/Log.h"

namespace sw::ui {
namespace {

const QString kResourceDir = QStringLiteral(":/i18n");

// The translators installed last; parented to the application, which deletes them at exit.
QPointer<QTranslator>& ourTranslator() {
  static QPointer<QTranslator> t;
  return t;
}
QPointer<QTranslator>& qtTranslator() {
  static QPointer<QTranslator> t;
  return t;
}

void removeTranslator(QPointer<QTranslator>& t) {
  if (t.isNull()) return;
  QApplication::removeTranslator(t);
  delete t.data();
  t.clear();
}

}  // namespace

QString translationResource(const QString& language) {
  return QStringLiteral("%1/shaftwatch_%2.qm").arg(kResourceDir, language);
}

QStringList availableLanguages() {
  QStringList out;
  const QStringList files = QDir(kResourceDir).entryList({QStringLiteral("shaftwatch_*.qm")});
  for (const QString& f : files)
    out << f.mid(QStringLiteral("shaftwatch_").size()).chopped(QStringLiteral(".qm").size());
  return out;
}

bool installTranslation(QApplication& app, const QString& language) {
  removeTranslator(ourTranslator());
  removeTranslator(qtTranslator());

  const QLocale locale = language.isEmpty() ? QLocale::system() : QLocale(language);
  const bool english = locale.language() == QLocale::English || locale.language() == QLocale::C;

  auto* ours = new QTranslator(&app);
  // load(QLocale, ...) tries each of the locale's UI languages, "de_DE" then "de".
  const bool loaded =
      ours->load(locale, QStringLiteral("shaftwatch"), QStringLiteral("_"), kResourceDir);
  if (loaded) {
    QApplication::installTranslator(ours);
    ourTranslator() = ours;
  } else {
    delete ours;
  }

  if (!english) {
    auto* qt = new QTranslator(&app);
    const QString dir = QLibraryInfo::path(QLibraryInfo::TranslationsPath);
    if (qt->load(locale, QStringLiteral("qtbase"), QStringLiteral("_"), dir)) {
      QApplication::installTranslator(qt);
      qtTranslator() = qt;
    } else {
      delete qt;
      const QString text = QCoreApplication::translate(
          "sw::ui::Translation",
          "No Qt translation for %1 in %2: standard dialogs stay English (install the package "
          "qt6-translations-l10n).");
      log(LogLevel::Warning, text.arg(locale.name(), dir).toStdString());
    }
  }
  return loaded || english;
}

}  // namespace sw::ui
