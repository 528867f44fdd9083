#include "io/WholeFile.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QSaveFile>

namespace ms {

namespace {

// Why path may not be written, or empty.
QString refusal(const QString &path)
{
    const QString shown = QDir::toNativeSeparators(path);
    // QSaveFile writes through a link to whatever it names (a clip of the library, another
    // user's file): a link is left alone, as are a device, a pipe or a folder of that name.
    const QFileInfo info(path);
    if (info.isSymLink())
        return QCoreApplication::translate("WholeFile",
                                           "%1 is a symbolic link to %2; it is not written through "
                                           "(remove the link, or write to the file it names)")
            .arg(shown, QDir::toNativeSeparators(info.symLinkTarget()));
    if (info.exists() && !info.isFile())
        return QCoreApplication::translate("WholeFile", "%1 is not a regular file; nothing written")
            .arg(shown);
    return {};
}

} // namespace

Status writeWholeFile(const QString &path, QByteArrayView data)
{
    return writeWholeFiles({{path, data.toByteArray()}});
}

Status writeWholeFiles(const std::vector<std::pair<QString, QByteArray>> &files)
{
    for (const auto &[path, data] : files)
        if (const QString why = refusal(path); !why.isEmpty())
            return Status::failure(why);
    std::vector<std::unique_ptr<QSaveFile>> saving;
    for (const auto &[path, data] : files) {
        const QString shown = QDir::toNativeSeparators(path);
        auto &file = saving.emplace_back(std::make_unique<QSaveFile>(path));
        if (!file->open(QIODevice::WriteOnly))
            return Status::failure(QStringLiteral("%1: %2").arg(shown, file->errorString()));
        const qint64 written = file->write(data.constData(), data.size());
        if (written != data.size())
            // Each file not yet committed is dropped with its QSaveFile.
            return Status::failure(
                QCoreApplication::translate("WholeFile",
                                            "%1: only %L2 of %L3 bytes could be written (is the "
                                            "disk full?); nothing was changed there")
                    .arg(shown)
                    .arg(std::max<qint64>(written, 0))
                    .arg(data.size()));
        if (!file->flush())
            return Status::failure(QStringLiteral("%1: %2").arg(shown, file->errorString()));
    }
    for (size_t i = 0; i < saving.size(); ++i)
        if (!saving[i]->commit())
            return Status::failure(QStringLiteral("%1: %2").arg(
                QDir::toNativeSeparators(files[i].first), saving[i]->errorString()));
    return {};
}

} // namespace ms
