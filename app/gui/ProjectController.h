#pragma once

#include "project/Project.h"
#include "project/ProjectRecovery.h"

#include <QMenu>
#include <QObject>
#include <QPointer>

#include <map>
#include <memory>

class QTimer;
class QUndoStack;
class QWidget;

namespace ms {

class CompositionController;
class CompositionDocks;
class DatabaseController;
class MotionDatabase;
class SegmentsModel;
class SketchSearch;
class ProjectDocument;

// What a project is made of in the window: the document's models and the parts that act on
// them.
struct ProjectParts
{
    QWidget *window;           // the title names the project; dialogs open over it; closing asks
    ProjectDocument *document; // what the project is
    QUndoStack *history;       // the document's one history
    SketchSearch *search;      // searches the storyboard; its results are kept per segment
    SegmentsModel *segments;
    CompositionController *composer; // Use This Clip pins results
    CompositionDocks *docks;         // the graph's views, the character, the export
    DatabaseController *databases;
};

// The window's project (File ▸ New, Open, Save, Save As): the ProjectDocument and the search
// results, written as a Project when saved or autosaved and put in place when opened. The window
// title names it with * while it has unsaved changes: while the history is not where it was saved,
// or a change outside the history (the character, the export options, the database) came since. An
// autosave runs through ProjectRecovery every few seconds; a crashed session's is offered at start;
// closing asks whether to save.
class ProjectController : public QObject
{
    Q_OBJECT
public:
    explicit ProjectController(const ProjectParts &parts);
    ~ProjectController() override;

    // The project as it would be saved now (ProjectDocument::toProject).
    Project project() const;
    ProjectRecovery *recovery() const { return m_recovery.get(); }

    // File menu entries, at the menu's end (owned by the menu), Open Recent Project among them.
    void addActions(QMenu *file);
    QMenu *recentMenu() const { return m_recentMenu; }

    // Each asks to save unsaved changes first (Save / Discard / Cancel); false when the user
    // cancels or the file cannot be read or written (the reason is shown).
    bool newProject();
    bool openProject(const QString &path);
    bool save();
    bool saveAs();
    bool saveTo(const QString &path);
    // Whether the project may be closed: saved, discarded or cancelled.
    bool maybeSave();
    // Whether closing would lose anything.
    bool isModified() const;

    // How often the autosave runs (10 s unless told).
    void setAutosaveInterval(int milliseconds);
    int autosaveInterval() const;
    // Autosaves now when there is anything new.
    void autosave();
    // Offers the recovery files of sessions that did not close (at start-up): the newest one
    // restorable is restored or discarded as the user says. Whether one was restored.
    bool offerRecovery();
    bool restore(const RecoveryEntry &entry);

    // The name the title shows: the file's, or Untitled.
    QString displayName() const;
    // The title the window gave itself, which the project's name is put before.
    const QString &baseTitle() const { return m_baseTitle; }

signals:
    void statusMessage(const QString &message);

protected:
    bool eventFilter(QObject *watched, QEvent *event) override;

private:
    void load(OpenedProject opened, bool restored);
    void syncDatabase();
    // Anything in the project changed: a new revision for the autosave, and the title.
    void changed();
    void updateTitle();
    // A new project that holds nothing yet: what it starts on (a database, a sample sketch)
    // changes nothing the user would lose.
    bool isBlank() const;
    // A change the history does not hold (the character, the export options, the database).
    void changedOutsideHistory();
    // The state now is the project file's (saved, opened, new).
    void markSaved(const QString &path);
    const MotionDatabase *database() const;
    void updateRecentMenu();

    ProjectParts m_parts;
    quint64 m_revision = 0; // bumped by every change; names one state for the autosave
    quint64 m_changes = 0, m_savedChanges = 0; // outside the history
    bool m_restored = false;                   // differs from its file until saved
    bool m_hadGraph = false;                   // while the document's graph is replaced
    bool m_touched = false; // changed since it was new or opened (even if undone since)
    std::unique_ptr<ProjectRecovery> m_recovery;
    QTimer *m_autosave;
    QPointer<QMenu> m_recentMenu; // rebuilt with the menus on a language change
    QString m_baseTitle;          // the title the window gave itself
    bool m_loading = false;
    bool m_settingTitle = false;
    int m_strokes = 0;
};

} // namespace ms
