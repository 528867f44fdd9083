#include "gui/MainWindow.h"

#include "MotionBeltDelegate.h"
#include "MotionBeltWidget.h"
#include "SkeletonView.h"
#include "StoryboardPanel.h"
#include "analysis/MotionAnalysis.h"
#include "database/MotionDatabase.h"
#include "database/MotionIndexer.h"
#include "gui/SketchSearch.h"
#include "gui/TransportBar.h"
#include "humanoid/HumanoidMap.h"
#include "io/MotionFile.h"
#include "motion/Motion.h"
#include "playback/Playback.h"
#include "sketch/SketchFile.h"

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QComboBox>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QFutureWatcher>
#include <QLabel>
#include <QListWidget>
#include <QMenuBar>
#include <QMessageBox>
#include <QProgressDialog>
#include <QSettings>
#include <QStatusBar>
#include <QTimer>
#include <QUndoGroup>
#include <QVBoxLayout>
#include <QtConcurrent>

namespace ms {

MainWindow::MainWindow(QWidget *parent)
    : QMainWindow(parent), m_playback(new Playback(this)), m_storyboard(new StoryboardPanel(this)),
      m_results(new QListWidget(this)), m_sketchSearch(new SketchSearch(this)),
      m_segmentChoice(new QComboBox(this))
{
    setWindowTitle(tr("MotionSketch"));
    auto *central = new QWidget(this);
    auto *layout = new QVBoxLayout(central);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(0);
    m_view = new SkeletonView(central);
    m_transport = new TransportBar(m_playback, central);
    layout->addWidget(m_view, 1);
    layout->addWidget(m_transport);
    setCentralWidget(central);
    m_info = new QLabel(this);
    statusBar()->addPermanentWidget(m_info);
    connect(m_playback, &Playback::frameChanged, m_view, &SkeletonView::setFrame);

    auto *storyboardDock = new QDockWidget(tr("Storyboard"), this);
    storyboardDock->setObjectName(QStringLiteral("storyboard"));
    storyboardDock->setWidget(m_storyboard);
    addDockWidget(Qt::LeftDockWidgetArea, storyboardDock);
    auto *resultsDock = new QDockWidget(tr("Matching clips"), this);
    resultsDock->setObjectName(QStringLiteral("results"));
    auto *resultsPanel = new QWidget(this);
    auto *resultsLayout = new QVBoxLayout(resultsPanel);
    resultsLayout->setContentsMargins(4, 4, 4, 4);
    m_segmentChoice->setToolTip(tr("Each segment of the storyboard has its own matching clips"));
    resultsLayout->addWidget(m_segmentChoice);
    resultsLayout->addWidget(m_results, 1);
    resultsDock->setWidget(resultsPanel);
    m_results->setMinimumWidth(320);
    m_results->setItemDelegate(new MotionBeltDelegate(m_results));
    m_results->setToolTip(tr("Clips matching the sketch's first segment, best first; choose "
                             "one to play its matched part"));
    addDockWidget(Qt::RightDockWidgetArea, resultsDock);
    // The shown clip's Motion Belt under the 3D view, its playhead the player's.
    m_belt = new MotionBeltWidget(this);
    auto *beltDock = new QDockWidget(tr("Motion Belt"), this);
    beltDock->setObjectName(QStringLiteral("motionBelt"));
    beltDock->setWidget(m_belt);
    addDockWidget(Qt::BottomDockWidgetArea, beltDock);
    connect(m_playback, &Playback::frameChanged, m_belt, &MotionBeltWidget::setPlayhead);
    connect(m_belt, &MotionBeltWidget::frameRequested, m_playback, &Playback::setFrame);
    connect(m_belt, &MotionBeltWidget::rangeSelected, this, &MainWindow::showSelectedRange);
    connect(m_storyboard, &StoryboardPanel::sketchChanged, this,
            [this] { m_sketchSearch->sketchChanged(m_storyboard->sketch()); });
    connect(m_sketchSearch, &SketchSearch::resultsReady, this, &MainWindow::showResults);
    connect(m_sketchSearch, &SketchSearch::message, this, [this](const QString &text) {
        if (!text.isEmpty())
            statusBar()->showMessage(text);
    });
    connect(m_results, &QListWidget::currentRowChanged, this, &MainWindow::playResult);
    connect(m_sketchSearch, &SketchSearch::segmentsChanged, this, &MainWindow::updateSegmentChoice);
    connect(m_segmentChoice, &QComboBox::currentIndexChanged, this, &MainWindow::showSegment);
    updateSegmentChoice();

    QMenu *file = menuBar()->addMenu(tr("&File"));
    file->addAction(tr("Open &Database…"), this, &MainWindow::chooseDatabaseFolder);
    file->addAction(tr("Open &Sketch…"), this, &MainWindow::chooseSketchFile);
    file->addAction(tr("Save Sketch &As…"), this, &MainWindow::saveSketch)
        ->setShortcut(QKeySequence::SaveAs);
    file->addSeparator();
    QAction *open = file->addAction(tr("&Open Motion…"), this, &MainWindow::chooseMotionFile);
    open->setShortcut(QKeySequence::Open);
    m_recentMenu = file->addMenu(tr("Open &Recent"));
    QAction *exportAction = file->addAction(tr("&Export Motion…"), this, &MainWindow::exportMotion);
    exportAction->setShortcut(QKeySequence(tr("Ctrl+E")));
    file->addSeparator();
    QAction *quit = file->addAction(tr("&Quit"), this, &QWidget::close);
    quit->setShortcut(QKeySequence::Quit);

    QMenu *edit = menuBar()->addMenu(tr("&Edit"));
    QAction *undo = m_storyboard->undoGroup()->createUndoAction(this, tr("&Undo"));
    undo->setShortcut(QKeySequence::Undo);
    QAction *redo = m_storyboard->undoGroup()->createRedoAction(this, tr("&Redo"));
    redo->setShortcut(QKeySequence::Redo);
    edit->addAction(undo);
    edit->addAction(redo);

    QMenu *playMenu = menuBar()->addMenu(tr("&Playback"));
    QAction *play = playMenu->addAction(tr("&Play / Pause"), m_playback, &Playback::togglePlaying);
    play->setShortcut(Qt::Key_Space);
    playMenu->addAction(tr("&Next Frame"), QKeySequence(Qt::Key_Period), m_playback,
                        &Playback::stepForward);
    playMenu->addAction(tr("P&revious Frame"), QKeySequence(Qt::Key_Comma), m_playback,
                        &Playback::stepBackward);
    playMenu->addAction(tr("&Frame All"), QKeySequence(Qt::Key_F), m_view,
                        &SkeletonView::frameMotion);

    QMenu *help = menuBar()->addMenu(tr("&Help"));
    help->addAction(tr("&About MotionSketch"), this, &MainWindow::showAbout);

    QSettings settings;
    restoreGeometry(settings.value(QStringLiteral("window/geometry")).toByteArray());
    restoreState(settings.value(QStringLiteral("window/state")).toByteArray());
    // The side panels run the window's height; the belt sits under the 3D view alone.
    setCorner(Qt::BottomLeftCorner, Qt::LeftDockWidgetArea);
    setCorner(Qt::BottomRightCorner, Qt::RightDockWidgetArea);
    updateRecentMenu();
    statusBar()->showMessage(tr("Open a motion database (File ▸ Open Database), then draw a "
                                "stick figure in the storyboard"));
    // The database of last time opens again, without indexing when its index is there.
    const QString last = settings.value(QStringLiteral("database/folder")).toString();
    if (!last.isEmpty() && QFileInfo::exists(MotionDatabase::defaultCatalogPath(last)))
        QTimer::singleShot(0, this, [this, last] {
            if (Result<MotionDatabase> db = MotionDatabase::open(last)) {
                m_database = std::make_shared<const MotionDatabase>(std::move(*db));
                m_sketchSearch->setDatabase(m_database);
                statusBar()->showMessage(tr("%1: %2 clips")
                                             .arg(QDir::toNativeSeparators(last))
                                             .arg(m_database->motionCount()));
            }
        });
}

MainWindow::~MainWindow() = default;

bool MainWindow::openMotion(const QString &path)
{
    Result<Motion> loaded = MotionFile::loadFirst(path);
    if (!loaded) {
        statusBar()->showMessage(loaded.error());
        if (isVisible())
            QMessageBox::warning(this, tr("Cannot open motion"), loaded.error());
        return false;
    }
    m_motion = std::make_shared<Motion>(std::move(*loaded));
    m_path = path;
    m_view->setMotion(m_motion);
    m_playback->setClip(m_motion->frameCount(), m_motion->fps());
    showBeltOf(m_motion, path);
    const Result<HumanoidMap> map = HumanoidMap::detect(*m_motion);
    m_info->setText(tr("%1 joints · %2 frames · %3 fps · %4")
                        .arg(m_motion->jointCount())
                        .arg(m_motion->frameCount())
                        .arg(m_motion->fps())
                        .arg(map ? tr("humanoid (%1)").arg(map->sourceName()) : map.error()));
    setWindowTitle(tr("%1 — MotionSketch").arg(QFileInfo(path).fileName()));
    statusBar()->showMessage(tr("Opened %1").arg(QDir::toNativeSeparators(path)), 5000);
    addRecentFile(path);
    return true;
}

void MainWindow::chooseMotionFile()
{
    QSettings settings;
    QStringList patterns;
    for (const QString &suffix : MotionFile::importSuffixes())
        patterns << QStringLiteral("*.") + suffix;
    const QString path = QFileDialog::getOpenFileName(
        this, tr("Open Motion"), settings.value(QStringLiteral("files/lastFolder")).toString(),
        tr("Motion files (%1);;All files (*)").arg(patterns.join(u' ')));
    if (path.isEmpty())
        return;
    settings.setValue(QStringLiteral("files/lastFolder"), QFileInfo(path).absolutePath());
    openMotion(path);
}

void MainWindow::exportMotion()
{
    if (!m_motion)
        return;
    const QString suggested = QFileInfo(m_path).absolutePath() + u'/' +
                              QFileInfo(m_path).completeBaseName() + QStringLiteral("_export.fbx");
    const QString path = QFileDialog::getSaveFileName(
        this, tr("Export Motion"), suggested, tr("FBX (*.fbx);;BVH (*.bvh);;glTF binary (*.glb)"));
    if (path.isEmpty())
        return;
    const Status status = MotionFile::save(*m_motion, path);
    if (!status)
        QMessageBox::warning(this, tr("Export failed"), status.error());
    else
        statusBar()->showMessage(tr("Exported %1").arg(QDir::toNativeSeparators(path)), 5000);
}

void MainWindow::addRecentFile(const QString &path)
{
    QSettings settings;
    QStringList recent = settings.value(QStringLiteral("files/recent")).toStringList();
    recent.removeAll(path);
    recent.prepend(path);
    while (recent.size() > 10)
        recent.removeLast();
    settings.setValue(QStringLiteral("files/recent"), recent);
    updateRecentMenu();
}

void MainWindow::updateRecentMenu()
{
    m_recentMenu->clear();
    const QStringList recent = QSettings().value(QStringLiteral("files/recent")).toStringList();
    for (const QString &path : recent)
        m_recentMenu
            ->addAction(QFileInfo(path).fileName(), this, [this, path] { openMotion(path); })
            ->setToolTip(path);
    m_recentMenu->setEnabled(!recent.isEmpty());
}

void MainWindow::showAbout()
{
    QMessageBox::about(
        this, tr("About MotionSketch"),
        tr("<b>MotionSketch %1</b><p>Draw a few stick-figure keyframes, find matching "
           "motion capture, and assemble it into new motion.</p>")
            .arg(QApplication::applicationVersion()));
}

bool MainWindow::openDatabase(const QString &folder)
{
    QProgressDialog progress(tr("Indexing %1…").arg(QDir::toNativeSeparators(folder)), tr("Cancel"),
                             0, 0, this);
    progress.setWindowModality(Qt::WindowModal);
    progress.setMinimumDuration(500);
    std::atomic<bool> cancel = false;
    QFutureWatcher<Result<IndexSummary>> watcher;
    connect(&progress, &QProgressDialog::canceled, this, [&cancel] { cancel = true; });
    QEventLoop wait;
    connect(&watcher, &QFutureWatcher<Result<IndexSummary>>::finished, &wait, &QEventLoop::quit);
    watcher.setFuture(QtConcurrent::run([&] {
        return MotionIndexer::index(
            folder, {},
            [&progress](const IndexProgress &p) {
                QMetaObject::invokeMethod(&progress, [&progress, p] {
                    progress.setMaximum(p.total);
                    progress.setValue(p.done);
                });
            },
            &cancel);
    }));
    wait.exec();
    const Result<IndexSummary> indexed = watcher.result();
    progress.close();
    if (!indexed) {
        QMessageBox::warning(this, tr("Cannot index the folder"), indexed.error());
        return false;
    }
    Result<MotionDatabase> db = MotionDatabase::open(folder, indexed->catalogPath);
    if (!db) {
        QMessageBox::warning(this, tr("Cannot open the database"), db.error());
        return false;
    }
    m_database = std::make_shared<const MotionDatabase>(std::move(*db));
    m_sketchSearch->setDatabase(m_database);
    QSettings().setValue(QStringLiteral("database/folder"), folder);
    statusBar()->showMessage(tr("%1: %2 clips, %3 could not be read%4")
                                 .arg(QDir::toNativeSeparators(folder))
                                 .arg(m_database->motionCount())
                                 .arg(indexed->failures.size())
                                 .arg(indexed->cancelled ? tr(" (indexing stopped)") : QString()));
    return true;
}

void MainWindow::chooseDatabaseFolder()
{
    const QString folder = QFileDialog::getExistingDirectory(
        this, tr("Open Motion Database"),
        QSettings().value(QStringLiteral("database/folder")).toString());
    if (!folder.isEmpty())
        openDatabase(folder);
}

bool MainWindow::openSketch(const QString &path)
{
    const Result<Sketch> sketch = SketchFile::read(path);
    if (!sketch) {
        statusBar()->showMessage(sketch.error());
        if (isVisible())
            QMessageBox::warning(this, tr("Cannot open sketch"), sketch.error());
        return false;
    }
    m_storyboard->setSketch(*sketch);
    m_sketchSearch->sketchChanged(m_storyboard->sketch());
    m_sketchSearch->searchNow();
    return true;
}

void MainWindow::chooseSketchFile()
{
    const QString path = QFileDialog::getOpenFileName(this, tr("Open Sketch"), {},
                                                      tr("Sketches (*.json);;All files (*)"));
    if (!path.isEmpty())
        openSketch(path);
}

void MainWindow::saveSketch()
{
    const QString path =
        QFileDialog::getSaveFileName(this, tr("Save Sketch"), {}, tr("Sketches (*.json)"));
    if (path.isEmpty())
        return;
    if (const Status saved = SketchFile::write(m_storyboard->sketch(), path); !saved)
        QMessageBox::warning(this, tr("Cannot save sketch"), saved.error());
    else
        statusBar()->showMessage(tr("Saved %1").arg(QDir::toNativeSeparators(path)), 5000);
}

void MainWindow::updateSegmentChoice()
{
    const QSignalBlocker blocker(m_segmentChoice);
    const int current = m_segmentChoice->currentIndex();
    m_segmentChoice->clear();
    const std::vector<std::vector<int>> &segments = m_sketchSearch->segments();
    for (size_t s = 0; s < segments.size(); ++s) {
        const std::vector<int> &k = segments[s];
        m_segmentChoice->addItem(k.empty() ? tr("Segment %1").arg(s + 1)
                                 : k.size() == 1
                                     ? tr("Segment %1: keyframe %2").arg(s + 1).arg(k.front() + 1)
                                     : tr("Segment %1: keyframes %2–%3")
                                           .arg(s + 1)
                                           .arg(k.front() + 1)
                                           .arg(k.back() + 1));
    }
    if (segments.empty())
        m_segmentChoice->addItem(tr("Segment 1"));
    m_segmentResults.resize(std::max<size_t>(1, segments.size()));
    m_segmentChoice->setCurrentIndex(std::clamp(current, 0, m_segmentChoice->count() - 1));
    m_segmentChoice->setEnabled(segments.size() > 1);
    showSegment(m_segmentChoice->currentIndex());
}

void MainWindow::showResults(int segment, const std::vector<SearchResult> &results)
{
    if (segment < 0)
        return;
    if (size_t(segment) >= m_segmentResults.size())
        m_segmentResults.resize(size_t(segment) + 1);
    m_segmentResults[size_t(segment)] = results;
    if (segment == m_segmentChoice->currentIndex())
        showSegment(segment);
}

void MainWindow::showSegment(int segment)
{
    if (segment < 0 || size_t(segment) >= m_segmentResults.size())
        return;
    const std::vector<SearchResult> &results = m_segmentResults[size_t(segment)];
    m_shownResults = results;
    const QSignalBlocker blocker(m_results);
    m_results->clear();
    if (!m_database)
        return;
    for (size_t r = 0; r < results.size(); ++r) {
        const DatabaseMotion &clip = m_database->motion(results[r].motion);
        auto *item = new QListWidgetItem(
            tr("%1. %2%3\ncost %4 · frames %5–%6")
                .arg(r + 1)
                .arg(QFileInfo(clip.path).completeBaseName())
                .arg(clip.label.isEmpty() ? QString() : tr("  [%1]").arg(clip.label))
                .arg(results[r].cost, 0, 'f', 3)
                .arg(results[r].startFrame)
                .arg(results[r].endFrame),
            m_results);
        item->setToolTip(QDir::toNativeSeparators(clip.path));
        if (m_database->hasPoses()) {
            MotionBelt belt;
            for (size_t k = 0; k < clip.keyframes.size(); ++k)
                belt.poses.push_back(m_database->keyframePose(clip.firstKeyframe + int(k)));
            belt.frames = clip.keyframes;
            belt.frameCount = clip.frames;
            belt.spanStart = results[r].startFrame;
            belt.spanEnd = results[r].endFrame;
            item->setData(Qt::UserRole, QVariant::fromValue(belt));
        }
    }
}

void MainWindow::playResult(int row)
{
    if (!m_database || row < 0 || row >= int(m_shownResults.size()))
        return;
    const SearchResult &result = m_shownResults[size_t(row)];
    const DatabaseMotion &clip = m_database->motion(result.motion);
    if (openMotion(m_database->folder() + u'/' + clip.path)) {
        // The belt of the list row, with its matched span, instead of analysing the file again.
        const QVariant belt = m_results->item(row)->data(Qt::UserRole);
        if (belt.canConvert<MotionBelt>()) {
            ++m_beltGeneration;
            m_belt->setBelt(belt.value<MotionBelt>(),
                            u"db:"_qs + m_database->folder() + u'/' + clip.path);
        }
        m_playback->setFrame(result.startFrame);
        m_playback->play();
    }
}

// Keyframes and poses of a motion file are found on a worker thread; the belt shows them when
// they are ready, unless another clip has been shown meanwhile.
void MainWindow::showBeltOf(std::shared_ptr<const Motion> motion, const QString &path)
{
    const int generation = ++m_beltGeneration;
    m_belt->clear();
    auto *watcher = new QFutureWatcher<MotionBelt>(this);
    connect(watcher, &QFutureWatcher<MotionBelt>::finished, this,
            [this, watcher, generation, path] {
                watcher->deleteLater();
                if (generation != m_beltGeneration)
                    return;
                m_belt->setBelt(watcher->result(), path);
                m_belt->setPlayhead(m_playback->frame());
            });
    watcher->setFuture(QtConcurrent::run([motion = std::move(motion)] {
        const Result<MotionSummary> summary = analyseMotion(*motion);
        return summary ? MotionBelt::fromSummary(*summary) : MotionBelt();
    }));
}

void MainWindow::showSelectedRange(int first, int last)
{
    if (first < 0) {
        statusBar()->clearMessage();
        return;
    }
    const double fps = m_playback->fps();
    statusBar()->showMessage(tr("Frames %1–%2 selected (%3 frames, %4 s)")
                                 .arg(first)
                                 .arg(last)
                                 .arg(last - first + 1)
                                 .arg((last - first + 1) / fps, 0, 'f', 2));
}

void MainWindow::closeEvent(QCloseEvent *event)
{
    QSettings().setValue(QStringLiteral("window/geometry"), saveGeometry());
    QSettings().setValue(QStringLiteral("window/state"), saveState());
    event->accept();
}

} // namespace ms
