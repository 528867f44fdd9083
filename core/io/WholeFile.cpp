#include "io/WholeFile.h"

#include <QCoreApplication>
#include <QDir>
#include <QSaveFile>

namespace ms {

Status writeWholeFile(const QString &path, QByteArrayView data)
{
    const QString shown = QDir::toNativeSeparators(path);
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
