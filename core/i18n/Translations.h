#pragma once

#include <QLocale>
#include <QString>

namespace ms {

// The languages of the user interface: the program's own strings (motionsketch_<lang>.qm,
// compiled from translations/*.ts into the executables under :/i18n) and Qt's (qtbase_<lang>.qm
// from Qt's translations folder, for the standard dialogs and buttons).
class Translations
{
public:
    // Installs the translators for `language`: "en", "ja", or empty for the system's locale.
    // Installing sends QEvent::LanguageChange to every widget, so an open window follows at
    // once. Also makes the language QLocale's default, so numbers and dates match the text.
    // Returns the locale now in use.
    static QLocale apply(const QString &language);
    // The languages the program has, as codes for apply().
    static QStringList available();
    // A language's name in itself ("English", "日本語"): what a menu of languages shows, so that
    // a user who cannot read the current language still finds their own.
    static QString nativeName(const QString &language);
};

} // namespace ms
