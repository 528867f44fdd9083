#include "cli/Cli.h"

#include <QCoreApplication>

int main(int argc, char *argv[])
{
    QCoreApplication app(argc, argv);
    QCoreApplication::setOrganizationName(QStringLiteral("MotionSketch"));
    QCoreApplication::setApplicationName(QStringLiteral("MotionSketch"));
    QCoreApplication::setApplicationVersion(QStringLiteral(MOTIONSKETCH_VERSION));
    ms::Cli cli;
    return cli.run(QCoreApplication::arguments());
}
