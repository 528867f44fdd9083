#include "io/WholeFile.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QSaveFile>

namespace ms {

Status writeWholeFile(const QString &path, QByteArrayView data)
{
    const QString shown = QDir::toNativeSeparators(path);
    // QSaveFile writes through a link to whatever it names (a clip of the library, another
    // user's file): a link is left alone, as are a device, a pipe or a folder of that name.
    const QFileInfo info(path);
    if (info.isSymLink())
        return Status::failure(
            QCoreApplication::translate("WholeFile",
                                        "%1 is a symbolic link to %2; it is not written through "
                                        "(remove the link, or write to the file it names)")
                .arg(shown, QDir::toNativeSeparators(info.symLinkTarget())));
    if (info.exists() && !info.isFile())
        return Status::failure(
            QCoreApplication::translate("WholeFile", "%1 is not a regular file; nothing written")
                .arg(shown));
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly))
        return Status::failure(QStringLiteral("%1: %2").arg(shown, file.errorString()));
    const qint64 written = file.write(data.data(), data.size());
    if (written != data.size()) {
        file.cancelWriting();
        return Status::failure(
            QCoreApplication::translate("WholeFile",
                                        "%1: only %L2 of %L3 bytes could be written (is the disk "
                                        "full?); nothing was changed there")
                .arg(shown)
                .arg(std::max<qint64>(written, 0))
                .arg(data.size()));
    }
    if (!file.commit())
        return Status::failure(QStringLiteral("%1: %2").arg(shown, file.errorString()));
    return {};
}

} // namespace ms
