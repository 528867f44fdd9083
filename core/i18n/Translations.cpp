#include "i18n/Translations.h"

#include <QCoreApplication>
#include <QLibraryInfo>
#include <QTranslator>

namespace ms {

namespace {

// One pair for the process: apply() replaces their contents, so a switch of language leaves
// no older translator installed in front of the new one.
QTranslator &appTranslator()
{
    static QTranslator translator;
    return translator;
}

QTranslator &qtTranslator()
{
    static QTranslator translator;
    return translator;
}
} // namespace

QLocale Translations::apply(const QString &language)
{
    QCoreApplication::removeTranslator(&appTranslator());
    QCoreApplication::removeTranslator(&qtTranslator());
    QLocale locale = language.isEmpty() ? QLocale::system() : QLocale(language);
    // The English file holds the plural forms only ("1 clip", "2 clips"): it is the fallback
    // for a locale the program has no translation for, as the source strings are English.
    if (!appTranslator().load(locale, QStringLiteral("motionsketch"), QStringLiteral("_"),
                              QStringLiteral(":/i18n"))) {
        (void)appTranslator().load(QStringLiteral("motionsketch_en"), QStringLiteral(":/i18n"));
        if (!language.isEmpty())
            locale = QLocale(QLocale::English);
    }
    QLocale::setDefault(locale);
    QCoreApplication::installTranslator(&appTranslator());
    if (qtTranslator().load(locale, QStringLiteral("qtbase"), QStringLiteral("_"),
                            QLibraryInfo::path(QLibraryInfo::TranslationsPath)))
        QCoreApplication::installTranslator(&qtTranslator());
    return locale;
}

QStringList Translations::available()
{
    return {QStringLiteral("en"), QStringLiteral("ja")};
}

QString Translations::nativeName(const QString &language)
{
    const QLocale locale(language);
    QString name = locale.nativeLanguageName();
    // QLocale names English "American English" after its default territory.
    if (locale.language() == QLocale::English)
        name = QStringLiteral("English");
    return name;
}

} // namespace ms
