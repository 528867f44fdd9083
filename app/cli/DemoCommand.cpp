#include "cli/Cli.h"
#include "demo/DemoLibrary.h"
#include "demo/DemoPerformances.h"

#include <QCoreApplication>
#include <QDir>
#include <QJsonArray>

namespace ms {

int Cli::demoLibrary(const QStringList &args)
{
    if (args.size() != 1)
        return fail(QCoreApplication::translate("Cli", "usage: demo-library DIR"));
    const QString folder = args.front();
    if (Status s = DemoLibrary::write(folder); !s)
        return fail(s.error());
    const int clips = int(DemoPerformances::actions().size() * DemoPerformances::styles().size());
    if (json()) {
        printJson({{u"folder"_qs, QDir(folder).absolutePath()},
                   {u"clips"_qs, clips},
                   {u"actions"_qs, QJsonArray::fromStringList(DemoPerformances::actions())},
                   {u"styles"_qs, QJsonArray::fromStringList(DemoPerformances::styles())}});
    } else {
        out() << QCoreApplication::translate("Cli", "%1 demo clips written to %2")
                     .arg(clips)
                     .arg(QDir::toNativeSeparators(folder))
              << Qt::endl;
    }
    return 0;
}

} // namespace ms
