#pragma once

#include "Result.h"
#include "io/ExportOptions.h"
#include "motion/Motion.h"

#include <QString>
#include <QStringList>

#include <vector>

namespace ms {

// The one entry point for reading and writing motion files; picks the reader or writer from
// the file name's extension.
class MotionFile
{
public:
    // Lower-case extensions without the dot.
    static QStringList importSuffixes();
    static QStringList exportSuffixes();
    static bool canImport(const QString &path);

    // Every motion in the file (FBX and glTF may hold several takes).
    static Result<std::vector<Motion>> load(const QString &path);
    // The same for a file whose bytes the caller has already read (the indexer hashes them):
    // formats we parse ourselves use them instead of reading the file again.
    static Result<std::vector<Motion>> load(const QString &path, const QByteArray &contents);
    // The first motion of the file, for the common one-take case.
    static Result<Motion> loadFirst(const QString &path);
    // Written as the options say (ExportOptions, preparedForExport); by default as the motion
    // is, in its own unit, but glTF always in metres and FBX declaring the motion's unit.
    // written, when given, receives the motion as the file holds it (resampled, cut, in the
    // file's unit), so callers can say what they wrote without reading it back.
    static Status save(const Motion &motion, const QString &path, const ExportOptions &options = {},
                       Motion *written = nullptr);
};

} // namespace ms
