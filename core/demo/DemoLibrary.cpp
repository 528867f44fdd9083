#include "demo/DemoLibrary.h"

#include "demo/DemoPerformances.h"
#include "io/BvhWriter.h"

#include <QCoreApplication>
#include <QDir>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSaveFile>
#include <QStandardPaths>

namespace ms {

QString DemoLibrary::fileName(const QString &action, const QString &style)
{
    return action + u'_' + style + u".bvh"_qs;
}

Status DemoLibrary::write(const QString &folder)
{
    if (!QDir().mkpath(folder))
        return Status::failure(
            QCoreApplication::translate("DemoLibrary", "cannot create the folder %1")
                .arg(QDir::toNativeSeparators(folder)));
    for (const DemoClip &clip : DemoPerformances::all()) {
        const QString path = QDir(folder).filePath(fileName(clip.action, clip.style));
        if (Status s = BvhWriter::writeFile(clip.motion, path); !s)
            return s;
        // The label beside the clip (LabelRule's sidecar), so no naming rule is needed.
        QSaveFile sidecar(path.left(path.size() - 4) + u".json"_qs);
        const QJsonObject label{{u"label"_qs, clip.action}, {u"style"_qs, clip.style}};
        if (!sidecar.open(QIODevice::WriteOnly) ||
            sidecar.write(QJsonDocument(label).toJson()) < 0 || !sidecar.commit())
            return Status::failure(QCoreApplication::translate("DemoLibrary", "cannot write %1")
                                       .arg(QDir::toNativeSeparators(sidecar.fileName())));
    }
    return {};
}

bool DemoLibrary::isComplete(const QString &folder)
{
    const QDir dir(folder);
    for (const QString &action : DemoPerformances::actions())
        for (const QString &style : DemoPerformances::styles())
            if (!dir.exists(fileName(action, style)))
                return false;
    return true;
}

QString DemoLibrary::find(QString *error)
{
    const QString app = QCoreApplication::applicationDirPath();
    // Installed: <prefix>/bin/motionsketch and <prefix>/share/motionsketch/demo-library; in
    // the build tree: build/app/motionsketch and build/demo-library.
    for (const QString &candidate :
         {app + u"/../share/motionsketch/demo-library"_qs, app + u"/../demo-library"_qs})
        if (isComplete(candidate))
            return QDir(candidate).canonicalPath();
    const QString made =
        QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + u"/demo-library"_qs;
    if (isComplete(made))
        return made;
    if (Status s = write(made); !s) {
        if (error)
            *error = s.error();
        return {};
    }
    return made;
}

} // namespace ms
