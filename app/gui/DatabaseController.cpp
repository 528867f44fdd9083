#include "gui/DatabaseController.h"

#include "i18n/PhraseBreaks.h"

#include "database/Catalog.h"
#include "database/MotionDatabase.h"
#include "database/ShippedCatalog.h"
#include "gui/DatabaseLabels.h"
#include "gui/FolderIndexing.h"
#include "gui/RecentDatabases.h"
#include "gui/RecentList.h"

#include <QApplication>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QMenu>
#include <QMessageBox>
#include <QSettings>
#include <QTimer>

namespace ms {

namespace {

const QString kLastFolder = QStringLiteral("database/folder");

// A folder whose index an earlier MotionSketch wrote: indexing it again is what the user
// would do anyway. A damaged catalog or one of a newer version is left for the user to open.
bool isOlderIndex(const QString &folder)
{
    const QString path = MotionDatabase::catalogPathFor(folder);
    Catalog catalog;
    return QFileInfo(folder).isDir() && QFileInfo(path).size() > 0 && !catalog.open(path) &&
           catalog.isOlderVersion();
}

} // namespace

DatabaseController::DatabaseController(QWidget *window) : QObject(window), m_window(window) {}

bool DatabaseController::isFirstStart()
{
    return QSettings().value(kLastFolder).toString().isEmpty();
}

bool DatabaseController::open(const QString &folder)
{
    m_chosen = true;
    const Result<IndexSummary> indexed = FolderIndexing::run(folder, m_window);
    if (!indexed) {
        QMessageBox::warning(m_window, tr("Cannot index the folder"),
                             PhraseBreaks::wrapped(indexed.error()));
        return false;
    }
    Result<MotionDatabase> db = MotionDatabase::open(folder, indexed->catalogPath);
    if (!db) {
        QMessageBox::warning(m_window, tr("Cannot open the database"),
                             PhraseBreaks::wrapped(db.error()));
        return false;
    }
    set(std::make_shared<const MotionDatabase>(std::move(*db)));
    const QString summary = tr("%1: %L2 clips, %L3 could not be read%4")
                                .arg(QDir::toNativeSeparators(folder))
                                .arg(m_database->motionCount())
                                .arg(indexed->failures.size())
                                .arg(indexed->canceled ? tr(" (indexing stopped)") : QString());
    // A library first indexed with no labels takes them from its file names, if they have a
    // word for it; the status bar says how, and Settings changes it.
    if (const std::optional<QString> suggested = DatabaseLabels::adoptSuggestion(*m_database);
        suggested && DatabaseLabels::relabel(folder)) {
        if (Result<MotionDatabase> labelled = MotionDatabase::open(folder)) {
            set(std::make_shared<const MotionDatabase>(std::move(*labelled)));
            emit statusMessage(tr("%1; labels taken from the file names (%2), which Settings "
                                  "changes")
                                   .arg(summary, *suggested),
                               0);
            return true;
        }
    }
    emit statusMessage(summary, 0);
    return true;
}

void DatabaseController::reopenLast()
{
    const QString last = QSettings().value(kLastFolder).toString();
    // Without indexing when its index is there; the first start has none.
    if (!last.isEmpty() && (QFileInfo::exists(MotionDatabase::catalogPathFor(last)) ||
                            QFileInfo::exists(ShippedCatalog::path(last))))
        QTimer::singleShot(0, this, [this, last] { reopen(last); });
}

void DatabaseController::reopen(const QString &folder)
{
    if (m_chosen)
        return; // one is being opened (the command line, a project)
    // After any question the user is answering first (a crashed session's restore).
    if (QApplication::activeModalWidget()) {
        QTimer::singleShot(250, this, [this, folder] { reopen(folder); });
        return;
    }
    // Opening a library: a read-only share's cache starts from what its keeper shipped.
    ShippedCatalog::refreshCache(folder);
    Result<MotionDatabase> db = MotionDatabase::open(folder);
    if (db) {
        set(std::make_shared<const MotionDatabase>(std::move(*db)));
        emit statusMessage(tr("%1: %L2 clips")
                               .arg(QDir::toNativeSeparators(folder))
                               .arg(m_database->motionCount()),
                           0);
    } else if (isOlderIndex(folder)) {
        open(folder); // what an earlier MotionSketch indexed, built again with its labels
    } else {
        emit statusMessage(db.error(), 0);
    }
}

bool DatabaseController::relabel()
{
    if (!m_database)
        return false;
    const QString folder = m_database->folder();
    const Result<int> labeled = DatabaseLabels::relabel(folder);
    if (!labeled)
        return open(folder); // indexed with other settings: index it again, labels too
    Result<MotionDatabase> db = MotionDatabase::open(folder);
    if (!db) {
        QMessageBox::warning(m_window, tr("Cannot open the database"),
                             PhraseBreaks::wrapped(db.error()));
        return false;
    }
    set(std::make_shared<const MotionDatabase>(std::move(*db)));
    emit statusMessage(
        tr("%L1 of %Ln clip(s) labelled", nullptr, m_database->motionCount()).arg(*labeled), 8000);
    return true;
}

void DatabaseController::set(std::shared_ptr<const MotionDatabase> database)
{
    m_database = std::move(database);
    if (m_database) {
        QSettings().setValue(kLastFolder, m_database->folder());
        RecentDatabases::add(m_database->folder());
        updateRecentMenu();
    }
    emit databaseChanged(m_database);
}

void DatabaseController::addActions(QMenu *file)
{
    file->addAction(tr("Open &Database…"), QKeySequence(tr("Ctrl+Shift+O")), this,
                    &DatabaseController::chooseFolder);
    m_recentMenu = file->addMenu(tr("Recent Data&bases"));
    connect(m_recentMenu, &QMenu::aboutToShow, this, &DatabaseController::updateRecentMenu);
    updateRecentMenu();
}

void DatabaseController::chooseFolder()
{
    const QString folder = QFileDialog::getExistingDirectory(
        m_window, tr("Open Motion Database"), QSettings().value(kLastFolder).toString());
    if (!folder.isEmpty())
        open(folder);
}

// Folders that are gone stay listed, greyed, until the user removes them: a disconnected
// drive comes back.
void DatabaseController::updateRecentMenu()
{
    if (!m_recentMenu)
        return;
    fillRecentMenu(
        m_recentMenu, RecentDatabases::recent(),
        {tr("%1 (missing)"), tr("This folder cannot be found"), tr("Database missing"),
         tr("%1 is no longer there; it is removed from the recent databases."),
         tr("Remove Missing Folders"), tr("Clear Menu")},
        [this](const QString &folder) { open(folder); }, m_window);
}

} // namespace ms
