#pragma once

#include "Result.h"
#include "motion/Motion.h"

#include <QDir>
#include <QHash>
#include <QString>

#include <functional>
#include <memory>
#include <vector>

namespace ms {

// How a Clip node gets its motion: path and take (from 0) to the motion or why not. Tests
// hand the graph motions they made; the app reads files through a ClipCache.
using ClipLoader = std::function<Result<Motion>(const QString &path, int take)>;

// Reads clips with MotionFile, relative paths against a base folder (the database's, where
// database motions live), and keeps every file it read so that re-evaluating a graph, or many
// Clip nodes cutting the same file, read it once. Failures are not kept: the file may be fixed.
class ClipCache
{
public:
    explicit ClipCache(const QString &baseFolder = {});

    Result<Motion> load(const QString &path, int take);
    // A loader for MotionGraph that reads through this cache, which must outlive it.
    ClipLoader loader();
    // Forgets a file (it changed on disk), or everything.
    void forget(const QString &path);
    void clear() { m_files.clear(); }
    int filesRead() const { return m_filesRead; }
    QString absolutePath(const QString &path) const;

private:
    QDir m_base;
    QHash<QString, std::shared_ptr<const std::vector<Motion>>> m_files;
    int m_filesRead = 0;
};

} // namespace ms
