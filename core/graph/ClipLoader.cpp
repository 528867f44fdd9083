#include "graph/ClipLoader.h"

#include "io/LibraryPath.h"
#include "io/MotionFile.h"

#include <QCoreApplication>

namespace ms {

ClipCache::ClipCache(const QString &baseFolder) : m_base(baseFolder) {}

QString ClipCache::absolutePath(const QString &path) const
{
    return QDir::cleanPath(m_base.absoluteFilePath(path));
}

Result<Motion> ClipCache::load(const QString &path, int take)
{
    // A clip outside the database is named by its own plain path, never by climbing out.
    if (QDir::isAbsolutePath(path) ? !LibraryPath::isPlain(path) : !LibraryPath::staysInside(path))
        return Result<Motion>::failure(
            QCoreApplication::translate("MotionGraph",
                                        "%1 leaves the database folder by \"..\"; a clip outside "
                                        "it is named by its own absolute path")
                .arg(path));
    const QString file = absolutePath(path);
    auto found = m_files.constFind(file);
    if (found == m_files.constEnd()) {
        Result<std::vector<Motion>> motions = MotionFile::load(file);
        if (!motions)
            return Result<Motion>::failure(motions.error());
        ++m_filesRead;
        found =
            m_files.insert(file, std::make_shared<const std::vector<Motion>>(std::move(*motions)));
    }
    const std::vector<Motion> &takes = **found;
    if (take < 0 || take >= int(takes.size()))
        return Result<Motion>::failure(
            QCoreApplication::translate("MotionGraph", "%1 has no take %2 (it holds %3)")
                .arg(path)
                .arg(take + 1)
                .arg(takes.size()));
    return takes[size_t(take)];
}

ClipLoader ClipCache::loader()
{
    return [this](const QString &path, int take) { return load(path, take); };
}

void ClipCache::forget(const QString &path)
{
    m_files.remove(absolutePath(path));
}

} // namespace ms
