#include "gui/ProjectController.h"

#include "database/MotionDatabase.h"
#include "graph/AutoComposer.h"
#include "gui/CompositionController.h"
#include "gui/CompositionDocks.h"
#include "gui/DatabaseController.h"
#include "gui/RecentProjects.h"
#include "gui/SketchSearch.h"
#include "models/SegmentsModel.h"
#include "project/ProjectMotion.h"
#include "project/Storyboard.h"

#include <QAction>
#include <QCloseEvent>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QItemSelectionModel>
#include <QMenu>
#include <QMessageBox>
#include <QPushButton>
#include <QTimer>
#include <QUndoStack>

namespace ms {

namespace {

QString cleanFolder(const QString &folder)
{
    return folder.isEmpty() ? QString() : QDir::cleanPath(QFileInfo(folder).absoluteFilePath());
}

bool sameClip(const ProjectResult &a, const ProjectResult &b)
{
    return a.path == b.path && a.take == b.take && a.startFrame == b.startFrame &&
           a.endFrame == b.endFrame;
}

} // namespace

ProjectController::ProjectController(const ProjectParts &parts)
    : QObject(parts.window), m_parts(parts), m_window(parts.window), m_docks(parts.docks),
      m_recovery(std::make_unique<ProjectRecovery>()), m_autosave(new QTimer(this))
{
    m_autosave->setInterval(10'000);
    connect(m_autosave, &QTimer::timeout, this, &ProjectController::autosave);
    m_autosave->start();

    Storyboard *storyboard = parts.storyboard;
    connect(storyboard, &Storyboard::changed, this, [this] {
        if (m_loading)
            return;
        m_project.setSketch(m_parts.storyboard->sketch());
        m_touched = true;
        updateTitle();
        if (++m_strokes % 5 == 0)
            autosave();
    });
    // A sketch opened into a new project that holds nothing yet (the sample a first start
    // shows, a sketch file) is where it starts: nothing of the user's would be lost on close.
    connect(storyboard, &Storyboard::wasReset, this, [this] {
        if (m_loading)
            return;
        const bool blank = isBlank();
        m_project.setSketch(m_parts.storyboard->sketch());
        if (!blank)
            changedOutsideHistory();
        updateTitle();
    });
    connect(parts.history, &QUndoStack::cleanChanged, this, &ProjectController::updateTitle);
    connect(parts.search, &SketchSearch::resultsReady, this, &ProjectController::syncResults);
    connect(parts.resultSelection, &QItemSelectionModel::currentChanged, this,
            &ProjectController::syncChoices);
    connect(parts.docks, &CompositionDocks::graphChanged, this, [this] {
        syncGraph();
        syncChoices(); // an undo or redo of a composition brings its pins with it
    });
    // A deliberate choice, kept when it is made: the composition that would record it may
    // not come before the window is closed or the session dies.
    connect(parts.composer, &CompositionController::pinned, this, [this](int, bool composed) {
        if (!composed)
            changedOutsideHistory(); // kept for the next Generate, without an undo step
        syncChoices();
        autosave();
    });
    connect(parts.docks, &CompositionDocks::characterChanged, this,
            [this](const std::shared_ptr<const Character> &character) {
                if (m_loading)
                    return;
                m_project.setCharacter(ProjectCharacter::of(character.get()));
                changedOutsideHistory();
            });
    connect(parts.docks, &CompositionDocks::exported, this, [this](const ExportOptions &options) {
        if (m_project.exportOptions() == options)
            return;
        m_project.setExportOptions(options);
        changedOutsideHistory();
    });
    connect(parts.docks, &CompositionDocks::compositionShown, this, [this] {
        if (m_loading || !m_docks->composition() || !database())
            return;
        syncDatabase();
        m_project.applyComposition(*database(), *m_docks->composition());
        // The character chosen now, whatever an undone composition was made on.
        if (const std::shared_ptr<const Character> &chosen = m_docks->character())
            m_project.setCharacter(ProjectCharacter::of(chosen.get()));
        updateTitle();
    });
    // The storyboard's empty sketch is where a new project starts, unchanged.
    m_project.setSketch(storyboard->sketch());
    markSaved(QString());
    m_baseTitle = m_window->windowTitle();
    m_window->installEventFilter(this);
    updateTitle();
}

ProjectController::~ProjectController() = default;

void ProjectController::addActions(QMenu *file)
{
    file->addAction(tr("&New Project"), QKeySequence::New, this, &ProjectController::newProject);
    file->addAction(tr("&Open Project…"), QKeySequence(tr("Ctrl+Alt+O")), this, [this] {
        if (!maybeSave())
            return;
        const QString path = QFileDialog::getOpenFileName(
            m_window, tr("Open Project"), QFileInfo(m_project.filePath()).absolutePath(),
            tr("MotionSketch projects (*.msproj);;All files (*)"));
        if (!path.isEmpty())
            openProject(path);
    });
    m_recentMenu = file->addMenu(tr("Open &Recent Project"));
    connect(m_recentMenu, &QMenu::aboutToShow, this, &ProjectController::updateRecentMenu);
    updateRecentMenu();
    file->addAction(tr("Save &Project"), QKeySequence::Save, this, &ProjectController::save);
    file->addAction(tr("Save Project As…"), QKeySequence(tr("Ctrl+Alt+S")), this,
                    &ProjectController::saveAs);
}

// Projects that are gone stay listed, greyed, until removed (a drive can come back).
void ProjectController::updateRecentMenu()
{
    if (!m_recentMenu)
        return;
    fillRecentMenu(
        m_recentMenu, RecentProjects::paths(),
        {tr("%1 (missing)"), tr("This project file cannot be found"), tr("Project missing"),
         tr("%1 is no longer there; it is removed from the recent projects."),
         tr("Remove Missing Projects"), tr("Clear Menu")},
        [this](const QString &path) {
            if (maybeSave())
                openProject(path);
        },
        m_window);
}

bool ProjectController::isBlank() const
{
    return !m_touched && !m_restored && m_project.filePath().isEmpty();
}

bool ProjectController::isModified() const
{
    return m_restored || !m_parts.history->isClean() || m_changes != m_savedChanges;
}

void ProjectController::changedOutsideHistory()
{
    ++m_changes;
    m_touched = true;
    updateTitle();
}

void ProjectController::markSaved(const QString &path)
{
    m_parts.history->setClean();
    m_savedChanges = m_changes;
    m_restored = false;
    m_project.markSaved(path);
}

const MotionDatabase *ProjectController::database() const
{
    return m_parts.databases->database().get();
}

QString ProjectController::displayName() const
{
    return m_project.filePath().isEmpty() ? tr("Untitled")
                                          : QFileInfo(m_project.filePath()).completeBaseName();
}

void ProjectController::updateTitle()
{
    // The project's own mark follows (what the autosave asks): an edit undone back to the
    // saved state leaves nothing to save or restore.
    if (!isModified())
        m_project.markSaved(m_project.filePath());
    else if (!m_project.isModified())
        m_project.markModified();
    m_settingTitle = true;
    m_window->setWindowTitle(tr("%1[*] — %2").arg(displayName(), m_baseTitle));
    m_window->setWindowModified(isModified());
    m_settingTitle = false;
}

bool ProjectController::eventFilter(QObject *watched, QEvent *event)
{
    if (watched == m_window) {
        if (event->type() == QEvent::WindowTitleChange && !m_settingTitle) {
            m_baseTitle = m_window->windowTitle();
            updateTitle();
        } else if (event->type() == QEvent::Close) {
            if (!maybeSave()) {
                event->ignore();
                return true;
            }
            m_recovery->discard();
        }
    }
    return QObject::eventFilter(watched, event);
}

void ProjectController::syncDatabase()
{
    const MotionDatabase *database = this->database();
    if (!database || cleanFolder(database->folder()) == cleanFolder(m_project.databaseFolder()))
        return;
    // A new project that holds nothing yet is not changed by the database it starts on.
    const bool blank = isBlank();
    m_project.setDatabase(database->folder());
    if (!blank)
        changedOutsideHistory();
    updateTitle();
}

void ProjectController::syncResults(int segment, const std::vector<SearchResult> &results)
{
    const MotionDatabase *database = this->database();
    if (m_loading || !database || segment < 0)
        return;
    syncDatabase();
    if (segment >= m_project.segmentCount())
        return;
    // Results follow from the sketch and the database: they change what a project keeps, not
    // what a user would lose (updateTitle() keeps an unchanged project unchanged).
    std::vector<ProjectResult> kept;
    for (size_t i = 0; i < results.size(); ++i)
        kept.push_back(ProjectResult::fromSearch(*database, results[i], int(i) + 1));
    const ProjectSegment &now = m_project.segments()[size_t(segment)];
    if (kept != now.results)
        m_project.setResults(segment, kept);
    // The window keeps a pin only while its clip is among the segment's results.
    syncChoices();
}

void ProjectController::syncChoices()
{
    const MotionDatabase *database = this->database();
    if (m_loading || !database)
        return;
    // A segment's choice is its pin, or the composer's pick in the composition shown (which
    // compositionShown records); with neither, none: an undone Use or composition takes its
    // choice back, and a saved project must not bring it back.
    const std::map<int, SearchResult> &pins = m_docks->pins();
    const std::map<int, int> rows = m_parts.composer->chosenRows();
    for (int segment = 0; segment < m_project.segmentCount(); ++segment) {
        const auto pin = pins.find(segment);
        if (pin == pins.end() && m_docks->composition())
            continue;
        const std::optional<ProjectResult> &now = m_project.segments()[size_t(segment)].chosen;
        std::optional<ProjectResult> chosen;
        if (pin != pins.end()) {
            const auto row = rows.find(segment);
            chosen = ProjectResult::fromSearch(*database, pin->second,
                                               row == rows.end() ? 0 : row->second + 1);
            // Its place among results not come yet is the one it had.
            if (row == rows.end() && now && sameClip(*now, *chosen))
                continue;
        }
        if (now != chosen)
            m_project.setChosen(segment, std::move(chosen));
    }
    updateTitle();
}

void ProjectController::syncGraph()
{
    if (m_loading)
        return;
    m_project.setGraph(m_docks->graph() ? *m_docks->graph() : MotionGraph());
    m_touched = true;
    updateTitle();
}

bool ProjectController::maybeSave()
{
    if (!isModified())
        return true;
    QMessageBox box(QMessageBox::Warning, tr("Unsaved changes"),
                    tr("%1 has changes that are not saved.").arg(displayName()),
                    QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, m_window);
    box.setInformativeText(tr("Save them before closing the project?"));
    box.setDefaultButton(QMessageBox::Save);
    switch (box.exec()) {
    case QMessageBox::Save:
        return save();
    case QMessageBox::Discard:
        return true;
    default:
        return false;
    }
}

bool ProjectController::newProject()
{
    if (!maybeSave())
        return false;
    m_loading = true;
    m_parts.history->clear(); // its steps edit the project that is going
    m_parts.storyboard->reset(Sketch());
    m_docks->clear();
    m_project = Project();
    m_touched = false;
    m_loading = false;
    m_recovery->discard();
    syncDatabase();
    m_project.setSketch(m_parts.storyboard->sketch());
    markSaved(QString());
    updateTitle();
    return true;
}

bool ProjectController::openProject(const QString &path)
{
    Result<OpenedProject> opened = ProjectFile::read(path);
    if (!opened) {
        emit statusMessage(opened.error());
        if (m_window->isVisible())
            QMessageBox::warning(m_window, tr("Cannot open project"), opened.error());
        return false;
    }
    load(std::move(*opened), false);
    RecentProjects::paths().add(path);
    emit statusMessage(tr("Opened %1").arg(QDir::toNativeSeparators(path)));
    return true;
}

void ProjectController::load(OpenedProject opened, bool restored)
{
    Project project = std::move(opened.project);
    if (!opened.missingDatabase.isEmpty()) {
        QMessageBox::information(
            m_window, tr("Database moved"),
            tr("The project's motion database is no longer at %1. Choose the folder it is in "
               "now.")
                .arg(QDir::toNativeSeparators(opened.missingDatabase)));
        const QString folder =
            QFileDialog::getExistingDirectory(m_window, tr("Where Is the Database?"));
        if (!folder.isEmpty())
            project.relocateDatabase(folder);
    }
    m_loading = true;
    const QString folder = project.databaseFolder();
    const MotionDatabase *database = this->database();
    if (!folder.isEmpty() && QFileInfo(folder).isDir() &&
        (!database || cleanFolder(database->folder()) != cleanFolder(folder)))
        m_parts.databases->open(folder);
    m_parts.history->clear(); // its steps edit the project that is going
    m_parts.storyboard->reset(project.sketch());
    // The project's character: a rig file is the user's; a database clip is only what the
    // graph's clips met on. One that cannot be read is said, and the clips play as they are.
    std::shared_ptr<const Character> playsOn;
    if (const Result<std::shared_ptr<const Character>> character =
            characterOf(project, m_docks->clipLoader());
        !character) {
        emit statusMessage(tr("The project's character cannot be used: %1").arg(character.error()));
        m_docks->setCharacter({});
    } else if (!project.character().file.isEmpty()) {
        m_docks->setCharacter(*character);
    } else {
        m_docks->setCharacter({});
        playsOn = *character;
    }
    if (project.graph().nodes().empty())
        m_docks->clear();
    else
        m_docks->setGraph(project.graph(), playsOn);
    // The project's choices are the window's pins: each stays while its clip is among the
    // segment's results when they come.
    if (const MotionDatabase *now = this->database())
        for (int s = 0; s < project.segmentCount(); ++s)
            if (const auto &chosen = project.segments()[size_t(s)].chosen)
                if (const std::optional<SearchResult> pin = chosen->toSearch(*now))
                    m_docks->setPin(s, *pin);
    m_parts.search->searchNow();
    m_docks->setExportDefaults(project.exportOptions() == ExportOptions()
                                   ? std::nullopt
                                   : std::optional<ExportOptions>(project.exportOptions()));
    m_project = std::move(project);
    m_touched = false;
    m_loading = false;
    markSaved(m_project.filePath());
    m_restored = restored;
    updateTitle();
}

bool ProjectController::save()
{
    if (m_project.filePath().isEmpty())
        return saveAs();
    return saveTo(m_project.filePath());
}

bool ProjectController::saveAs()
{
    QString suggested = m_project.filePath();
    if (suggested.isEmpty())
        suggested = QDir::home().filePath(tr("Untitled") + u".msproj"_qs);
    QString path = QFileDialog::getSaveFileName(m_window, tr("Save Project"), suggested,
                                                tr("MotionSketch projects (*.msproj)"));
    if (path.isEmpty())
        return false;
    if (QFileInfo(path).suffix().isEmpty())
        path += u".msproj"_qs;
    return saveTo(path);
}

bool ProjectController::saveTo(const QString &path)
{
    syncDatabase();
    if (const Status written = ProjectFile::write(m_project, path); !written) {
        emit statusMessage(written.error());
        if (m_window->isVisible())
            QMessageBox::warning(m_window, tr("Cannot save project"), written.error());
        return false;
    }
    markSaved(path);
    RecentProjects::paths().add(path);
    m_recovery->discard(); // the file is the newest state
    updateTitle();
    emit statusMessage(tr("Saved %1").arg(QDir::toNativeSeparators(path)));
    return true;
}

void ProjectController::setAutosaveInterval(int milliseconds)
{
    m_autosave->setInterval(std::max(1, milliseconds));
}

int ProjectController::autosaveInterval() const
{
    return m_autosave->interval();
}

void ProjectController::autosave()
{
    if (!m_recovery->needsAutosave(m_project))
        return;
    if (const Status saved = m_recovery->autosave(m_project); !saved)
        emit statusMessage(tr("Autosave failed: %1").arg(saved.error()));
}

bool ProjectController::offerRecovery()
{
    for (const RecoveryEntry &entry : ProjectRecovery::pendingRecoveries(m_recovery->folder())) {
        if (!entry.problem.isEmpty())
            continue;
        const QString name = entry.projectPath.isEmpty()
                                 ? tr("an untitled project")
                                 : QDir::toNativeSeparators(entry.projectPath);
        QMessageBox box(QMessageBox::Question, tr("Restore Project"),
                        tr("MotionSketch closed unexpectedly while %1 was open.").arg(name),
                        QMessageBox::NoButton, m_window);
        box.setInformativeText(tr("Restore the changes autosaved at %1, or discard them?")
                                   .arg(QLocale().toString(entry.savedAt, QLocale::ShortFormat)));
        QPushButton *restoreButton = box.addButton(tr("Restore"), QMessageBox::AcceptRole);
        box.addButton(tr("Discard"), QMessageBox::DestructiveRole);
        box.setDefaultButton(restoreButton);
        box.exec();
        if (box.clickedButton() == restoreButton)
            return restore(entry);
        ProjectRecovery::discard(entry);
        return false;
    }
    return false;
}

bool ProjectController::restore(const RecoveryEntry &entry)
{
    Result<OpenedProject> opened = ProjectRecovery::restore(entry);
    if (!opened) {
        emit statusMessage(opened.error());
        if (m_window->isVisible())
            QMessageBox::warning(m_window, tr("Cannot restore project"), opened.error());
        return false;
    }
    load(std::move(*opened), true);
    // This session's own recovery file holds it now; the crashed session's can go.
    autosave();
    ProjectRecovery::discard(entry);
    emit statusMessage(tr("Restored %1").arg(displayName()));
    return true;
}

} // namespace ms
