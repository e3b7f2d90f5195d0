#pragma once
// Switching the interface language. The library embeds translations/shaftwatch_<lang>.qm under
// :/i18n; Qt's own strings (standard buttons, file dialogs) come from qtbase_<lang>.qm in Qt's
// translations directory (Debian package qt6-translations-l10n).

#include <QString>
#include <QStringList>

class QApplication;
class QCoreApplication;
class QTranslator;

namespace sw::ui {

// Replaces the translators this function installed before. "en" (the language of the source
// strings) and "de" are known; "" means the system's language. Makes the language's locale the
// default (QLocale::setDefault: numbers as "12,35" in German) for every window that did not set
// one of its own. Sends a LanguageChange event to every widget, so widgets that retranslate in
// changeEvent() switch at once, numbers included. Returns
// false when no ShaftWatch translation exists for a language other than English (the interface
// then stays English); a missing Qt translation is only logged.
bool installTranslation(QApplication& app, const QString& language);

// For the command line (`shaftwatch report --language`): ShaftWatch's own translation of
// `language` installed in `app`, nothing else (no Qt strings, no widgets, the default locale
// left alone). Returns the translator, owned by `app`, or nullptr when the language has none
// (English needs none; the caller tells the two apart with availableLanguages()).
QTranslator* installTextTranslation(QCoreApplication& app, const QString& language);

// The language codes that have a translation in the resources, e.g. {"de", "en"}.
QStringList availableLanguages();

// The resource path of a language's translation, e.g. ":/i18n/shaftwatch_de.qm".
QString translationResource(const QString& language);

}  // namespace sw::ui
