#pragma once

#include "Result.h"
#include "project/ProjectFile.h"

#include <QDateTime>
#include <QString>

#include <memory>
#include <vector>

class QLockFile;

namespace ms {

// A recovery file a session left behind when it did not close cleanly.
struct RecoveryEntry
{
    QString file;         // the recovery file
    QString projectPath;  // the project it is a copy of; empty for a project never saved
    QDateTime savedAt;    // when the autosave was made
    qint64 pid = 0;       // of the session that made it
    quint64 revision = 0; // Project::revision() in that session when it was made
    QString problem;      // why it cannot be restored, when it cannot
};

// Autosave and crash recovery (issue 9, part 4). Each open project has one ProjectRecovery,
// which keeps its own recovery file in folder() (AppDataLocation/recovery/ unless told
// otherwise) next to a lock file held for as long as the session lives. A recovery file whose
// lock nobody holds (the session was killed: QLockFile's owner PID is gone and its flock is
// released) is a crashed session's, and the next start offers it.
//
// The app calls autosave() from a QTimer every few seconds and after every few strokes; it
// writes only when the project changed since the last autosave, through QSaveFile, so a kill
// during an autosave leaves the previous one. A clean close (or saving under a name, after
// which the file on disk is the newest state) calls discard(); destroying the object does too.
class ProjectRecovery
{
public:
    // folder: where recovery files live; empty for defaultFolder().
    explicit ProjectRecovery(const QString &folder = {});
    ~ProjectRecovery();
    ProjectRecovery(const ProjectRecovery &) = delete;
    ProjectRecovery &operator=(const ProjectRecovery &) = delete;

    static QString defaultFolder(); // QStandardPaths::AppDataLocation + "/recovery"

    const QString &folder() const { return m_folder; }
    const QString &recoveryFile() const { return m_file; }

    // Whether autosave() would write: the project has unsaved changes the last autosave lacks.
    bool needsAutosave(const Project &project) const;
    // Writes the project to this session's recovery file when it changed since the last
    // autosave; removes the file when the project has no unsaved changes (its own file is then
    // the newest state). Fails with a message when the folder is not writable.
    Status autosave(const Project &project);
    quint64 autosavedRevision() const { return m_autosaved; }
    // Removes this session's recovery file: the project was saved or closed on purpose.
    void discard();

    // Recovery files of sessions that are gone, newest first. Files of running sessions
    // (this one's included) are not listed.
    static std::vector<RecoveryEntry> pendingRecoveries(const QString &folder = {});
    // The project as the last autosave left it: its file path the original project's, marked
    // modified (it is newer than that file); missingDatabase as when opening a project. The
    // entry's file stays until discard(entry).
    static Result<OpenedProject> restore(const RecoveryEntry &entry, ClipLoader loader = {});
    // Removes a crashed session's file once it is restored (and autosaved by this session) or
    // declined.
    static void discard(const RecoveryEntry &entry);

    // The file: {"format": "motionsketch-recovery", "version": 1, "pid", "saved_at",
    // "revision", "project_path", "project": {the project file's object}}.
    static QByteArray toJson(const Project &project, qint64 pid, const QDateTime &savedAt);

private:
    QString m_folder;
    QString m_file;
    std::unique_ptr<QLockFile> m_lock;
    quint64 m_autosaved = 0; // revision in the recovery file
    bool m_written = false;  // whether the file exists
};

} // namespace ms
