#include "io/GlbContainer.h"

#include <QCoreApplication>
#include <QFile>
#include <QFileInfo>
#include <QtEndian>

namespace ms {

namespace {

struct Tr
{
    Q_DECLARE_TR_FUNCTIONS(GlbContainer)
};

quint32 word(const QByteArray &bytes, qsizetype at)
{
    return qFromLittleEndian<quint32>(bytes.constData() + at);
}

} // namespace

Status checkGlbContainer(const QString &path)
{
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        return {}; // the importer says why it cannot be read
    const QString name = QFileInfo(path).fileName();
    const qint64 size = file.size();
    const QByteArray header = file.read(12);
    if (header.size() < 4 || !header.startsWith("glTF"))
        return {};
    if (header.size() < 12)
        return Status::failure(Tr::tr("%1: the glTF binary header is cut short").arg(name));
    const quint32 version = word(header, 4), length = word(header, 8);
    if (version != 1 && version != 2)
        return Status::failure(
            Tr::tr("%1: glTF binary version %2 is not one of 1 and 2").arg(name).arg(version));
    if (length < 12 || length > size)
        return Status::failure(Tr::tr("%1: the glTF binary claims %L2 bytes but the file has %L3")
                                   .arg(name)
                                   .arg(length)
                                   .arg(size));
    // Version 1: one content block (its length, then its format); version 2: chunks, each a
    // length and a type before its data.
    qint64 at = 12;
    do {
        file.seek(at);
        const QByteArray chunk = file.read(8);
        if (chunk.size() < 8 || at + 8 > length)
            return Status::failure(Tr::tr("%1: a glTF binary chunk header is cut short").arg(name));
        const qint64 chunkLength = word(chunk, 0);
        if (chunkLength > length - at - 8)
            return Status::failure(
                Tr::tr("%1: a glTF binary chunk claims %L2 bytes but only %L3 follow it")
                    .arg(name)
                    .arg(chunkLength)
                    .arg(length - at - 8));
        at += 8 + chunkLength;
    } while (version == 2 && at < length);
    return {};
}

} // namespace ms
