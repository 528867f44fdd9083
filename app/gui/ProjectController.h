#pragma once

#include "project/Project.h"
#include "project/ProjectRecovery.h"

#include <QMenu>
#include <QObject>
#include <QPointer>

#include <map>
#include <memory>

class QTimer;

namespace ms {

class CompositionDocks;
class MainWindow;

// The window's project (File ▸ New, Open, Save, Save As): a Project kept in step with the
// window (the storyboard's sketch, the results and the chosen result of every segment, the
// composition's graph, the database), the window title naming it with * while it has unsaved
// changes, an autosave through ProjectRecovery every few seconds, the offer to restore what a
// crashed session left, and the question whether to save on close.
class ProjectController : public QObject
{
    Q_OBJECT
public:
    ProjectController(MainWindow *window, CompositionDocks *docks);
    ~ProjectController() override;

    const Project &project() const { return m_project; }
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
    void syncSketch();
    void syncDatabase();
    void syncResults(int segment, const std::vector<SearchResult> &results);
    void syncChoices();
    void syncGraph();
    void updateTitle();
    // A new project that holds nothing yet: what it starts on (a database, a sample sketch)
    // changes nothing the user would lose.
    bool isBlank() const;
    void updateRecentMenu();

    MainWindow *m_window;
    CompositionDocks *m_docks;
    Project m_project;
    std::unique_ptr<ProjectRecovery> m_recovery;
    QTimer *m_autosave;
    QPointer<QMenu> m_recentMenu;           // rebuilt with the menus on a language change
    std::map<int, ProjectResult> m_pending; // choices of an opened project, until its results
    QString m_baseTitle;                    // the title the window gave itself
    bool m_loading = false;
    bool m_settingTitle = false;
    int m_strokes = 0;
};

} // namespace ms
