#include "graph/ClipLoader.h"

#include "io/LibraryPath.h"
#include "io/MotionFile.h"

#include <QCoreApplication>
#include <QDir>
#include <QHash>
#include <QMutex>

namespace ms {

struct ClipCache::Files
{
    QDir base;
    QMutex mutex; // guards what follows
    QHash<QString, std::shared_ptr<const std::vector<Motion>>> read;
    int count = 0;

    QString absolutePath(const QString &path) const
    {
        return QDir::cleanPath(base.absoluteFilePath(path));
    }
    Result<Motion> load(const QString &path, int take);
};

ClipCache::ClipCache(const QString &baseFolder) : m_files(std::make_shared<Files>())
{
    m_files->base = QDir(baseFolder);
}

QString ClipCache::absolutePath(const QString &path) const
{
    return m_files->absolutePath(path);
}

Result<Motion> ClipCache::load(const QString &path, int take)
{
    return m_files->load(path, take);
}

Result<Motion> ClipCache::Files::load(const QString &path, int take)
{
    // A clip outside the database is named by its own plain path, never by climbing out.
    if (QDir::isAbsolutePath(path) ? !LibraryPath::isPlain(path) : !LibraryPath::staysInside(path))
        return Result<Motion>::failure(
            QCoreApplication::translate("MotionGraph",
                                        "%1 leaves the database folder by \"..\"; a clip outside "
                                        "it is named by its own absolute path")
                .arg(path));
    const QString file = absolutePath(path);
    std::shared_ptr<const std::vector<Motion>> takes;
    {
        const QMutexLocker lock(&mutex);
        takes = read.value(file);
    }
    if (!takes) {
        // Read without the lock: another thread's clip need not wait for this file. Two
        // threads reading the same file at once both read it; the second keeps its own.
        Result<std::vector<Motion>> motions = MotionFile::load(file);
        if (!motions)
            return Result<Motion>::failure(motions.error());
        takes = std::make_shared<const std::vector<Motion>>(std::move(*motions));
        const QMutexLocker lock(&mutex);
        ++count;
        read.insert(file, takes);
    }
    if (take < 0 || take >= int(takes->size()))
        return Result<Motion>::failure(
            QCoreApplication::translate("MotionGraph", "%1 has no take %2 (it holds %3)")
                .arg(path)
                .arg(take + 1)
                .arg(takes->size()));
    return (*takes)[size_t(take)];
}

ClipLoader ClipCache::loader()
{
    return [files = m_files](const QString &path, int take) { return files->load(path, take); };
}

void ClipCache::forget(const QString &path)
{
    const QMutexLocker lock(&m_files->mutex);
    m_files->read.remove(absolutePath(path));
}

void ClipCache::clear()
{
    const QMutexLocker lock(&m_files->mutex);
    m_files->read.clear();
}

int ClipCache::filesRead() const
{
    const QMutexLocker lock(&m_files->mutex);
    return m_files->count;
}

} // namespace ms
