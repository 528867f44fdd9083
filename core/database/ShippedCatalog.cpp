#include "database/ShippedCatalog.h"

#include "database/Catalog.h"
#include "database/MotionDatabase.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QLockFile>
#include <QSaveFile>
#include <QScopeGuard>
#include <QTemporaryFile>

#include <filesystem>

namespace ms {

namespace {

// Which shipped catalog a cache last looked at: its size and time, both from the share's
// clock (never compared with the user's), kept beside the cache so that the check opens no
// catalog.
QString stampOf(const QFileInfo &file)
{
    return QString::number(file.size()) + u'@' +
           QString::number(file.lastModified().toMSecsSinceEpoch());
}

QString stampFile(const QString &cached)
{
    return cached + u".shipped"_qs;
}

QString readStamp(const QString &cached)
{
    QFile f(stampFile(cached));
    return f.open(QIODevice::ReadOnly) ? QString::fromUtf8(f.read(256)) : QString();
}

void writeStamp(const QString &cached, const QString &stamp)
{
    QSaveFile f(stampFile(cached));
    if (f.open(QIODevice::WriteOnly) && f.write(stamp.toUtf8()) >= 0)
        f.commit();
}

// SQLite keeps these beside a catalog while a connection has it open in WAL mode, and leaves
// them after a run that was killed: the file alone is then not the whole catalog, and a
// journal left without its catalog would be replayed into the next one.
bool inUse(const QString &catalog)
{
    for (const QString &suffix : {u"-wal"_qs, u"-shm"_qs, u"-journal"_qs})
        if (QFileInfo::exists(catalog + suffix))
            return true;
    return false;
}

bool copyInto(const QString &from, QFile &to)
{
    QFile source(from);
    if (!source.open(QIODevice::ReadOnly))
        return false;
    while (!source.atEnd()) {
        const QByteArray chunk = source.read(1 << 20);
        if (chunk.isEmpty() || to.write(chunk) != chunk.size())
            return false;
    }
    return to.flush();
}

// A copy of the shipped catalog beside the cache, its name, or empty. The file is closed on
// return: Windows renames no file that is open.
QString copyOf(const QString &shipped, const QString &cached)
{
    QTemporaryFile copy(cached + u".XXXXXX"_qs);
    copy.setAutoRemove(false);
    if (!copy.open())
        return {};
    if (!copyInto(shipped, copy)) {
        copy.remove();
        return {};
    }
    return copy.fileName();
}

} // namespace

QString ShippedCatalog::path(const QString &folder)
{
    return QFileInfo(folder).absoluteFilePath() + u"/.motionsketch/catalog.sqlite"_qs;
}

QString ShippedCatalog::refreshCache(const QString &folder,
                                     const std::optional<QString> &parameters)
{
    const QString shipped = path(folder);
    const QString cached = MotionDatabase::catalogPathFor(folder);
    const QFileInfo before(shipped);
    if (cached == shipped || !before.isFile() || before.size() == 0 || inUse(shipped))
        return cached;
    const QString stamp = stampOf(before);
    if (!MotionDatabase::ensureCatalogFolder(cached))
        return cached;
    // One taker at a time (the window's thread and an index run's, or two processes); what the
    // cache holds is read under the lock.
    QLockFile lock(cached + u".lock"_qs);
    if (!lock.tryLock(0) || inUse(cached))
        return cached;
    const bool haveCache = QFileInfo(cached).size() > 0;
    const QString seen = readStamp(cached);
    // One found unfit for these settings is not copied again until the keeper's next run.
    const QString declined = u"declined "_qs + stamp + u' ' + parameters.value_or(QString());
    if (seen == declined || (haveCache && (!parameters || seen == stamp)))
        return cached;
    const QString copy = copyOf(shipped, cached);
    if (copy.isEmpty())
        return cached;
    auto removeCopy = qScopeGuard([&] { QFile::remove(copy); });
    // The keeper may have started a run while it was copied.
    if (stampOf(QFileInfo(shipped)) != stamp || inUse(shipped))
        return cached;
    {
        // Unfinished (a cancelled run), of another version or damaged; or made with other
        // settings than the index run's, which would throw it away.
        Catalog taken;
        if (!taken.open(copy) || taken.meta(u"complete"_qs) != u"1" ||
            (parameters && taken.meta(u"parameters"_qs) != *parameters)) {
            writeStamp(cached, declined);
            return cached;
        }
    }
    if (inUse(cached))
        return cached;
    // Over the old cache in one step.
    std::error_code failed;
    std::filesystem::rename(std::filesystem::path(copy.toStdU16String()),
                            std::filesystem::path(cached.toStdU16String()), failed);
    if (failed)
        return cached;
    removeCopy.dismiss();
    writeStamp(cached, stamp);
    return cached;
}

} // namespace ms
