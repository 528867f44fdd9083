#pragma once

#include <QString>

#include <optional>

namespace ms {

// A read-only library (a studio share) whose keeper indexed it where it was writable for them
// carries that catalog in its .motionsketch folder. A user's cache catalog starts as a copy of
// it, and an index run made with the keeper's settings takes each later finished one, so that
// nobody indexes the whole share again and an index run reads only what changed since.
class ShippedCatalog
{
public:
    // Where the keeper's index run leaves it: the folder's own catalog.
    static QString path(const QString &folder);
    // Brings the cache catalog of a read-only folder up to the shipped one, and gives the
    // folder's catalog path (MotionDatabase::catalogPathFor). Called where an index run or
    // the opening of a library decides to (MotionDatabase::open does not). Without
    // parameters (opening a database) only a missing or empty cache is filled; with them (an
    // index run's settings, MotionIndexer's parametersKey) a newer shipped catalog made with
    // the same settings replaces the cache too: one made with others would be thrown away by
    // that run, and the cache with it. Left alone: a writable folder (its catalog is the
    // shipped one), a shipped catalog being written, and a cache some run has open or is
    // taking. One found unfinished, damaged or made with other settings is not copied again
    // for them until the keeper's next run.
    static QString refreshCache(const QString &folder,
                                const std::optional<QString> &parameters = {});
};

} // namespace ms
