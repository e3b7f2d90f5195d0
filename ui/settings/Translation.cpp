#include "ui/settings/Translation.h"

#include <QApplication>
#include <QCoreApplication>
#include <QDir>
#include <QLibraryInfo>
#include <QLocale>
#include <QPointer>
#include <QTranslator>
#include <QWidget>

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

// True when there was one to remove (removing it sends LanguageChange).
bool removeTranslator(QPointer<QTranslator>& t) {
  if (t.isNull()) return false;
  QApplication::removeTranslator(t);
  delete t.data();
  t.clear();
  return true;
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

QTranslator* installTextTranslation(QCoreApplication& app, const QString& language) {
  auto* t = new QTranslator(&app);
  if (!t->load(translationResource(language))) {
    delete t;
    return nullptr;
  }
  QCoreApplication::installTranslator(t);
  return t;
}

bool installTranslation(QApplication& app, const QString& language) {
  const QLocale locale = language.isEmpty() ? QLocale::system() : QLocale(language);
  const bool english = locale.language() == QLocale::English || locale.language() == QLocale::C;

  auto* ours = new QTranslator(&app);
  // load(QLocale, ...) tries each of the locale's UI languages, "de_DE" then "de".
  const bool loaded =
      ours->load(locale, QStringLiteral("shaftwatch"), QStringLiteral("_"), kResourceDir);
  if (!loaded) {
    delete ours;
    ours = nullptr;
  }

  // Numbers in the interface language's way ("12,35" in German; English ones when that language
  // has no translation, so that a sentence and its numbers agree), set before the LanguageChange
  // events below make the widgets write their texts again. Widgets keep the locale they resolved
  // when they were made; unsetting it makes each window, and with it its children, take the new
  // default (a locale set on purpose stays).
  QLocale::setDefault(loaded || english ? locale : QLocale(QLocale::English));
  for (QWidget* w : QApplication::topLevelWidgets())
    if (!w->testAttribute(Qt::WA_SetLocale)) w->unsetLocale();

  bool language_changed = removeTranslator(ourTranslator());
  language_changed = removeTranslator(qtTranslator()) || language_changed;
  if (ours != nullptr) {
    QApplication::installTranslator(ours);
    ourTranslator() = ours;
    language_changed = true;
  }

  if (!english) {
    auto* qt = new QTranslator(&app);
    const QString dir = QLibraryInfo::path(QLibraryInfo::TranslationsPath);
    if (qt->load(locale, QStringLiteral("qtbase"), QStringLiteral("_"), dir)) {
      QApplication::installTranslator(qt);
      qtTranslator() = qt;
      language_changed = true;
    } else {
      delete qt;
      const QString text = QCoreApplication::translate(
          "sw::ui::Translation",
          "No Qt translation for %1 in %2: standard dialogs stay English (install the package "
          "qt6-translations-l10n).");
      log(LogLevel::Warning, text.arg(locale.name(), dir).toStdString());
    }
  }
  // No translator came or went (English without a translation file), but the locale may have
  // changed: the widgets still have to write their numbers again.
  if (!language_changed) {
    QEvent event(QEvent::LanguageChange);
    QCoreApplication::sendEvent(&app, &event);
  }
  return loaded || english;
}

}  // namespace sw::ui
