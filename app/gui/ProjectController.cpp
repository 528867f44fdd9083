#include "gui/ProjectController.h"

#include "i18n/PhraseBreaks.h"

#include "database/MotionDatabase.h"
#include "graph/AutoComposer.h"
#include "gui/CompositionController.h"
#include "gui/CompositionDocks.h"
#include "gui/DatabaseController.h"
#include "gui/RecentProjects.h"
#include "gui/SketchSearch.h"
#include "models/SegmentsModel.h"
#include "project/ProjectDocument.h"
#include "project/ProjectMotion.h"
#include "project/Storyboard.h"

#include <QAction>
#include <QCloseEvent>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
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

} // namespace

ProjectController::ProjectController(const ProjectParts &parts)
    : QObject(parts.window), m_parts(parts), m_recovery(std::make_unique<ProjectRecovery>()),
      m_autosave(new QTimer(this))
{
    m_autosave->setInterval(10'000);
    connect(m_autosave, &QTimer::timeout, this, &ProjectController::autosave);
    m_autosave->start();

    Storyboard *storyboard = parts.document->storyboard();
    connect(storyboard, &Storyboard::changed, this, [this] {
        if (m_loading)
            return;
        m_touched = true;
        changed();
        if (++m_strokes % 5 == 0)
            autosave();
    });
    // A sketch opened into a new project that holds nothing yet (the sample a first start
    // shows, a sketch file) is where it starts: nothing of the user's would be lost on close.
    connect(storyboard, &Storyboard::wasReset, this, [this] {
        if (m_loading)
            return;
        if (isBlank())
            changed();
        else
            changedOutsideHistory();
    });
    // Every step done or undone: graph edits, Generate and Use among the storyboard's.
    connect(parts.history, &QUndoStack::indexChanged, this, [this] {
        if (!m_loading)
            changed();
    });
    connect(parts.history, &QUndoStack::cleanChanged, this, &ProjectController::updateTitle);
    // Results follow from the sketch and the database: they change what a project keeps (the
    // next autosave has them), not what a user would lose.
    connect(parts.search, &SketchSearch::resultsReady, this, [this] {
        if (!m_loading) {
            syncDatabase();
            changed();
        }
    });
    connect(parts.docks, &CompositionDocks::graphChanged, this, [this] {
        if (!m_loading)
            m_touched = true;
    });
    // A graph that goes with no step to undo (another database opened) is a change of the
    // project all the same.
    connect(parts.document, &ProjectDocument::graphAboutToBeReplaced, this,
            [this] { m_hadGraph = m_parts.document->graph() != nullptr; });
    connect(parts.document, &ProjectDocument::graphReplaced, this, [this] {
        if (!m_loading && m_hadGraph && !m_parts.document->graph())
            changedOutsideHistory();
    });
    // A deliberate choice, kept when it is made: the composition that would record it may
    // not come before the window is closed or the session dies.
    connect(parts.composer, &CompositionController::pinned, this, [this](int, bool composed) {
        if (!composed)
            changedOutsideHistory(); // kept for the next Generate, without an undo step
        autosave();
    });
    connect(parts.docks, &CompositionDocks::characterChanged, this,
            [this](const std::shared_ptr<const Character> &character) {
                if (m_loading)
                    return;
                m_parts.document->setCharacter(ProjectCharacter::of(character.get()));
                changedOutsideHistory();
            });
    connect(parts.docks, &CompositionDocks::exported, this, [this](const ExportOptions &options) {
        if (m_parts.document->exportOptions() == options)
            return;
        m_parts.document->setExportOptions(options);
        changedOutsideHistory();
    });
    // A composition done, undone or redone plays on the character chosen now, or else on the
    // skeleton it was composed on.
    connect(parts.docks, &CompositionDocks::compositionShown, this, [this] {
        const Composition *composed = m_parts.docks->composition();
        if (m_loading || !composed)
            return;
        syncDatabase();
        const std::shared_ptr<const Character> &chosen = m_parts.docks->character();
        m_parts.document->setCharacter(
            ProjectCharacter::of(chosen ? chosen.get() : composed->character.get()));
    });
    markSaved(QString());
    m_baseTitle = m_parts.window->windowTitle();
    m_parts.window->installEventFilter(this);
    updateTitle();
}

Project ProjectController::project() const
{
    return m_parts.document->toProject(database(), m_parts.segments, m_revision, isModified());
}

void ProjectController::changed()
{
    ++m_revision;
    updateTitle();
}

ProjectController::~ProjectController() = default;

void ProjectController::addActions(QMenu *file)
{
    file->addAction(tr("&New Project"), QKeySequence::New, this, &ProjectController::newProject);
    file->addAction(tr("&Open Project…"), QKeySequence(tr("Ctrl+Alt+O")), this, [this] {
        if (!maybeSave())
            return;
        const QString path =
            QFileDialog::getOpenFileName(m_parts.window, tr("Open Project"),
                                         QFileInfo(m_parts.document->filePath()).absolutePath(),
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
        m_parts.window);
}

bool ProjectController::isBlank() const
{
    return !m_touched && !m_restored && m_parts.document->filePath().isEmpty();
}

bool ProjectController::isModified() const
{
    return m_restored || !m_parts.history->isClean() || m_changes != m_savedChanges;
}

void ProjectController::changedOutsideHistory()
{
    ++m_changes;
    m_touched = true;
    changed();
}

void ProjectController::markSaved(const QString &path)
{
    m_parts.history->setClean();
    m_savedChanges = m_changes;
    m_restored = false;
    m_parts.document->setFilePath(path.isEmpty() ? QString() : QFileInfo(path).absoluteFilePath());
}

const MotionDatabase *ProjectController::database() const
{
    return m_parts.databases->database().get();
}

QString ProjectController::displayName() const
{
    const QString &path = m_parts.document->filePath();
    return path.isEmpty() ? tr("Untitled") : QFileInfo(path).completeBaseName();
}

void ProjectController::updateTitle()
{
    m_settingTitle = true;
    m_parts.window->setWindowTitle(tr("%1[*] — %2").arg(displayName(), m_baseTitle));
    m_parts.window->setWindowModified(isModified());
    m_settingTitle = false;
}

bool ProjectController::eventFilter(QObject *watched, QEvent *event)
{
    if (watched == m_parts.window) {
        if (event->type() == QEvent::WindowTitleChange && !m_settingTitle) {
            m_baseTitle = m_parts.window->windowTitle();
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
    if (!database ||
        cleanFolder(database->folder()) == cleanFolder(m_parts.document->databaseFolder()))
        return;
    // A new project that holds nothing yet is not changed by the database it starts on.
    const bool blank = isBlank();
    m_parts.document->setDatabase(database->folder());
    if (blank)
        changed();
    else
        changedOutsideHistory();
}

bool ProjectController::maybeSave()
{
    if (!isModified())
        return true;
    QMessageBox box(
        QMessageBox::Warning, tr("Unsaved changes"),
        PhraseBreaks::wrapped(tr("%1 has changes that are not saved.").arg(displayName())),
        QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, m_parts.window);
    box.setInformativeText(PhraseBreaks::wrapped(tr("Save them before closing the project?")));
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
    m_parts.document->clear();
    m_parts.document->setDatabase({});
    m_touched = false;
    m_loading = false;
    m_recovery->discard();
    syncDatabase();
    markSaved(QString());
    updateTitle();
    return true;
}

bool ProjectController::openProject(const QString &path)
{
    Result<OpenedProject> opened = ProjectFile::read(path);
    if (!opened) {
        emit statusMessage(opened.error());
        if (m_parts.window->isVisible())
            QMessageBox::warning(m_parts.window, tr("Cannot open project"),
                                 PhraseBreaks::wrapped(opened.error()));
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
            m_parts.window, tr("Database moved"),
            PhraseBreaks::wrapped(
                tr("The project's motion database is no longer at %1. Choose the folder it is in "
                   "now.")
                    .arg(QDir::toNativeSeparators(opened.missingDatabase))));
        const QString folder =
            QFileDialog::getExistingDirectory(m_parts.window, tr("Where Is the Database?"));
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
    m_parts.document->storyboard()->reset(project.sketch());
    // The project's character: a rig file is the user's; a database clip is only what the
    // graph's clips met on. One that cannot be read is said, and the clips play as they are.
    std::shared_ptr<const Character> playsOn;
    if (const Result<std::shared_ptr<const Character>> character =
            characterOf(project, m_parts.docks->clipLoader());
        !character) {
        emit statusMessage(tr("The project's character cannot be used: %1").arg(character.error()));
        m_parts.docks->setCharacter({});
    } else if (!project.character().file.isEmpty()) {
        m_parts.docks->setCharacter(*character);
    } else {
        m_parts.docks->setCharacter({});
        playsOn = *character;
    }
    if (project.graph().nodes().empty())
        m_parts.docks->clear();
    else
        m_parts.docks->setGraph(project.graph(), playsOn);
    // The project's choices are the window's pins: each stays while its clip is among the
    // segment's results when they come.
    if (const MotionDatabase *now = this->database())
        for (int s = 0; s < project.segmentCount(); ++s)
            if (const auto &chosen = project.segments()[size_t(s)].chosen)
                if (const std::optional<SearchResult> pin = chosen->toSearch(*now))
                    m_parts.document->setPin(s, *pin);
    m_parts.search->searchNow();
    m_parts.docks->setExportDefaults(project.exportOptions() == ExportOptions()
                                         ? std::nullopt
                                         : std::optional<ExportOptions>(project.exportOptions()));
    m_parts.document->takeSettingsOf(project);
    m_touched = false;
    m_loading = false;
    markSaved(m_parts.document->filePath());
    m_restored = restored;
    updateTitle();
}

bool ProjectController::save()
{
    if (m_parts.document->filePath().isEmpty())
        return saveAs();
    return saveTo(m_parts.document->filePath());
}

bool ProjectController::saveAs()
{
    QString suggested = m_parts.document->filePath();
    if (suggested.isEmpty())
        suggested = QDir::home().filePath(tr("Untitled") + u".msproj"_qs);
    QString path = QFileDialog::getSaveFileName(m_parts.window, tr("Save Project"), suggested,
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
    if (const Status written = ProjectFile::write(project(), path); !written) {
        emit statusMessage(written.error());
        if (m_parts.window->isVisible())
            QMessageBox::warning(m_parts.window, tr("Cannot save project"),
                                 PhraseBreaks::wrapped(written.error()));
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
    const Project now = project();
    if (!m_recovery->needsAutosave(now))
        return;
    if (const Status saved = m_recovery->autosave(now); !saved)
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
                        PhraseBreaks::wrapped(
                            tr("MotionSketch closed unexpectedly while %1 was open.").arg(name)),
                        QMessageBox::NoButton, m_parts.window);
        box.setInformativeText(PhraseBreaks::wrapped(
            tr("Restore the changes autosaved at %1, or discard them?")
                .arg(QLocale().toString(entry.savedAt, QLocale::ShortFormat))));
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
        if (m_parts.window->isVisible())
            QMessageBox::warning(m_parts.window, tr("Cannot restore project"),
                                 PhraseBreaks::wrapped(opened.error()));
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
