#pragma once

#include "Result.h"
#include "motion/Motion.h"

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
// Its loaders share its files and may be called from any thread (the window evaluates its
// graph on a worker while Generate reads clips on the GUI thread); a loader outlives the
// cache it came from.
class ClipCache
{
public:
    explicit ClipCache(const QString &baseFolder = {});

    Result<Motion> load(const QString &path, int take);
    ClipLoader loader();
    // Forgets a file (it changed on disk), or everything.
    void forget(const QString &path);
    void clear();
    int filesRead() const;
    QString absolutePath(const QString &path) const;

private:
    struct Files;
    std::shared_ptr<Files> m_files;
};

} // namespace ms
