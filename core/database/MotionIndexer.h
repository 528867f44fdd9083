#pragma once

#include "Result.h"
#include "analysis/KeyframeExtractor.h"

#include <QJsonObject>
#include <QString>
#include <QStringList>

#include <atomic>
#include <functional>
#include <optional>
#include <vector>

namespace ms {

struct IndexOptions
{
    QString catalogPath;  // empty: MotionDatabase::catalogPathFor(folder)
    QString labelPattern; // see LabelRule
    KeyframeParameters keyframes;
    int threads = 0; // 0: every core
};

struct IndexProgress
{
    int done = 0;
    int total = 0;
    QString current; // relative path of the file just finished
};

struct IndexSummary
{
    QString catalogPath;
    int files = 0;     // motion files in the folder
    int read = 0;      // files read this run (new or changed)
    int unchanged = 0; // files skipped because size and mtime match the catalog
    int removed = 0;   // catalog entries of files that are gone
    int motions = 0;   // in the catalog after the run
    int keyframes = 0;
    double megabytes = 0; // of the files read
    double seconds = 0;
    bool canceled = false;
    std::vector<std::pair<QString, QString>> failures; // relative path, reason

    double keyframesPerMotion() const { return motions ? double(keyframes) / motions : 0.0; }
    QJsonObject toJson() const;
};

// Builds or updates the catalog of a folder of motion files: only new or changed files are
// read (size and mtime first, then the content hash), files that are gone leave the catalog,
// files are read and analysed in parallel and stored in batches, each batch a transaction.
// progress is called on the calling thread after each batch; cancel is polled between batches
// (what is stored stays stored).
class MotionIndexer
{
public:
    using ProgressCallback = std::function<void(const IndexProgress &)>;
    static Result<IndexSummary> index(const QString &folder, const IndexOptions &options,
                                      const ProgressCallback &progress = {},
                                      const std::atomic<bool> *cancel = nullptr);

    // The label pattern the catalog at catalogPath was indexed with (empty: sidecars only);
    // nullopt when no sound catalog is there.
    static std::optional<QString> indexedLabelPattern(const QString &catalogPath);
    // Labels every indexed motion of folder again by options.labelPattern (or its sidecar)
    // without reading a motion file: what a new label pattern asks. Returns how many motions
    // have a label. Fails when there is no catalog or it was indexed with other keyframe
    // parameters; index() then does the whole job.
    static Result<int> relabel(const QString &folder, const IndexOptions &options);

    // Every importable motion file below folder (relative paths, sorted), leaving out the
    // catalog's own folder.
    static QStringList motionFiles(const QString &folder);
    // Motion files below folder whose paths are not valid UTF-8: Qt's listing leaves them out
    // and cannot open them by name. Shown with U+FFFD for the bytes that do not decode.
    static QStringList undecodableMotionFiles(const QString &folder);
};

} // namespace ms
