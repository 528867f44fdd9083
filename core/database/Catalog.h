#pragma once

#include "Result.h"
#include "analysis/MotionAnalysis.h"

#include <QHash>
#include <QJsonObject>
#include <QSet>
#include <QSqlDatabase>
#include <QString>

#include <vector>

namespace ms {

// The SQLite file that remembers what was indexed: one row per motion file (path relative to
// the database folder, size, mtime, content hash, error) and one per motion in it (keyframes
// and raw features as blobs). Every write is a transaction, so a killed indexer leaves the
// file as of its last batch. A file that is not a catalog of this version is never trusted:
// open() reports it and the caller rebuilds.
class Catalog
{
public:
    struct FileRecord
    {
        qint64 size = 0;
        qint64 mtime = 0;
        QString hash;
        QString error;
    };
    struct MotionRecord
    {
        QString path; // of its file, relative to the database folder
        int take = 0;
        QString label;
        MotionSummary summary;
    };

    Catalog();
    ~Catalog();
    Catalog(const Catalog &) = delete;
    Catalog &operator=(const Catalog &) = delete;

    // 2: keyframe poses stored beside the features. 3: and the body's heading at each keyframe.
    // 4: and the paths of the joints a trail is drawn from (JointPaths).
    static constexpr int kVersion = 4;

    // Opens (creating if absent) the catalog at path. Fails for a file that exists but is not
    // a sound catalog of this version; recreate() then replaces it. A file that is not one
    // MotionSketch wrote (isOwn) is not touched: SQLite would change even another program's
    // database when the catalog's journal mode is set.
    Status open(const QString &path);
    // Whether path is missing, empty, or a SQLite file that MotionSketch wrote (its format
    // mark is in it or its journal), damaged or not: the only files recreate() may replace.
    static bool isOwn(const QString &path);
    // After open() failed on a catalog of an older version: its meta() can still be read (how
    // it was indexed, so that the rebuild keeps the user's labels).
    bool isOlderVersion() const { return m_storedVersion > 0 && m_storedVersion < kVersion; }
    Status recreate(const QString &path);
    void close();
    bool isOpen() const;

    QString meta(const QString &key) const;
    Status setMeta(const QString &key, const QString &value);

    QHash<QString, FileRecord> files() const;
    // Replaces what is stored for a file (its row and its motions), in the current transaction.
    Status storeFile(const QString &path, const FileRecord &file,
                     const std::vector<MotionRecord> &motions);
    Status removeFile(const QString &path);
    // A file whose content did not change though its time stamp did.
    Status touchFile(const QString &path, qint64 size, qint64 mtime);
    // The label of every motion of a file (a new label pattern), in the current transaction.
    Status setLabel(const QString &path, const QString &label);
    Status clearAll();

    // The rows that can be believed; the files of the others (damaged, tampered) go into
    // unsound, for the indexer to read again.
    std::vector<MotionRecord> motions(QSet<QString> *unsound = nullptr) const;

    bool begin();
    Status commit();

private:
    QString m_connection;
    int m_storedVersion = 0; // what the file opened last said it was, 0 when new or unreadable
};

} // namespace ms
