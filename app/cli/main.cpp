#include "cli/Cli.h"
#include "i18n/Translations.h"

#include <QCoreApplication>

int main(int argc, char *argv[])
{
    QCoreApplication app(argc, argv);
    QCoreApplication::setOrganizationName(QStringLiteral("MotionSketch"));
    QCoreApplication::setApplicationName(QStringLiteral("MotionSketch"));
    QCoreApplication::setApplicationVersion(QStringLiteral(MOTIONSKETCH_VERSION));
    // Messages in the system's language (LANG, LANGUAGE); the JSON output is not translated.
    ms::Translations::apply(QString());
    ms::Cli cli;
    return cli.run(QCoreApplication::arguments());
}
