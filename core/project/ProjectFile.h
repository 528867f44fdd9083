#pragma once

#include "Result.h"
#include "project/Project.h"

#include <QByteArray>
#include <QJsonObject>
#include <QString>

namespace ms {

// A project as read: the project, and whether its database folder is where the file says.
struct OpenedProject
{
    Project project;
    // The stored database folder, resolved, when no folder is there (neither relative to the
    // project file nor at its absolute path): the app asks where it went and then calls
    // project.relocateDatabase(). Empty when the folder was found or the project has none.
    QString missingDatabase;
};

// The .msproj file (issue 7, part 6): UTF-8 JSON
//   {"format": "motionsketch-project", "version": 1,
//    "database": {"folder": "../mocap", "absolute_folder": "/home/a/mocap",
//                 "catalog": ..., "absolute_catalog": ...},
//    "ui": {"current_segment": 0, "playhead_frame": 120},
//    "segments": [{"chosen": {result}, "results": [{result}, ...]}, ...],
//    "graph": {motionsketch-graph},
//    "sketch": {motionsketch-sketch}}
// with a result {"path", "take", "rank", "cost", "start_frame", "end_frame", "matches":
// [[query, frame], ...]}. The database folder is stored relative to the project file (so that
// moving both together keeps them joined) and absolute (so that moving the project alone does
// too); "catalog" only when it is not the folder's default. The sketch and the graph are read by
// SketchFile and GraphJson, whose messages name their problems. Reading never crashes and never
// allocates in proportion to what a file merely claims; writing goes through QSaveFile.
class ProjectFile
{
public:
    // A sketch file's worth and the rest (results lists, the graph) with room to spare.
    static constexpr qint64 kMaxBytes = 96 * 1024 * 1024;
    static constexpr int kMaxResults = 1000;    // per segment
    static constexpr int kMaxPathLength = 4096; // characters of a stored path

    // projectPath: where the file is (or is to be), against which relative paths resolve.
    static Result<OpenedProject> read(const QString &path, ClipLoader loader = {});
    static Result<OpenedProject> parse(const QByteArray &json, const QString &projectPath,
                                       const QString &name = {}, ClipLoader loader = {});
    static QByteArray toJson(const Project &project, const QString &projectPath);
    // Writes atomically; the caller then marks the project saved (project.markSaved(path)).
    static Status write(const Project &project, const QString &path);

    // The pieces ProjectRecovery builds its file from: the document's top level with this
    // file's limits applied, and a project from its object.
    static Result<QJsonObject> parseDocument(const QByteArray &json, qint64 maxBytes = kMaxBytes);
    static Result<OpenedProject> fromJson(const QJsonObject &root, const QString &projectPath,
                                          ClipLoader loader = {});
};

} // namespace ms
