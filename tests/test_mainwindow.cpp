// The main window as an animator uses it: open a file, play it, see it, survive a bad file.

#include "ClipListView.h"
#include "DatabaseBrowser.h"
#include "FloorPlanView.h"
#include "GlSkeletonView.h"
#include "GlSkeletonViewport.h"
#include "MotionBeltDelegate.h"
#include "MotionBeltWidget.h"
#include "NodeEditor.h"
#include "NodeEditorPanel.h"
#include "NodeItem.h"
#include "OutputTimeline.h"
#include "SkeletonView.h"
#include "SketchCanvas.h"
#include "StoryboardCommands.h"
#include "StoryboardPanel.h"
#include "TestData.h"
#include "TimelineTrack.h"
#include "compose/Character.h"
#include "compose/MotionAlign.h"
#include "compose/RouteBend.h"
#include "database/Catalog.h"
#include "database/MotionDatabase.h"
#include "database/MotionIndexer.h"
#include "graph/AutoComposer.h"
#include "graph/GraphEvaluator.h"
#include "graph/GraphJson.h"
#include "gui/AppSettings.h"
#include "gui/CompositionController.h"
#include "gui/CompositionDocks.h"
#include "gui/ExportDialog.h"
#include "gui/JointMappingDialog.h"
#include "gui/MainWindow.h"
#include "gui/ProjectController.h"
#include "gui/RecentDatabases.h"
#include "gui/SegmentChoiceModel.h"
#include "gui/SettingsDialog.h"
#include "gui/ShortcutsDialog.h"
#include "gui/SketchSearch.h"
#include "humanoid/HumanoidMap.h"
#include "i18n/PhraseBreaks.h"
#include "i18n/Translations.h"
#include "io/BvhWriter.h"
#include "io/MotionFile.h"
#include "models/ClipFilterModel.h"
#include "models/FrameNumbering.h"
#include "models/ModelRoles.h"
#include "models/MotionLibraryModel.h"
#include "models/SearchResultsModel.h"
#include "models/SegmentsModel.h"
#include "motion/ForwardKinematics.h"
#include "motion/Units.h"
#include "playback/Playback.h"
#include "project/ProjectDocument.h"
#include "project/ProjectFile.h"
#include "project/ProjectRecovery.h"
#include "project/Storyboard.h"
#include "sketch/SketchFile.h"

#include <QAbstractButton>
#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QContextMenuEvent>
#include <QDir>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QImage>
#include <QJsonDocument>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QPointer>
#include <QProcess>
#include <QPushButton>
#include <QRegularExpression>
#include <QScopeGuard>
#include <QScrollBar>
#include <QSettings>
#include <QSignalSpy>
#include <QSpinBox>
#include <QStatusBar>
#include <QStyleOptionComboBox>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <QToolButton>
#include <QUndoStack>
#include <QWheelEvent>
#include <QXmlStreamReader>

using namespace ms;

namespace {

// Until the composed motion's graph is evaluated (off the GUI thread, as the window does
// after every edit) and its output announced.
bool settled(MainWindow &window)
{
    const GraphEvaluator *evaluator = window.compositionDocks()->evaluator();
    return QTest::qWaitFor([evaluator] { return !evaluator->isBusy(); }, 20000);
}

// Until the demo sample's two segments (walk, then punch) both have results.
bool bothSegmentsFound(MainWindow &window)
{
    return QTest::qWaitFor(
        [&] {
            return window.segments()->rowCount() == 2 && !window.segments()->results(0).empty() &&
                   !window.segments()->results(1).empty();
        },
        20000);
}

} // namespace

class TestMainWindow : public QObject
{
    Q_OBJECT
private slots:
    void initTestCase();
    void opensAndPlays();
    void badFileKeepsTheCurrentMotion();
    void viewDrawsTheSkeleton();
    void viewFramesTheFigureAndFollowsIt();
    void playbackStopsAtTheEndWithoutLoop();
    void sketchIsSearchedPerSegment();
    void motionBeltFollowsAndScrubsPlayback();
    void browserListsFiltersAndPreviews();
    void droppedFrameBecomesASearchedKeyframe();
    void viewMenuTogglesDocksAndLayoutIsRestored();
    void recentDatabasesListUpdates();
    void lastDatabaseOpensAgainAndAnOldIndexIsRebuilt();
    void settingsPersistAndApply();
    void clipExportsStayOutOfTheLibrary();
    void welcomeSearchesTheSampleOverTheDemo();
    void generateComposesAndExports();
    void aRouteDrawnOnTheFloorPlanIsWalked();
    void theCompositionPlaysOnTheCharacter();
    void jointsOfARigAreMappedByHand();
    void languageSwitchesAtOnce();
    void everyShownTextFollowsTheLanguage();
    void generateFillsTheGraphDocksAndTrimsUndo();
    void aKeyframeDrawnAgainBendsItsWarp();
    void oneUndoWalksBackEveryEditWhateverHasFocus();
    void exportComposedWritesTheComposition();
    void usingAResultBuildsTheGraphAndUndoes();
    void contextMenuAndComposeMenuUseTheClip();
    void sketchEditMarksTheGraphStale();
    void movedDatabaseIsAskedFor();
    void closeAsksToSaveDiscardOrCancel();
    void crashedSessionIsOffered();
    void projectSavesAndOpens();
    void aFreshStartIsUnmodified();
    void anOpenedProjectPlaysItsComposition();
    void aLargeGraphIsEvaluatedWhileTheWindowGoesOn();
    void usedClipIsKeptBeforeAnyComposition();
    void aChoiceStaysWhileItsClipIsFound();
    void killedSessionIsRestored();
    void quitAfterEndsEvenAnOpenDialog();
    void theReadingsComplaintGoesWhenItNoLongerHolds();
    void resultsFollowTheSegmentBeingDrawn();
    void theSegmentChoiceShowsWhole();
    void aGraphEditKeepsThePlayhead();
    void clickingTheChosenClipAgainShowsItAgain();
    void theNodeGraphIsFramedWhenFirstShown();

private:
    // A small Bandai library (every punch, some walks, runs and waves), or empty without data.
    QString bandaiLibrary();
    // Synthetic walks in a folder of their own: a database without the data.
    QString syntheticLibrary();
    QAction *menuAction(const MainWindow &window, const QString &text) const;

    QTemporaryDir m_dir;
    QString m_walk;
    QTemporaryDir m_bandai;
    bool m_bandaiCopied = false;
};

void TestMainWindow::initTestCase()
{
    // Qt's own file dialogs, which the tests can fill in: with a display (CI's Xvfb) Qt would
    // otherwise pick the desktop's native dialog, which is no QFileDialog.
    QCoreApplication::setAttribute(Qt::AA_DontUseNativeDialogs);
    // Settings of this run only: no window layout, database or recent list of an earlier one.
    QSettings::setDefaultFormat(QSettings::IniFormat);
    QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, m_dir.filePath(u"settings"_qs));
    QCoreApplication::setOrganizationName(u"MotionSketchTest"_qs);
    m_walk = m_dir.filePath(u"walk.bvh"_qs);
    QVERIFY(BvhWriter::writeFile(test::syntheticWalk(60, 30), m_walk).ok());
}

void TestMainWindow::opensAndPlays()
{
    MainWindow window;
    window.show();
    QVERIFY(window.openMotion(m_walk));
    QVERIFY(window.motion());
    QCOMPARE(window.motion()->frameCount(), 60);
    QCOMPARE(window.playback()->frameCount(), 60);
    QVERIFY(window.windowTitle().contains(u"walk.bvh"_qs));
    QSignalSpy frames(window.playback(), &Playback::frameChanged);
    window.playback()->play();
    QVERIFY(window.playback()->isPlaying());
    QTRY_VERIFY_WITH_TIMEOUT(frames.count() >= 3, 5000);
    window.playback()->pause();
    QCOMPARE(window.view()->frame(), window.playback()->frame());
}

void TestMainWindow::badFileKeepsTheCurrentMotion()
{
    MainWindow window;
    QVERIFY(window.openMotion(m_walk));
    const QString bad = m_dir.filePath(u"bad.bvh"_qs);
    QFile f(bad);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write("HIERARCHY\nROOT x\n{");
    f.close();
    QVERIFY(!window.openMotion(bad));
    QVERIFY(window.motion());
    QCOMPARE(window.motion()->frameCount(), 60);
}

void TestMainWindow::viewDrawsTheSkeleton()
{
    MainWindow window;
    window.resize(800, 600);
    window.show();
    QVERIFY(window.openMotion(m_walk));
    const QImage empty = [] {
        SkeletonView v;
        v.resize(400, 300);
        return v.grab().toImage();
    }();
    window.view()->resize(400, 300);
    window.view()->frameMotion();
    const QImage image = window.view()->grab().toImage();
    // The head projects inside the view and the picture differs from the empty view there.
    const QPointF head = window.view()->project(Eigen::Vector3d(0, 170, 0));
    QVERIFY(QRectF(0, 0, 400, 300).contains(head));
    int differing = 0;
    for (int y = 0; y < image.height(); y += 2)
        for (int x = 0; x < image.width(); x += 2)
            differing += image.pixel(x, y) != empty.pixel(x, y);
    QVERIFY2(differing > 300, qPrintable(QString::number(differing)));
}

// A walk covers metres; the view shows the walker at a readable size wherever it is in the clip
// (not the whole path with a tiny figure), and the user's zoom stays as it follows.
void TestMainWindow::viewFramesTheFigureAndFollowsIt()
{
    MainWindow window;
    window.resize(1366, 768);
    window.show();
    QVERIFY(window.openMotion(m_walk));
    window.playback()->pause();
    SkeletonViewport *view = window.view();
    const auto seen = [&](int frame) {
        window.playback()->setFrame(frame);
        QRectF box;
        for (const Eigen::Vector3d &p : worldPositions(*window.motion(), frame))
            box |= QRectF(view->project(p), QSizeF(1e-6, 1e-6));
        return box;
    };
    const QRectF inside(QPointF(0, 0), QSizeF(view->size()));
    const QRectF first = seen(0);
    for (int frame : {0, 30, window.motion()->frameCount() - 1}) {
        const QRectF box = seen(frame);
        QVERIFY2(inside.contains(box) && box.height() > 0.5 * view->height() &&
                     std::abs(box.center().x() - first.center().x()) < 0.1 * view->width(),
                 qPrintable(u"frame %1: %2,%3 %4x%5 in %6x%7"_qs.arg(frame)
                                .arg(box.x())
                                .arg(box.y())
                                .arg(box.width())
                                .arg(box.height())
                                .arg(view->width())
                                .arg(view->height())));
    }
    // Zoomed out by the wheel, the figure stays smaller as it walks on.
    QWidget *input = view->focusProxy() ? view->focusProxy() : view;
    const QPointF at(input->width() / 2.0, input->height() / 2.0);
    QWheelEvent wheel(at, input->mapToGlobal(at), {}, {0, -240}, Qt::NoButton, Qt::NoModifier,
                      Qt::NoScrollPhase, false);
    QApplication::sendEvent(input, &wheel);
    const double zoomed = seen(0).height();
    QVERIFY2(zoomed < 0.9 * first.height(), qPrintable(QString::number(zoomed)));
    const QRectF later = seen(window.motion()->frameCount() - 1);
    QVERIFY2(std::abs(later.height() - zoomed) < 0.15 * zoomed && inside.contains(later),
             qPrintable(QString::number(later.height())));
}

void TestMainWindow::playbackStopsAtTheEndWithoutLoop()
{
    Playback playback;
    playback.setClip(10, 100);
    playback.setLoop(false);
    playback.setSpeed(2);
    playback.play();
    QTRY_VERIFY_WITH_TIMEOUT(!playback.isPlaying(), 3000);
    QCOMPARE(playback.frame(), 9);
    playback.stepForward();
    QCOMPARE(playback.frame(), 9);
    playback.setLoop(true);
    playback.stepForward();
    QCOMPARE(playback.frame(), 0);
    playback.stepBackward();
    QCOMPARE(playback.frame(), 9);
}

// The paper's scenario in the window: a storyboard of a walk, then a punch, in two segments,
// searched as the window searches (in the background, a list per segment, Motion Belts).
void TestMainWindow::sketchIsSearchedPerSegment()
{
    const QString library = bandaiLibrary();
    MS_REQUIRE_DATA(library);
    MainWindow window;
    window.show();
    QVERIFY(window.openDatabase(library));
    QVERIFY(window.openSketch(
        QStringLiteral(MOTIONSKETCH_SOURCE_DIR "/tests/data/sketches/walk_then_punch.json")));
    QCOMPARE(window.storyboard()->sketch().keyframes.size(), size_t(5));
    QCOMPARE(window.storyboard()->sketch().segments,
             (std::vector<std::vector<int>>{{0, 1, 2}, {3, 4}}));
    QTRY_COMPARE_WITH_TIMEOUT(window.sketchSearch()->segmentCount(), 2, 10000);
    QComboBox *segments = window.segmentChoice();
    QCOMPARE(segments->count(), 2);
    SearchResultsModel *results = window.resultsModel();
    QCOMPARE(window.results()->model(), results);
    QTRY_VERIFY_WITH_TIMEOUT(results->rowCount() > 0, 20000);
    QVERIFY(results->index(0, 0).data(BeltRole).canConvert<MotionBelt>());
    // Built off the UI thread; a placeholder until then.
    QTRY_VERIFY(!results->index(0, 0).data(BeltRole).value<MotionBelt>().poses.empty());
    const MotionBelt belt = results->index(0, 0).data(BeltRole).value<MotionBelt>();
    QVERIFY(!belt.poses.empty() && belt.poses.size() == belt.frames.size());
    QVERIFY(belt.spanStart >= 0 && belt.spanEnd >= belt.spanStart &&
            belt.spanEnd < belt.frameCount);
    const QString walkTop = results->index(0, 0).data(SummaryRole).toString();
    qInfo("segment 1, first result: %s", qPrintable(walkTop.section(u'\n', 0, 0)));
    QVERIFY2(walkTop.contains(u"_walk_"_qs) || walkTop.contains(u"_run_"_qs), qPrintable(walkTop));
    segments->setCurrentIndex(1);
    QTRY_VERIFY_WITH_TIMEOUT(results->rowCount() > 0 &&
                                 results->index(0, 0).data(SummaryRole).toString() != walkTop,
                             20000);
    const QString punchTop = results->index(0, SearchResultsModel::Name).data().toString();
    qInfo("segment 2, first result: %s", qPrintable(punchTop.section(u'\n', 0, 0)));
    QVERIFY2(punchTop.contains(u"_punch_"_qs), qPrintable(punchTop));
    // Each segment's entry in the list the box opens says how many clips match and names the
    // best, so that segment 2's results are seen without choosing it...
    for (int segment = 0; segment < 2; ++segment) {
        QTRY_VERIFY_WITH_TIMEOUT(!window.segments()->results(segment).empty(), 20000);
        const std::vector<SearchResult> &found = window.segments()->results(segment);
        const QString best =
            QFileInfo(window.database()->motion(found.front().motion).path).completeBaseName();
        const QString text =
            segments->itemData(segment, SegmentChoiceModel::kWithBestRole).toString();
        QVERIFY2(text.contains(best) && text.contains(QString::number(found.size())),
                 qPrintable(text));
    }
    // ...and choosing a keyframe in the storyboard shows its segment's results.
    segments->setCurrentIndex(0);
    window.storyboard()->setCurrentKeyframe(3);
    QCOMPARE(segments->currentIndex(), 1);
    QCOMPARE(results->index(0, SearchResultsModel::Name).data().toString(), punchTop);
    window.storyboard()->setCurrentKeyframe(1);
    QCOMPARE(segments->currentIndex(), 0);
    window.storyboard()->setCurrentKeyframe(4);
    QCOMPARE(segments->currentIndex(), 1);
    // Choosing a result plays its matched span.
    window.results()->setCurrentIndex(results->index(0, 0));
    QVERIFY(window.motion());
    QVERIFY(window.playback()->isPlaying());
    QCOMPARE(window.playback()->frame(), results->result(0).startFrame);
    QCOMPARE(window.motionBelt()->belt().spanStart, results->result(0).startFrame);
}

// The opened clip's Motion Belt: its keyframes arrive from the worker, its playhead is the
// player's both ways, and a selected range is reported in the status bar.
void TestMainWindow::motionBeltFollowsAndScrubsPlayback()
{
    MainWindow window;
    window.resize(1000, 700);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QVERIFY(window.openMotion(m_walk));
    MotionBeltWidget *belt = window.motionBelt();
    QVERIFY(belt && belt->isVisible());
    QTRY_COMPARE_WITH_TIMEOUT(belt->frameCount(), 60, 5000);
    QVERIFY(belt->belt().frames.size() >= 2);
    QCOMPARE(belt->belt().frames.front(), 0);
    window.playback()->setFrame(30);
    QCOMPARE(belt->playhead(), 30);
    const int ruler = belt->rulerRect().center().y();
    QTest::mouseClick(belt, Qt::LeftButton, {}, QPoint(int(belt->xForFrame(12)), ruler));
    QCOMPARE(window.playback()->frame(), 12);
    QCOMPARE(window.view()->frame(), 12);
    belt->setFocus();
    QTest::keyClick(belt, Qt::Key_Right);
    QCOMPARE(window.playback()->frame(), 13);
    const int strip = belt->stripRect().center().y();
    QTest::mousePress(belt, Qt::LeftButton, {}, QPoint(int(belt->xForFrame(20)), strip));
    QTest::mouseMove(belt, QPoint(int(belt->xForFrame(35)), strip));
    QTest::mouseRelease(belt, Qt::LeftButton, {}, QPoint(int(belt->xForFrame(40)), strip));
    QVERIFY2(window.statusBar()->currentMessage().contains(u"20–40"_qs),
             qPrintable(window.statusBar()->currentMessage()));
    // Playing moves the playhead.
    QSignalSpy frames(window.playback(), &Playback::frameChanged);
    window.playback()->play();
    QTRY_VERIFY_WITH_TIMEOUT(frames.count() >= 3, 5000);
    window.playback()->pause();
    QCOMPARE(belt->playhead(), window.playback()->frame());
}

QString TestMainWindow::bandaiLibrary()
{
    const QStringList bandai = test::bandaiFiles();
    if (bandai.isEmpty())
        return {};
    if (!m_bandaiCopied) {
        int copied = 0;
        for (const QString &file : bandai) {
            const QString name = QFileInfo(file).fileName();
            const bool wanted = name.contains(u"_punch_"_qs) ||
                                (name.startsWith(u"dataset-2_walk_"_qs) && copied % 3 == 0) ||
                                (name.startsWith(u"dataset-2_run_"_qs) && copied % 3 == 1) ||
                                name.startsWith(u"dataset-2_wave-both-hands_"_qs);
            ++copied;
            if (wanted && !QFile::copy(file, m_bandai.filePath(name)))
                return {};
        }
        m_bandaiCopied = true;
    }
    return m_bandai.path();
}

QString TestMainWindow::syntheticLibrary()
{
    const QString folder = m_dir.filePath(u"synthetic-library"_qs);
    QDir().mkpath(folder);
    for (int frames : {40, 60, 90})
        BvhWriter::writeFile(test::syntheticWalk(frames, 30),
                             folder + u"/walk_%1.bvh"_qs.arg(frames));
    return folder;
}

QAction *TestMainWindow::menuAction(const MainWindow &window, const QString &text) const
{
    // The menus' first: the node graph's palette has an Undo of its own.
    for (QAction *menu : window.menuBar()->actions())
        if (menu->menu())
            for (QAction *action : menu->menu()->actions())
                if (action->text().remove(u'&') == text)
                    return action;
    for (QAction *action : window.findChildren<QAction *>())
        if (action->text().remove(u'&') == text)
            return action;
    return nullptr;
}

// Every clip of the database in the browser, filtered by what is typed, sorted; choosing one
// shows it in the 3D view and the belt dock.
void TestMainWindow::browserListsFiltersAndPreviews()
{
    const QString library = bandaiLibrary();
    MS_REQUIRE_DATA(library);
    MainWindow window;
    window.resize(1366, 768);
    window.show();
    QVERIFY(window.openDatabase(library));
    const MotionDatabase *db = window.database();
    QVERIFY(db && db->motionCount() > 10);
    DatabaseBrowser *browser = window.browser();
    ClipFilterModel *proxy = browser->proxy();
    QCOMPARE(proxy->rowCount(), db->motionCount());
    // Sorted by name by default.
    for (int r = 1; r < proxy->rowCount(); ++r)
        QVERIFY(proxy->index(r - 1, 0).data().toString().toLower() <=
                proxy->index(r, 0).data().toString().toLower());
    int punches = 0;
    for (const DatabaseMotion &m : db->motions())
        punches += m.path.contains(u"punch"_qs);
    QVERIFY(punches > 0 && punches < db->motionCount());
    QTest::keyClicks(browser->filterField(), u"punch"_qs);
    QCOMPARE(proxy->rowCount(), punches);
    browser->sortBy(2 /* duration */, Qt::DescendingOrder);
    for (int r = 1; r < proxy->rowCount(); ++r)
        QVERIFY(proxy->index(r - 1, 2).data(SortRole).toDouble() >=
                proxy->index(r, 2).data(SortRole).toDouble());
    // Rows are tall enough for their belt.
    const QModelIndex first = proxy->index(0, 0);
    QVERIFY(browser->view()->visualRect(first).height() >
            browser->view()->beltDelegate()->beltHeight());

    const int motion = first.data(MotionIndexRole).toInt();
    const DatabaseMotion &clip = db->motion(motion);
    browser->view()->setCurrentIndex(first);
    QVERIFY(window.motion());
    QCOMPARE(window.motion()->frameCount(), clip.frames);
    QCOMPARE(window.motionBelt()->belt().frames, clip.keyframes);
    QCOMPARE(window.motionBelt()->belt().spanStart, -1);
    QVERIFY(window.playback()->isPlaying());
    QVERIFY(window.windowTitle().contains(QFileInfo(clip.path).fileName()));
    // The belt dock offers the clip's frames to drag: a thumbnail's is its key pose.
    MotionBeltWidget *belt = window.motionBelt();
    QTRY_VERIFY(belt->thumbnailRect(0).isValid());
    int shown = int(clip.keyframes.size()) - 1; // a thumbnail shown at this zoom, not the first
    while (shown > 0 && !belt->thumbnailRect(shown).isValid())
        --shown;
    QVERIFY(shown > 0);
    const std::optional<FrameReference> dragged =
        belt->frameReferenceAt(belt->thumbnailRect(shown).center());
    QVERIFY(dragged);
    QCOMPARE(dragged->frame, clip.keyframes[size_t(shown)]);
    QCOMPARE(dragged->motion, clip.path);
    QCOMPARE(dragged->database, db->folder());
    // So does the browser's row: the key pose drawn nearest the cursor (once its belt is built).
    QTRY_VERIFY(!first.data(BeltRole).value<MotionBelt>().poses.empty());
    const QRectF area =
        browser->view()->beltDelegate()->beltArea(browser->view()->visualRect(first));
    const int k = int(clip.keyframes.size()) - 1;
    const double x = area.left() + area.width() * clip.keyframes[size_t(k)] / (clip.frames - 1);
    const std::optional<FrameReference> fromRow =
        browser->view()->frameAt(QPoint(int(x) - 1, int(area.center().y())));
    QVERIFY(fromRow);
    QCOMPARE(fromRow->frame, clip.keyframes[size_t(k)]);
    browser->filterField()->clear();
    QCOMPARE(proxy->rowCount(), db->motionCount());
}

// Query by example: a frame dropped on the storyboard becomes a keyframe drawn as its stick
// figure, with its joints placed, and is searched; its own clip is found.
void TestMainWindow::droppedFrameBecomesASearchedKeyframe()
{
    const QString library = bandaiLibrary();
    MS_REQUIRE_DATA(library);
    MainWindow window;
    window.show();
    QVERIFY(window.openDatabase(library));
    const MotionDatabase *db = window.database();
    int punch = -1;
    for (int m = 0; m < db->motionCount() && punch < 0; ++m)
        if (db->motion(m).path.contains(u"_punch_"_qs) && db->motion(m).keyframes.size() > 6)
            punch = m;
    QVERIFY(punch >= 0);
    const DatabaseMotion &clip = db->motion(punch);
    const int frame = clip.keyframes[clip.keyframes.size() / 2];
    StoryboardPanel *storyboard = window.storyboard();
    QCOMPARE(storyboard->sketch().keyframes.size(), size_t(1));

    std::unique_ptr<QMimeData> mime(FrameReference{db->folder(), clip.path, 0, frame}.toMimeData());
    const QPoint at = storyboard->canvas()->geometry().center();
    QDragEnterEvent enter(at, Qt::CopyAction, mime.get(), Qt::LeftButton, Qt::NoModifier);
    QCoreApplication::sendEvent(storyboard, &enter);
    QVERIFY(enter.isAccepted());
    QDropEvent drop(at, Qt::CopyAction, mime.get(), Qt::LeftButton, Qt::NoModifier);
    QCoreApplication::sendEvent(storyboard, &drop);
    QVERIFY(drop.isAccepted());
    // The empty first keyframe takes it.
    QCOMPARE(storyboard->sketch().keyframes.size(), size_t(1));
    const SketchKeyframe &keyframe = storyboard->sketch().keyframes.front();
    QVERIFY(keyframe.joints);
    QVERIFY(!keyframe.strokes.empty());
    QVERIFY(storyboard->canvas()->shownJoints());
    QTRY_VERIFY_WITH_TIMEOUT(window.resultsModel()->rowCount() > 0, 20000);
    bool found = false;
    for (const SearchResult &r : window.resultsModel()->results())
        found = found || r.motion == punch;
    QVERIFY2(found, qPrintable(window.resultsModel()->index(0, 1).data().toString()));
    QVERIFY(window.resultsModel()->index(0, 1).data().toString().contains(u"punch"_qs));

    // A drop on a drawn keyframe adds one; it is undone as one step.
    // (Qt delivers a drop to the widget that accepted the drag's entry.)
    QDragEnterEvent again(at, Qt::CopyAction, mime.get(), Qt::LeftButton, Qt::NoModifier);
    QCoreApplication::sendEvent(storyboard, &again);
    QDropEvent second(at, Qt::CopyAction, mime.get(), Qt::LeftButton, Qt::NoModifier);
    QCoreApplication::sendEvent(storyboard, &second);
    QVERIFY(second.isAccepted());
    QCOMPARE(storyboard->sketch().keyframes.size(), size_t(2));
    QCOMPARE(storyboard->currentKeyframe(), 1);
    QVERIFY(storyboard->sketch().keyframes[1].joints);
    storyboard->undoStack()->undo(); // the keyframe and its drawing, gone together
    QCOMPARE(storyboard->sketch().keyframes.size(), size_t(1));
    storyboard->undoStack()->redo();
    QCOMPARE(storyboard->sketch().keyframes.size(), size_t(2));
    QCOMPARE(storyboard->currentKeyframe(), 1);
    QVERIFY(storyboard->canvas()->keyframe().joints);
    // Other mime data is refused.
    QMimeData text;
    text.setText(u"hello"_qs);
    QDragEnterEvent refused(at, Qt::CopyAction, &text, Qt::LeftButton, Qt::NoModifier);
    refused.ignore();
    QCoreApplication::sendEvent(storyboard, &refused);
    QVERIFY(!refused.isAccepted());
    // "Use This Pose as Keyframe" does the same; a frame between key poses is read from the file.
    QVERIFY(window.usePose({db->folder(), clip.path, 0, frame + 1}));
    QCOMPARE(storyboard->sketch().keyframes.size(), size_t(3));
    window.hide(); // a visible window asks with a message box
    QVERIFY(!window.usePose({db->folder(), u"gone.bvh"_qs, 0, 0}));
    QVERIFY2(window.statusBar()->currentMessage().contains(u"gone.bvh"_qs),
             qPrintable(window.statusBar()->currentMessage()));
    QCOMPARE(storyboard->sketch().keyframes.size(), size_t(3));
}

void TestMainWindow::viewMenuTogglesDocksAndLayoutIsRestored()
{
    QDockWidget *belt = nullptr;
    {
        MainWindow window;
        window.resize(1366, 768);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        const QList<QDockWidget *> docks = window.findChildren<QDockWidget *>();
        QCOMPARE(docks.size(), 7);
        const QList<QAction *> listed = window.viewMenu()->actions();
        for (QDockWidget *dock : docks) {
            QVERIFY2(listed.contains(dock->toggleViewAction()), qPrintable(dock->windowTitle()));
            QVERIFY(!dock->toggleViewAction()->shortcut().isEmpty());
            if (dock->objectName() == u"motionBelt"_qs)
                belt = dock;
        }
        QVERIFY(belt && belt->isVisible());
        belt->toggleViewAction()->trigger();
        QVERIFY(!belt->isVisible());
        window.resetLayout();
        QVERIFY(belt->isVisible());
        // Hidden when the window closes: hidden when it opens again.
        belt->toggleViewAction()->trigger();
        QVERIFY(window.close());
    }
    MainWindow again;
    again.show();
    QDockWidget *restored = again.findChild<QDockWidget *>(u"motionBelt"_qs);
    QVERIFY(restored && !restored->isVisible());
    QVERIFY(!restored->toggleViewAction()->isChecked());
    again.resetLayout();
    QVERIFY(restored->isVisible());
    again.close();

    // The common commands have their keys, and Help lists them.
    QCOMPARE(menuAction(again, u"Play / Pause"_qs)->shortcut(), QKeySequence(Qt::Key_Space));
    QCOMPARE(menuAction(again, u"Undo"_qs)->shortcut(), QKeySequence(QKeySequence::Undo));
    QVERIFY(!menuAction(again, u"New Keyframe"_qs)->shortcut().isEmpty());
    QVERIFY(!menuAction(again, u"Next Keyframe"_qs)->shortcut().isEmpty());
    QVERIFY(!menuAction(again, u"Open Database…"_qs)->shortcut().isEmpty());
    QVERIFY(menuAction(again, u"Keyboard Shortcuts"_qs));
    QVERIFY(menuAction(again, u"About MotionSketch"_qs));
    ShortcutsDialog shortcuts(again.menuBar());
    QList<QTableWidgetItem *> play =
        shortcuts.table()->findItems(u"Play / Pause"_qs, Qt::MatchExactly);
    QCOMPARE(play.size(), 1);
    QCOMPARE(shortcuts.table()->item(play.front()->row(), 2)->text(),
             QKeySequence(Qt::Key_Space).toString(QKeySequence::NativeText));
    // Next keyframe moves through the storyboard.
    again.storyboard()->addKeyframe();
    again.storyboard()->setCurrentKeyframe(0);
    menuAction(again, u"Next Keyframe"_qs)->trigger();
    QCOMPARE(again.storyboard()->currentKeyframe(), 1);
    menuAction(again, u"Previous Keyframe"_qs)->trigger();
    QCOMPARE(again.storyboard()->currentKeyframe(), 0);
}

void TestMainWindow::recentDatabasesListUpdates()
{
    RecentDatabases::clear();
    MainWindow window;
    window.show();
    const QString library = syntheticLibrary();
    QVERIFY(window.openDatabase(library));
    QCOMPARE(window.library()->rowCount(), 3);
    QCOMPARE(RecentDatabases::list(), QStringList{QDir(library).absolutePath()});
    // A folder that went away is greyed and can be removed.
    const QString gone = m_dir.filePath(u"gone-library"_qs);
    RecentDatabases::add(gone);
    emit window.recentDatabasesMenu()->aboutToShow();
    QAction *present = nullptr, *missing = nullptr, *removeMissing = nullptr;
    for (QAction *a : window.recentDatabasesMenu()->actions()) {
        if (a->text() == QDir::toNativeSeparators(QDir(library).absolutePath()))
            present = a;
        else if (a->text().contains(u"gone-library"_qs))
            missing = a;
        else if (a->text() == u"Remove Missing Folders"_qs)
            removeMissing = a;
    }
    QVERIFY(present && missing && removeMissing);
    QVERIFY(present->isEnabled());
    QVERIFY(!missing->isEnabled());
    QVERIFY(missing->text().contains(u"missing"_qs));
    QCOMPARE(window.recentDatabasesMenu()->actions().indexOf(missing), 0); // newest first
    removeMissing->trigger();
    QCOMPARE(RecentDatabases::list(), QStringList{QDir(library).absolutePath()});
    // At most eight, newest first; reopening one moves it to the front.
    for (int i = 0; i < 10; ++i)
        RecentDatabases::add(m_dir.filePath(u"db%1"_qs.arg(i)));
    QCOMPARE(RecentDatabases::list().size(), RecentDatabases::kMax);
    QCOMPARE(RecentDatabases::list().front(), m_dir.filePath(u"db9"_qs));
    QVERIFY(!RecentDatabases::list().contains(QDir(library).absolutePath()));
    QVERIFY(window.openDatabase(library));
    QCOMPARE(RecentDatabases::list().front(), QDir(library).absolutePath());
    QCOMPARE(RecentDatabases::list().size(), RecentDatabases::kMax);
    // Opening the other database resets the browser to it.
    const QString bandai = bandaiLibrary();
    if (!bandai.isEmpty()) {
        QVERIFY(window.openDatabase(bandai));
        QCOMPARE(window.library()->rowCount(), window.database()->motionCount());
        QVERIFY(window.library()->rowCount() != 3);
    }
}

// File ▸ Export Motion on a clip of the library suggests a folder outside the whole library,
// even when the last export went to its root and the clip lies in a folder of it.
void TestMainWindow::clipExportsStayOutOfTheLibrary()
{
    const QString library = m_dir.filePath(u"nested"_qs);
    QVERIFY(QDir().mkpath(library + u"/takes"_qs));
    QVERIFY(
        BvhWriter::writeFile(test::syntheticWalk(40, 30), library + u"/takes/walk_40.bvh"_qs).ok());
    MainWindow window;
    window.show();
    QVERIFY(window.openDatabase(library));
    window.previewClip(0);
    QVERIFY(window.viewer()->path().endsWith(u"takes/walk_40.bvh"_qs));
    ExportDialog::rememberPlace(library + u"/last.bvh"_qs);
    const QString suggested = window.viewer()->suggestedExportPath();
    QVERIFY2(!suggested.startsWith(QDir(library).absolutePath()), qPrintable(suggested));
    QVERIFY2(suggested.endsWith(u"walk_40_export.bvh"_qs), qPrintable(suggested));
}

void TestMainWindow::settingsPersistAndApply()
{
    {
        SettingsDialog dialog;
        QCOMPARE(dialog.topField()->value(), AppSettings::kDefaultSearchTop);
        QCOMPARE(dialog.frameBaseField()->currentData().toInt(), 0);
        dialog.topField()->setValue(7);
        dialog.beltHeightField()->setValue(96);
        dialog.frameBaseField()->setCurrentIndex(1);
        dialog.accept();
    }
    QCOMPARE(AppSettings::searchTop(), 7);
    QCOMPARE(AppSettings::beltHeight(), 96);
    QCOMPARE(AppSettings::frameBase(), 1);
    {
        MainWindow window;
        window.show();
        QCOMPARE(window.sketchSearch()->top(), 7);
        QCOMPARE(window.results()->beltDelegate()->beltHeight(), 96);
        QCOMPARE(window.browser()->view()->beltDelegate()->beltHeight(), 96);
        QCOMPARE(FrameNumbering::base(), 1);
        QVERIFY(window.openMotion(m_walk));
        window.playback()->setFrame(0);
        bool counted = false; // the transport bar counts from 1 now: "1 / 60"
        for (QLabel *label : window.findChildren<QLabel *>())
            counted = counted || label->text().startsWith(u"1 / 60"_qs);
        QVERIFY(counted);
        SettingsDialog back(&window);
        QCOMPARE(back.topField()->value(), 7);
        QCOMPARE(back.frameBaseField()->currentData().toInt(), 1);
        back.topField()->setValue(AppSettings::kDefaultSearchTop);
        back.beltHeightField()->setValue(AppSettings::kDefaultBeltHeight);
        back.frameBaseField()->setCurrentIndex(0);
        back.accept();
        window.applySettings();
        QCOMPARE(FrameNumbering::base(), 0);
        counted = false;
        for (QLabel *label : window.findChildren<QLabel *>())
            counted = counted || label->text().startsWith(u"0 / 59"_qs);
        QVERIFY(counted);
    }
}

// The first minute of a new user: the demo library opens, the sample sketch is searched
// over it and the first result plays, with no data of their own.
void TestMainWindow::welcomeSearchesTheSampleOverTheDemo()
{
    MainWindow window;
    window.show();
    QVERIFY(window.openDemo(true));
    QVERIFY(window.database());
    QCOMPARE(window.database()->motionCount(), 24);
    QCOMPARE(window.storyboard()->sketch().keyframes.size(), size_t(5));
    QTRY_VERIFY_WITH_TIMEOUT(window.motion() && window.playback()->isPlaying(), 20000);
    const QString first = window.resultsModel()->index(0, 0).data(SummaryRole).toString();
    QVERIFY2(first.contains(u"[walk]"_qs), qPrintable(first));
    QCOMPARE(window.results()->currentIndex().row(), 0);
    QVERIFY(!MainWindow::isFirstStart()); // the next start reopens the demo library
}

// The paper's scenario in the window: the sample's walk then punch searched over the demo
// library, Compose ▸ Generate blends a walk into a punch (or the clip the user chose), and the
// exported BVH reads back with every frame.
void TestMainWindow::generateComposesAndExports()
{
    MainWindow window;
    window.show();
    QVERIFY(window.openDemo(true));
    QVERIFY(bothSegmentsFound(window));
    QVERIFY(window.generate());
    QVERIFY(settled(window));
    const Composition *c = window.composition();
    QVERIFY(c);
    QCOMPARE(int(c->segments.size()), 2);
    QCOMPARE(c->segments[0].label, u"walk"_qs);
    QCOMPARE(c->segments[1].label, u"punch"_qs);
    QVERIFY(window.motion());
    QCOMPARE(window.motion()->frameCount(), c->motion->motion.frameCount());
    QVERIFY(window.playback()->isPlaying());
    // Using another walk for segment 1 makes it the one composed.
    const std::vector<SearchResult> walks = window.segments()->results(0);
    QVERIFY(walks.size() > 1);
    QVERIFY(window.composer()->useResult(0, 1));
    QVERIFY(settled(window));
    QCOMPARE(window.composition()->segments[0].result.motion, walks[1].motion);
    QCOMPARE(window.composition()->segments[0].candidate, 1);
    // And what File ▸ Export writes reads back.
    const QString path = m_dir.filePath(u"composed.bvh"_qs);
    QVERIFY(MotionFile::save(*window.motion(), path).ok());
    const Result<Motion> back = MotionFile::loadFirst(path);
    QVERIFY2(back.ok(), qPrintable(back.error()));
    QCOMPARE(back->frameCount(), window.motion()->frameCount());
}

// Issue 25 in the window: a route dragged on the Floor Plan and the punch pinned near its end
// by a click, both undoable; Generate walks the composition along it (walking on past its
// clip's end), and the plan draws where the pelvis went.
void TestMainWindow::aRouteDrawnOnTheFloorPlanIsWalked()
{
    MainWindow window;
    window.show();
    QVERIFY(window.openDemo(true));
    QVERIFY(bothSegmentsFound(window));
    auto *dock = window.findChild<QDockWidget *>(u"floorPlan"_qs);
    QVERIFY(dock);
    dock->show();
    dock->raise();
    FloorPlanView *plan = window.floorPlan();
    QTRY_VERIFY(plan->isVisible() && plan->width() > 100);
    const Storyboard *board = window.document()->storyboard();
    QVERIFY(board->sketch().path.empty());

    // Dragged from (0, 0) to (10, 0), as a hand does, a point at a time.
    QTest::mousePress(plan, Qt::LeftButton, {}, plan->toScreen({0, 0}).toPoint());
    for (int i = 1; i <= 40; ++i) {
        QMouseEvent move(QEvent::MouseMove, plan->toScreen({0.25 * i, 0}),
                         plan->mapToGlobal(plan->toScreen({0.25 * i, 0})), Qt::NoButton,
                         Qt::LeftButton, {});
        QCoreApplication::sendEvent(plan, &move);
    }
    QTest::mouseRelease(plan, Qt::LeftButton, {}, plan->toScreen({10, 0}).toPoint());
    const FloorRoute drawn = board->sketch().path.points;
    QVERIFY(drawn.size() >= 2);
    // The route is no query: drawing it searched nothing again.
    QSignalSpy searched(window.sketchSearch(), &SketchSearch::resultsReady);
    QTest::qWait(300);
    QCOMPARE(searched.count(), 0);
    qInfo("drawn: %zu points, %.2f m", drawn.size(), RouteBend::lengthOf(drawn));
    QVERIFY(drawn.front().norm() < 0.3 && (drawn.back() - Eigen::Vector2d(10, 0)).norm() < 0.3);
    QVERIFY(std::abs(RouteBend::lengthOf(drawn) - 10) < 0.5);

    // The punch (the last keyframe) pinned by a click near the route's end.
    const int punch = board->size() - 1;
    window.storyboard()->setCurrentKeyframe(punch);
    QTest::mouseClick(plan, Qt::LeftButton, {},
                      plan->toScreen(RouteBend::pointAt(drawn, 8.5)).toPoint());
    QCOMPARE(board->sketch().path.pins.size(), size_t(1));
    QCOMPARE(board->sketch().path.pins[0].keyframe, punch);
    const double at = board->sketch().path.pins[0].at;
    QVERIFY2(std::abs(at * RouteBend::lengthOf(drawn) - 8.5) < 0.3,
             qPrintable(QString::number(at)));
    // Both on the document's one history.
    QUndoStack *history = window.compositionDocks()->undoStack();
    history->undo();
    QVERIFY(board->sketch().path.pins.empty());
    history->undo();
    QVERIFY(board->sketch().path.empty());
    history->redo();
    history->redo();
    QCOMPARE(board->sketch().path.points, drawn);
    QCOMPARE(board->sketch().path.pins.size(), size_t(1));
    // A click on the keyframe's own pin takes it off; undone, it is back.
    QTest::mouseClick(plan, Qt::LeftButton, {},
                      plan->toScreen(RouteBend::pointAt(drawn, at * 10)).toPoint());
    QVERIFY(board->sketch().path.pins.empty());
    history->undo();
    QCOMPARE(board->sketch().path.pins.size(), size_t(1));

    QVERIFY(window.generate());
    QVERIFY(settled(window));
    const Composition *c = window.composition();
    QVERIFY(c && c->routeNode > 0);
    const Motion &walked = *window.motion();
    const RouteBend::Deviation d = RouteBend::deviation(walked, drawn);
    int punchFrame = -1;
    for (const PlacedKeyframe &k : c->motion->keyFrames)
        if (k.keyframe == punch)
            punchFrame = k.frame;
    const double fromPin =
        RouteBend::distanceFromPin(walked, punchFrame, drawn, at * RouteBend::lengthOf(drawn));
    const Eigen::Vector3d start =
        PlacementReader(walked).at(walked, 0).position * lengthUnitOf(walked).meters;
    qInfo("starts %.2f m from the route's start, walks %.1f m of it at %.3f m rms; the punch "
          "%.2f m from its pin",
          Eigen::Vector2d(start.x(), start.z()).norm(), d.reached, d.rms, fromPin);
    // From the route's start, walking on past its clip's end (it travels 5 m) to the punch at
    // its pin.
    QVERIFY(Eigen::Vector2d(start.x(), start.z()).norm() < 0.2);
    QVERIFY(d.reached >= 8.3 && d.rms <= 0.15 && d.most <= 0.4);
    QVERIFY(punchFrame >= 0 && fromPin <= 0.2);
    QVERIFY(!c->motion->notes.filter(u"the walk goes on"_qs).isEmpty());
    QCOMPARE(int(plan->walkedPath().size()), walked.frameCount());
    // And on the 3D view's floor, in the motion's own units.
    if (auto *gl = qobject_cast<GlSkeletonViewport *>(window.view())) {
        const std::vector<Eigen::Vector2d> &shown = gl->glView()->floorRoute();
        QCOMPARE(shown.size(), drawn.size());
        QVERIFY((shown.back() * lengthUnitOf(walked).meters - drawn.back()).norm() < 1e-9);
        if (qEnvironmentVariableIsSet("MOTIONSKETCH_SCREENSHOTS"))
            window.grab().save(qEnvironmentVariable("MOTIONSKETCH_SCREENSHOTS") +
                               u"/floor-plan.png"_qs);
    }
}

// File ▸ Character: the composition is put on the chosen rig (its skeleton in the 3D view and
// in the file), the project keeps it, and Export writes it with the options chosen, opening
// outside the motion database.
void TestMainWindow::theCompositionPlaysOnTheCharacter()
{
    MainWindow window;
    window.show();
    QVERIFY(window.openDemo(true));
    QVERIFY(bothSegmentsFound(window));
    QVERIFY(window.generate());
    QVERIFY(settled(window));
    const int ownJoints = window.motion()->jointCount();
    // A rig of other names, proportions and joint count than the demo's puppet.
    const QString rigPath = m_dir.filePath(u"hero_rig.bvh"_qs);
    QVERIFY(MotionFile::save(test::syntheticWalk(2), rigPath).ok());
    const Result<Character> rig = Character::load(rigPath);
    QVERIFY2(rig.ok(), qPrintable(rig.error()));
    QVERIFY(rig->rig().jointCount() != ownJoints);
    CompositionDocks *docks = window.compositionDocks();
    // As File ▸ Character… and Recent Characters do, and kept among the recent ones.
    docks->useCharacter(rigPath);
    QVERIFY(settled(window));
    QCOMPARE(CompositionDocks::recentCharacters().list().value(0),
             QFileInfo(rigPath).absoluteFilePath());
    // The graph there plays on the character at once, and so does the next Generate.
    QTRY_COMPARE(window.motion()->jointCount(), rig->rig().jointCount());
    QVERIFY(window.generate());
    QVERIFY(settled(window));
    QCOMPARE(window.motion()->skeleton().signature(), rig->rig().skeleton().signature());
    QCOMPARE(window.projects()->project().character().file, QFileInfo(rigPath).absoluteFilePath());

    ExportOptions inPlace;
    inPlace.root = RootMotion::InPlace;
    const QString out = m_dir.filePath(u"hero.glb"_qs);
    QVERIFY(docks->writeOutput(out, inPlace).ok());
    const Result<Motion> back = MotionFile::loadFirst(out);
    QVERIFY2(back.ok(), qPrintable(back.error()));
    QCOMPARE(back->jointCount(), rig->rig().jointCount());
    const HumanoidMap map = *HumanoidMap::detect(*back);
    const Eigen::Vector3d start = worldPositions(*back, 0)[map.joint(StickJoint::Pelvis)];
    for (int f = 0; f < back->frameCount(); f += 5) {
        Eigen::Vector3d d = worldPositions(*back, f)[map.joint(StickJoint::Pelvis)] - start;
        QVERIFY(std::hypot(d.x(), d.z()) < 0.01);
    }
    // The export dialog opens in the last export folder, never inside the database.
    ExportDialog::remember(inPlace, window.database()->folder() + u"/x.fbx"_qs);
    const QString folder = ExportDialog::lastFolder(window.database()->folder());
    QVERIFY2(!folder.startsWith(window.database()->folder()), qPrintable(folder));
    ExportDialog::remember(inPlace, out);
    QCOMPARE(ExportDialog::lastFolder(window.database()->folder()), m_dir.path());
    QVERIFY(ExportDialog::lastOptions() == inPlace);
    // ... with the name suggested in the format last written (hero.glb: a .glb again).
    QCOMPARE(ExportDialog::suggestedPath(window.database()->folder(), u"composed.fbx"_qs),
             QDir(m_dir.path()).filePath(u"composed.glb"_qs));

    // No character: the clips' own skeleton again.
    docks->setCharacter({});
    QVERIFY(settled(window));
    QTRY_COMPARE(window.motion()->jointCount(), ownJoints);
    QVERIFY(window.projects()->project().character().isEmpty());
}

// The joint mapping dialog: what the user chooses is saved beside the rig and is the map the
// rig is used with from then on; a choice left out is refused with the reason.
void TestMainWindow::jointsOfARigAreMappedByHand()
{
    Motion rig = test::syntheticWalk(2);
    const QStringList canonical = HumanoidMap::detect(rig)->jointNames(rig.skeleton());
    // Names that say nothing.
    QStringList chosen;
    for (int j = 0; j < rig.jointCount(); ++j)
        rig.skeleton().joint(j).name = QStringLiteral("bone%1").arg(j);
    for (const QString &name : canonical)
        chosen << QStringLiteral("bone%1").arg(test::syntheticWalk(2).skeleton().indexOf(name));
    const QString path = m_dir.filePath(u"anonymous.bvh"_qs);
    QVERIFY(MotionFile::save(rig, path).ok());
    QFile::remove(Character::mapFileFor(path));
    const Motion read = *MotionFile::loadFirst(path);

    JointMappingDialog dialog(read, path);
    QStringList partial = chosen;
    partial[toIndex(StickJoint::LeftKnee)].clear();
    dialog.setJointNames(partial);
    QString why;
    QVERIFY(!dialog.save(&why));
    QVERIFY(!why.isEmpty());
    QVERIFY(!QFile::exists(Character::mapFileFor(path)));

    dialog.setJointNames(chosen);
    QVERIFY2(dialog.save(&why), qPrintable(why));
    const Result<Character> character = Character::load(path);
    QVERIFY2(character.ok(), qPrintable(character.error()));
    QCOMPARE(character->humanoid().source(), HumanoidMap::Source::User);
    QCOMPARE(character->humanoid().jointNames(read.skeleton()), chosen);
    // From then on every motion on that rig is mapped the user's way (a Warp, a Mirror, a
    // blend's foot lock find the joints by detect()), whatever its names or shape suggest.
    const Result<HumanoidMap> detected = HumanoidMap::detect(read);
    QVERIFY2(detected.ok(), qPrintable(detected.error()));
    QCOMPARE(detected->source(), HumanoidMap::Source::User);
    QCOMPARE(detected->jointNames(read.skeleton()), chosen);
}

// Settings ▸ Language: the open window speaks Japanese at once (menus with their accelerators,
// dock titles, panel buttons, tool tips, Qt's own texts) and English again after.
void TestMainWindow::languageSwitchesAtOnce()
{
    MainWindow window;
    window.show();
    auto menuTitles = [&window] {
        QStringList titles;
        for (QAction *menu : window.menuBar()->actions())
            titles << menu->text();
        return titles;
    };
    auto dockTitle = [&window](const QString &name) {
        return window.findChild<QDockWidget *>(name)->windowTitle();
    };
    auto hasButton = [&window](const QString &text) {
        for (QAbstractButton *button : window.findChildren<QAbstractButton *>())
            if (button->text() == text)
                return true;
        return false;
    };
    QCOMPARE(menuTitles().constFirst(), u"&File"_qs);
    // History made in English: a macro, then a step of the storyboard's buttons.
    QUndoStack *history = window.compositionDocks()->undoStack();
    Storyboard *storyboard = window.document()->storyboard();
    TranslatedCommand::beginMacro(history, [] { return StoryboardCommand::tr("Start a segment"); });
    history->push(new SegmentStartCommand(storyboard, storyboard->keyAt(0), true));
    TranslatedCommand::endMacro(history);
    for (QAbstractButton *button : window.findChildren<QAbstractButton *>())
        if (button->text() == u"Duplicate"_qs)
            button->click();
    QCOMPARE(history->undoText(), u"Duplicate keyframe"_qs);
    auto undoAction = [&window] {
        for (QAction *menu : window.menuBar()->actions())
            for (QAction *action : menu->menu()->actions())
                if (action->shortcut() == QKeySequence(QKeySequence::Undo))
                    return action->text();
        return QString();
    };
    {
        SettingsDialog dialog(&window);
        QCOMPARE(dialog.languageField()->currentData().toString(), QString());
        dialog.languageField()->setCurrentIndex(dialog.languageField()->findData(u"ja"_qs));
        QCOMPARE(dialog.languageField()->currentText(), u"日本語"_qs);
        dialog.accept();
    }
    QCOMPARE(AppSettings::language(), u"ja"_qs);
    Translations::apply(AppSettings::language()); // what showSettings() does after accept
    QCoreApplication::processEvents();            // LanguageChange is posted
    QCOMPARE(menuTitles().constFirst(), u"ファイル(&F)"_qs);
    QVERIFY(menuTitles().contains(u"ストーリーボード(&S)"_qs));
    QCOMPARE(dockTitle(u"storyboard"_qs), u"ストーリーボード"_qs);
    QCOMPARE(dockTitle(u"database"_qs), u"データベース"_qs);
    QVERIFY(hasButton(u"複製"_qs));
    QCOMPARE(window.browser()->filterField()->placeholderText(), u"クリップを絞り込み"_qs);
    QCOMPARE(QLocale().language(), QLocale::Japanese);
    // Qt's own strings come from qtbase_ja (Debian's qt6-translations-l10n).
    QCOMPARE(QCoreApplication::translate("QPlatformTheme", "Cancel"), u"キャンセル"_qs);
    // The history says what it holds in the language now, older steps and macros too.
    QCOMPARE(history->undoText(), u"キーフレームを複製"_qs);
    QCOMPARE(history->command(history->count() - 2)->text(), u"セグメントを開始"_qs);
    QVERIFY2(undoAction().contains(u"キーフレームを複製"_qs), qPrintable(undoAction()));
    // A wrapped label's Japanese wraps between its phrases (PhraseBreaks), not inside a word.
    bool phrased = false;
    for (const QLabel *label : window.findChildren<QLabel *>())
        phrased =
            phrased || (label->wordWrap() && label->text().contains(PhraseBreaks::kWordJoiner) &&
                        PhraseBreaks::plain(label->text()) ==
                            u"ノードを選ぶとパラメーターを編集できます。"_qs);
    QVERIFY(phrased);

    Translations::apply(u"en"_qs);
    QCoreApplication::processEvents();
    QCOMPARE(menuTitles().constFirst(), u"&File"_qs);
    QCOMPARE(dockTitle(u"storyboard"_qs), u"Storyboard"_qs);
    QVERIFY(hasButton(u"Duplicate"_qs));
    QCOMPARE(history->undoText(), u"Duplicate keyframe"_qs);
    QCOMPARE(history->command(history->count() - 2)->text(), u"Start a segment"_qs);
    QCOMPARE(QLocale().language(), QLocale::English);
    AppSettings::setLanguage(QString());
}

namespace {

// Source strings that have a Japanese translation different from themselves, from the
// translation file the app embeds.
QSet<QString> translatedSources()
{
    QSet<QString> sources;
    QFile file(QStringLiteral(MOTIONSKETCH_SOURCE_DIR "/translations/motionsketch_ja.ts"));
    if (!file.open(QIODevice::ReadOnly))
        return sources;
    QXmlStreamReader xml(&file);
    QString source;
    while (!xml.atEnd()) {
        if (xml.readNext() != QXmlStreamReader::StartElement)
            continue;
        if (xml.name() == u"source") {
            source = xml.readElementText();
        } else if (xml.name() == u"translation") {
            const bool finished = xml.attributes().value(QLatin1String("type")).isEmpty();
            const QString text = xml.readElementText(QXmlStreamReader::IncludeChildElements);
            if (finished && !text.isEmpty() && text != source)
                sources.insert(source);
        }
    }
    return sources;
}

// Every text the window shows or keeps ready to show: labels, buttons, placeholders, tool
// tips, dock titles and actions (menus, context menus, tool bars), each with where it is.
QMultiHash<QString, QString> shownTexts(QWidget &window)
{
    QMultiHash<QString, QString> texts;
    auto add = [&texts](const QString &text, const QObject *where, const char *what) {
        if (!text.isEmpty())
            texts.insert(text,
                         u"%1 %2 (%3)"_qs.arg(QString::fromLatin1(where->metaObject()->className()),
                                              where->objectName(), QLatin1String(what)));
    };
    QList<QWidget *> widgets = window.findChildren<QWidget *>();
    widgets << &window;
    for (QWidget *w : std::as_const(widgets)) {
        add(w->toolTip(), w, "tool tip");
        if (auto *label = qobject_cast<QLabel *>(w))
            add(label->text(), w, "text");
        else if (auto *button = qobject_cast<QAbstractButton *>(w))
            add(button->text(), w, "text");
        else if (auto *line = qobject_cast<QLineEdit *>(w))
            add(line->placeholderText(), w, "placeholder");
        else if (auto *dock = qobject_cast<QDockWidget *>(w))
            add(dock->windowTitle(), w, "title");
        else if (auto *combo = qobject_cast<QComboBox *>(w))
            for (int i = 0; i < combo->count(); ++i)
                add(combo->itemText(i), w, "item");
    }
    for (QAction *action : window.findChildren<QAction *>()) {
        add(action->text(), action, "action");
        if (action->toolTip() != action->text() && !action->toolTip().startsWith(action->text()))
            add(action->toolTip(), action, "action tool tip");
    }
    return texts;
}

// The sample searched over the demo library, both segments with results.
bool demoWithResults(MainWindow &window)
{
    if (!window.openDemo(true))
        return false;
    QElapsedTimer waited;
    waited.start();
    while (waited.elapsed() < 20000 &&
           !(window.segments()->rowCount() == 2 && !window.segments()->results(0).empty() &&
             !window.segments()->results(1).empty()))
        QTest::qWait(20);
    return window.segments()->rowCount() == 2 && !window.segments()->results(0).empty() &&
           !window.segments()->results(1).empty();
}

QByteArray graphJson(const MotionGraph &graph)
{
    return QJsonDocument(GraphJson::write(graph)).toJson(QJsonDocument::Compact);
}

} // namespace

// After switching to Japanese, no widget of the window still shows an English text that has a
// Japanese translation: the whole window, composition docks included, retranslates at once.
void TestMainWindow::everyShownTextFollowsTheLanguage()
{
    const QSet<QString> translated = translatedSources();
    QVERIFY2(translated.size() > 500, "translations/motionsketch_ja.ts not read");
    MainWindow window;
    window.show();
    QVERIFY(demoWithResults(window));
    QVERIFY(window.generate());
    QVERIFY(settled(window));
    // A node chosen, so that the inspector shows its form too.
    NodeEditorPanel *panel = window.compositionDocks()->panel();
    panel->editor()->selectNode(window.composition()->segments.front().clipNode);
    QCoreApplication::processEvents();
    const QMultiHash<QString, QString> english = shownTexts(window);
    QVERIFY(english.contains(u"Frame All"_qs));
    // The check below means something: many shown texts are ones it can find untranslated.
    const qsizetype checkable =
        std::count_if(english.keyBegin(), english.keyEnd(),
                      [&](const QString &t) { return translated.contains(t); });
    QVERIFY2(checkable > 60, qPrintable(QString::number(checkable)));

    Translations::apply(u"ja"_qs);
    QCoreApplication::processEvents();
    QCoreApplication::sendPostedEvents(nullptr, QEvent::DeferredDelete); // the old menus
    const QMultiHash<QString, QString> japanese = shownTexts(window);
    QStringList untranslated;
    for (auto it = japanese.begin(); it != japanese.end(); ++it)
        if (translated.contains(it.key()))
            untranslated << u"\"%1\" in %2"_qs.arg(it.key(), it.value());
    // The status bar's line about the motion shown, made of words with numbers.
    const QString info = window.viewer()->skeletonInfo()->text();
    if (info.contains(u"joints"_qs) || info.contains(u"frames"_qs))
        untranslated << u"\"%1\" in the status bar"_qs.arg(info);
    // An edit made now is named in the language now, its parameter included.
    const TrimTarget in = window.compositionDocks()->timeline()->segments().segments[0].in;
    emit window.compositionDocks()->timeline()->track()->trimRequested(in, in.value + 2);
    QVERIFY(settled(window));
    const QString undo = window.compositionDocks()->undoStack()->undoText();
    if (undo.contains(QRegularExpression(u"[A-Za-z]"_qs)))
        untranslated << u"\"%1\" in Edit ▸ Undo"_qs.arg(undo);
    untranslated.sort();
    Translations::apply(u"en"_qs);
    QCoreApplication::processEvents();
    AppSettings::setLanguage(QString());
    QVERIFY2(untranslated.isEmpty(), qPrintable(untranslated.join(u"\n"_qs)));
}

// Generate fills the Node Graph and Output docks; a trim on the output timeline changes the
// motion that plays, and Edit ▸ Undo (the graph's stack while the docks have focus) undoes it.
void TestMainWindow::generateFillsTheGraphDocksAndTrimsUndo()
{
    MainWindow window;
    window.show();
    QVERIFY(demoWithResults(window));
    CompositionDocks *docks = window.compositionDocks();
    QVERIFY(!docks->graph());
    QVERIFY(window.generate());
    QVERIFY(settled(window));
    QVERIFY(docks->graph());
    QCOMPARE(graphJson(*docks->graph()), graphJson(window.composition()->graph));
    QVERIFY(
        window.findChild<QDockWidget *>(u"nodeGraph"_qs)->widget()->isAncestorOf(docks->panel()));
    QVERIFY(
        window.findChild<QDockWidget *>(u"output"_qs)->widget()->isAncestorOf(docks->timeline()));
    QVERIFY(docks->output());
    const int frames = window.composition()->motion->motion.frameCount();
    QCOMPARE(docks->output()->motion.frameCount(), frames);
    QCOMPARE(docks->timeline()->segments().segments.size(), size_t(2));

    // The walk's start trimmed by 8 frames, as a drag of its handle asks.
    const TrimTarget in = docks->timeline()->segments().segments[0].in;
    QVERIFY(in.valid());
    emit docks->timeline()->track()->trimRequested(in, in.value + 8);
    QVERIFY(settled(window));
    QCOMPARE(docks->undoStack()->count(), 2); // Generate, then the trim
    QCOMPARE(docks->output()->motion.frameCount(), frames - 8);
    QCOMPARE(window.motion()->frameCount(), frames - 8);
    QCOMPARE(window.projects()->project().graph().node(in.node)->intParameter(in.parameter),
             in.value + 8);

    // One history: Edit ▸ Undo takes back the trim wherever the focus is.
    QCOMPARE(window.storyboard()->undoStack(), docks->undoStack());
    window.activateWindow();
    window.storyboard()->canvas()->setFocus();
    QAction *undo = menuAction(window, u"Undo"_qs);
    QVERIFY(undo);
    QVERIFY(undo->isEnabled());
    undo->trigger();
    QVERIFY(settled(window));
    QCOMPARE(docks->undoStack()->index(), 1);
    QCOMPARE(docks->output()->motion.frameCount(), frames);
    QCOMPARE(window.motion()->frameCount(), frames);
}

// After Generate, a keyframe's joints placed again by hand reach its Warp without searching
// again: the Warp takes the new drawing and the motion that plays bends towards it; undone, the
// drawing the composition was made with comes back.
void TestMainWindow::aKeyframeDrawnAgainBendsItsWarp()
{
    MainWindow window;
    window.show();
    QVERIFY(demoWithResults(window));
    QVERIFY(window.generate());
    QVERIFY(settled(window));
    CompositionDocks *docks = window.compositionDocks();
    const int warp = window.composition()->segments.front().warpNode;
    QVERIFY(warp > 0);
    auto node = [&] { return docks->graph()->node(warp); };
    const QList<int> shown = node()->intListParameter(u"keyframes"_qs);
    QVERIFY(!shown.isEmpty());
    const QList<double> before = node()->doubleListParameter(u"drawings"_qs);
    const Motion played = docks->output()->motion;
    const int searches = docks->undoStack()->count();

    // The first key's keyframe, its wrists raised to the head.
    Storyboard *storyboard = window.document()->storyboard();
    const int key = storyboard->keyAt(shown[0]);
    const std::vector<KeyframeReading> &readings = window.sketchSearch()->readings();
    QVERIFY(size_t(shown[0]) < readings.size() && readings[size_t(shown[0])].figure);
    SketchJoints joints = readings[size_t(shown[0])].figure->joints;
    const Eigen::Vector2d head = joints[toIndex(StickJoint::Head)];
    joints[toIndex(StickJoint::LeftWrist)] = head + Eigen::Vector2d(-30, 0);
    joints[toIndex(StickJoint::RightWrist)] = head + Eigen::Vector2d(30, 0);
    QElapsedTimer sinceEdit;
    sinceEdit.start();
    docks->undoStack()->push(new SetJointsCommand(
        storyboard, key, [] { return u"Move joints"_qs; }, joints));
    QVERIFY(QTest::qWaitFor([&] { return node()->doubleListParameter(u"drawings"_qs) != before; },
                            10000));
    const qint64 taken = sinceEdit.elapsed();
    QVERIFY(settled(window));
    // (The edit is read at once, as a stroke is: SketchSearch reads every change.)
    qInfo("the Warp took the new drawing %lld ms after the edit, the output %lld ms after", taken,
          qint64(sinceEdit.elapsed()));
    QVERIFY(docks->output());
    double moved = 0;
    const Motion &now = docks->output()->motion;
    for (int f = 0; f < std::min(now.frameCount(), played.frameCount()); ++f)
        for (int j = 0; j < now.jointCount(); ++j)
            moved = std::max(moved, now.rotation(f, j).angularDistance(played.rotation(f, j)));
    QVERIFY2(moved > 0.1, qPrintable(QString::number(moved)));
    // One step: the joints; the graph was not generated again.
    QCOMPARE(docks->undoStack()->count(), searches + 1);

    docks->undoStack()->undo();
    QVERIFY(QTest::qWaitFor([&] { return node()->doubleListParameter(u"drawings"_qs) == before; },
                            10000));
}

// The document has one history: strokes, keyframe edits and graph edits are undone by one
// Ctrl+Z sequence in the reverse order they were made, and redone by Ctrl+Shift+Z, whichever
// panel has the keyboard focus.
void TestMainWindow::oneUndoWalksBackEveryEditWhateverHasFocus()
{
    MainWindow window;
    window.show();
    QVERIFY(demoWithResults(window));
    QVERIFY(window.generate());
    QVERIFY(settled(window));
    window.activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(&window));
    StoryboardPanel *board = window.storyboard();
    SketchCanvas *canvas = board->canvas();
    CompositionDocks *docks = window.compositionDocks();
    const QByteArray sketchBefore = SketchFile::toJson(board->sketch());
    const int frames = docks->output()->motion.frameCount();
    const size_t keyframes = board->sketch().keyframes.size();
    const int first = board->currentKeyframe();
    const size_t strokes = board->sketch().keyframes[size_t(first)].strokes.size();
    auto stroke = [canvas](double y) {
        canvas->setFocus();
        QWidget *viewport = canvas->viewport();
        QTest::mousePress(viewport, Qt::LeftButton, {}, canvas->mapFromScene(QPointF(60, y)));
        for (int x = 80; x <= 340; x += 20)
            QTest::mouseMove(viewport, canvas->mapFromScene(QPointF(x, y)));
        QTest::mouseRelease(viewport, Qt::LeftButton, {}, canvas->mapFromScene(QPointF(340, y)));
    };

    stroke(380); // 1. a stroke on the current keyframe
    QCOMPARE(board->sketch().keyframes[size_t(first)].strokes.size(), strokes + 1);
    board->addKeyframe(); // 2. a keyframe
    QCOMPARE(board->sketch().keyframes.size(), keyframes + 1);
    const TrimTarget in = docks->timeline()->segments().segments[0].in;
    QVERIFY(in.valid());
    emit docks->timeline()->track()->trimRequested(in, in.value + 8); // 3. a graph edit
    QVERIFY(settled(window));
    QCOMPARE(docks->output()->motion.frameCount(), frames - 8);
    stroke(200); // 4. a stroke on the new keyframe
    const size_t added = board->sketch().keyframes.size() - 1;
    QCOMPARE(board->sketch().keyframes[added].strokes.size(), size_t(1));
    const QByteArray sketchAfter = SketchFile::toJson(board->sketch());

    auto pressIn = [&window](QWidget *focus, QKeySequence::StandardKey key) {
        focus->setFocus();
        QTRY_COMPARE(QApplication::focusWidget(), focus);
        QTest::keySequence(&window, QKeySequence(key));
    };
    pressIn(docks->panel()->editor(), QKeySequence::Undo); // the last stroke first
    QVERIFY(settled(window));
    QCOMPARE(board->sketch().keyframes[added].strokes.size(), size_t(0));
    QCOMPARE(docks->output()->motion.frameCount(), frames - 8);
    pressIn(canvas, QKeySequence::Undo); // the trim, from the storyboard
    QVERIFY(settled(window));
    QCOMPARE(docks->output()->motion.frameCount(), frames);
    QCOMPARE(board->sketch().keyframes.size(), keyframes + 1);
    pressIn(docks->timeline()->track(), QKeySequence::Undo); // the keyframe
    QVERIFY(settled(window));
    QCOMPARE(board->sketch().keyframes.size(), keyframes);
    pressIn(window.findChild<ClipListView *>(), QKeySequence::Undo); // the first stroke
    QVERIFY(settled(window));
    QCOMPARE(SketchFile::toJson(board->sketch()), sketchBefore);
    QCOMPARE(docks->output()->motion.frameCount(), frames);

    for (int i = 0; i < 4; ++i)
        pressIn(i % 2 ? static_cast<QWidget *>(canvas) : docks->panel()->editor(),
                QKeySequence::Redo);
    QVERIFY(settled(window));
    QCOMPARE(SketchFile::toJson(board->sketch()), sketchAfter);
    QCOMPARE(docks->output()->motion.frameCount(), frames - 8);
}

// Compose ▸ Export Composed Motion writes the composition's output, not the clip on screen.
void TestMainWindow::exportComposedWritesTheComposition()
{
    MainWindow window;
    window.show();
    QVERIFY(demoWithResults(window));
    QVERIFY(window.generate());
    QVERIFY(settled(window));
    const int frames = window.compositionDocks()->output()->motion.frameCount();
    window.results()->setCurrentIndex(window.resultsModel()->index(1, 0)); // plays that clip
    QVERIFY(window.motion()->frameCount() != frames);
    const QString path = m_dir.filePath(u"exported_composition.bvh"_qs);
    QFile::remove(path);
    // What Compose ▸ Export Composed Motion writes once its file dialog has a name (the dialog
    // itself is Qt's; on a machine with a display it can be the desktop's, which a test cannot
    // fill in).
    QVERIFY(menuAction(window, u"Export Composed Motion…"_qs));
    const Status written = window.compositionDocks()->writeOutput(path);
    QVERIFY2(written.ok(), qPrintable(written.error()));
    const Result<Motion> back = MotionFile::loadFirst(path);
    QVERIFY2(back.ok(), qPrintable(back.error()));
    QCOMPARE(back->frameCount(), frames);
    // A new sketch or new results leave no stale composition behind.
    window.storyboard()->addKeyframe();
    QVERIFY(!window.composition());
}

// "Use This Clip for Segment N": Enter on a result pins it and composes at once, as one undo
// step; arrowing through the results only previews them. Undo brings back the graph before
// exactly, hand edits included, and the pin with it; Generate is an undo step too.
void TestMainWindow::usingAResultBuildsTheGraphAndUndoes()
{
    MainWindow window;
    window.show();
    QVERIFY(demoWithResults(window));
    CompositionDocks *docks = window.compositionDocks();
    QUndoStack *stack = docks->undoStack();
    ClipListView *results = window.results();
    const QByteArray none = graphJson(MotionGraph());
    results->setFocus();
    results->setCurrentIndex(window.resultsModel()->index(0, 0));
    QTest::keyClick(results, Qt::Key_Down);
    QCOMPARE(results->currentIndex().row(), 1);
    const SearchResult walk = window.segments()->results(0)[1];
    QCOMPARE(window.motionBelt()->belt().spanStart, walk.startFrame); // previewed, no more
    QCOMPARE(stack->count(), 0);
    QVERIFY(!docks->graph());
    QVERIFY(window.chosen().empty());

    QTest::keyClick(results, Qt::Key_Return);
    QVERIFY(settled(window));
    QCOMPARE(stack->count(), 1);
    QVERIFY2(stack->undoText().contains(u"segment 1"_qs), qPrintable(stack->undoText()));
    const Composition *c = window.composition();
    QVERIFY(c);
    QCOMPARE(c->segments[0].result.motion, walk.motion);
    QCOMPARE(c->segments[1].label, u"punch"_qs); // the composer's pick
    // Its Clip node reads that clip, cut around its matched span.
    const GraphNode *clip = docks->graph()->node(c->segments[0].clipNode);
    QVERIFY(clip);
    QCOMPARE(clip->parameters.value(u"path"_qs).toString(),
             window.database()->motion(walk.motion).path);
    QVERIFY(c->segments[0].first <= walk.startFrame && c->segments[0].last >= walk.endFrame);
    QCOMPARE(window.chosen(), (std::map<int, int>{{0, 1}}));
    QVERIFY2(window.statusBar()->currentMessage().contains(u"Segment 1"_qs),
             qPrintable(window.statusBar()->currentMessage()));
    QVERIFY(window.playback()->isPlaying());
    QCOMPARE(window.motion()->frameCount(), docks->output()->motion.frameCount());
    QCOMPARE(graphJson(window.projects()->project().graph()), graphJson(*docks->graph()));
    const QByteArray used = graphJson(*docks->graph());

    // A hand edit, then another result by a double-click: composed again.
    auto trim = [docks] {
        const TrimTarget in = docks->timeline()->segments().segments[0].in;
        emit docks->timeline()->track()->trimRequested(in, in.value + 4);
    };
    trim();
    QVERIFY(settled(window));
    QCOMPARE(stack->count(), 2);
    const QByteArray edited = graphJson(*docks->graph());
    QVERIFY(edited != used);
    const QModelIndex third = window.resultsModel()->index(2, 0);
    results->scrollTo(third);
    const QPoint at = results->visualRect(third).center();
    QTest::mouseClick(results->viewport(), Qt::LeftButton, {}, at); // which previews it
    QCOMPARE(stack->count(), 2);
    QMouseEvent twice(QEvent::MouseButtonDblClick, at, results->viewport()->mapToGlobal(at),
                      Qt::LeftButton, Qt::LeftButton, {});
    QApplication::sendEvent(results->viewport(), &twice);
    QVERIFY(settled(window));
    QCOMPARE(stack->count(), 3);
    QCOMPARE(window.composition()->segments[0].result.motion,
             window.segments()->results(0)[2].motion);
    QCOMPARE(window.chosen().at(0), 2);

    // The project's choice follows the window's through undo and redo: a saved project
    // must not bring back a pin that was undone.
    auto kept = [&window] { return window.projects()->project().segments(); };
    auto projectChoice = [&kept] { return kept()[0].chosen ? kept()[0].chosen->rank : 0; };
    QCOMPARE(projectChoice(), 3);
    stack->undo();
    QVERIFY(settled(window));
    QCOMPARE(graphJson(*docks->graph()), edited);
    QCOMPARE(window.chosen().at(0), 1);
    QCOMPARE(projectChoice(), 2);
    QCOMPARE(window.motion()->frameCount(), docks->output()->motion.frameCount());
    QCOMPARE(graphJson(window.projects()->project().graph()), edited);
    stack->undo();
    QVERIFY(settled(window));
    QCOMPARE(graphJson(*docks->graph()), used);
    stack->undo();
    QVERIFY(settled(window));
    QCOMPARE(graphJson(*docks->graph()), none);
    QVERIFY(window.chosen().empty());
    QVERIFY(!window.composition());
    QCOMPARE(projectChoice(), 0);
    QVERIFY(!kept()[1].chosen);
    stack->redo();
    stack->redo();
    stack->redo();
    QVERIFY(settled(window));
    QCOMPARE(window.chosen().at(0), 2);
    QCOMPARE(projectChoice(), 3);
    QCOMPARE(kept()[0].chosen->startFrame, window.segments()->results(0)[2].startFrame);
    // The composer's pick for the segment not pinned is the project's choice again too.
    QVERIFY(kept()[1].chosen);
    QCOMPARE(kept()[1].chosen->path,
             window.database()->motion(window.composition()->segments[1].result.motion).path);

    trim();
    QVERIFY(settled(window));
    const QByteArray before = graphJson(*docks->graph());
    QVERIFY(window.generate());
    QVERIFY(settled(window));
    QCOMPARE(stack->count(), 5);
    QCOMPARE(stack->undoText(), u"Generate motion"_qs);
    // The pin is kept.
    QCOMPARE(window.composition()->segments[0].result.motion,
             window.segments()->results(0)[2].motion);
    QVERIFY(graphJson(*docks->graph()) != before);
    QAction *undo = menuAction(window, u"Undo"_qs);
    QVERIFY(undo);
    undo->trigger();
    QVERIFY(settled(window));
    QCOMPARE(graphJson(*docks->graph()), before);
    QCOMPARE(graphJson(window.projects()->project().graph()), before);
}

// The row's context menu offers the clip for the segment shown; Compose ▸ has it for the
// current result; a segment without results yet says so and keeps the choice for later.
void TestMainWindow::contextMenuAndComposeMenuUseTheClip()
{
    MainWindow window;
    window.show();
    QVERIFY(demoWithResults(window));
    CompositionDocks *docks = window.compositionDocks();
    ClipListView *results = window.results();
    QComboBox *segmentChoice = window.segmentChoice();
    segmentChoice->setCurrentIndex(1);
    QAction *use = window.composer()->useAction();
    QCOMPARE(menuAction(window, u"Use This Clip for Segment 2"_qs), use);
    QVERIFY(!use->isEnabled()); // no result is current
    results->setCurrentIndex(window.resultsModel()->index(1, 0));
    QVERIFY(use->isEnabled());

    QString offered;
    QTimer::singleShot(0, this, [&offered] {
        auto *menu = qobject_cast<QMenu *>(QApplication::activePopupWidget());
        if (!menu)
            return;
        QAction *first = menu->actions().value(0);
        offered = first->text();
        first->trigger();
        menu->close();
    });
    const QModelIndex third = window.resultsModel()->index(2, 0);
    results->scrollTo(third);
    const QPoint at = results->visualRect(third).center();
    QContextMenuEvent event(QContextMenuEvent::Mouse, at, results->viewport()->mapToGlobal(at));
    QApplication::sendEvent(results->viewport(), &event);
    QCOMPARE(offered, u"Use This &Clip for Segment 2"_qs);
    QCOMPARE(docks->undoStack()->count(), 1);
    QCOMPARE(window.composition()->segments[1].result.motion,
             window.segments()->results(1)[2].motion);
    QCOMPARE(window.chosen(), (std::map<int, int>{{1, 2}}));

    results->setCurrentIndex(window.resultsModel()->index(1, 0));
    use->trigger();
    QVERIFY(settled(window));
    QCOMPARE(docks->undoStack()->count(), 2);
    QCOMPARE(window.composition()->segments[1].result.motion,
             window.segments()->results(1)[1].motion);

    // Segment 1 without results (its search not back yet): the choice waits for them.
    window.segments()->setResults(0, {});
    QVERIFY(!window.composer()->useResult(1, 0));
    QVERIFY2(window.statusBar()->currentMessage().contains(u"segment 1 has no matching clip"_qs),
             qPrintable(window.statusBar()->currentMessage()));
    QCOMPARE(docks->undoStack()->count(), 2);
    QVERIFY(!window.generate());
    QVERIFY(window.statusBar()->currentMessage().contains(u"Segment 1 has no matching clip"_qs));
}

// A sketch edit after Generate keeps the graph but both docks say it no longer matches; the
// notice's Generate Again composes for the sketch now, and undo brings the old graph back with
// its notice.
void TestMainWindow::sketchEditMarksTheGraphStale()
{
    MainWindow window;
    window.show();
    QVERIFY(demoWithResults(window));
    CompositionDocks *docks = window.compositionDocks();
    QVERIFY(window.generate());
    QVERIFY(settled(window));
    const QList<QFrame *> notices = window.findChildren<QFrame *>(u"staleNotice"_qs);
    QCOMPARE(notices.size(), 2);
    auto shown = [&notices] {
        int n = 0;
        for (const QFrame *notice : notices)
            n += !notice->isHidden();
        return n;
    };
    QCOMPARE(shown(), 0);
    const QByteArray graph = graphJson(*docks->graph());
    QSignalSpy said(docks, &CompositionDocks::statusMessage);
    auto *time = window.storyboard()->findChild<QDoubleSpinBox *>();
    QVERIFY(time);
    time->setValue(time->value() + 0.25); // keyframe 1 later: a change of the sketch
    QVERIFY(docks->isStale());
    QCOMPARE(shown(), 2);
    QCOMPARE(graphJson(*docks->graph()), graph); // the user's graph stays
    QVERIFY(!window.composition());
    QCOMPARE(said.count(), 1);
    QVERIFY(said[0][0].toString().contains(u"no longer matches"_qs));
    time->setValue(time->value() + 0.25); // said once
    QCOMPARE(said.count(), 1);

    QTRY_VERIFY_WITH_TIMEOUT(
        !window.segments()->results(0).empty() && !window.segments()->results(1).empty(), 20000);
    auto *again = notices[0]->findChild<QPushButton *>(u"generateAgain"_qs);
    QVERIFY(again);
    QCOMPARE(again->text(), u"Generate Again"_qs);
    again->click();
    // Generate, the two retimes of keyframe 1 (one step), Generate again: one history.
    QCOMPARE(docks->undoStack()->count(), 3);
    QCOMPARE(docks->undoStack()->undoText(), u"Generate motion"_qs);
    QVERIFY(!docks->isStale());
    QCOMPARE(shown(), 0);
    QVERIFY(window.composition());
    docks->undoStack()->undo();
    QVERIFY(settled(window));
    QCOMPARE(graphJson(*docks->graph()), graph);
    QVERIFY(docks->isStale());
    QCOMPARE(shown(), 2);
    docks->undoStack()->redo();
    QVERIFY(settled(window));
    QCOMPARE(shown(), 0);
}

namespace {

// Answers the window's questions as they come: each message box or file dialog that becomes
// the active modal widget gets the next answer, and its title is noted.
class DialogAnswers : public QObject
{
public:
    using Answer = std::function<void(QWidget *)>;
    explicit DialogAnswers(QList<Answer> answers) : m_answers(std::move(answers))
    {
        connect(&m_timer, &QTimer::timeout, this, [this] {
            QWidget *modal = QApplication::activeModalWidget();
            const bool question =
                qobject_cast<QMessageBox *>(modal) || qobject_cast<QFileDialog *>(modal);
            if (!question || !modal->isVisible() || modal == m_answered || m_answers.isEmpty())
                return;
            m_answered = modal;
            titles << modal->windowTitle();
            m_answers.takeFirst()(modal);
        });
        m_timer.start(20);
    }
    QStringList titles;

    static Answer button(QMessageBox::StandardButton which)
    {
        return [which](QWidget *modal) {
            if (auto *box = qobject_cast<QMessageBox *>(modal))
                box->button(which)->click();
        };
    }
    static Answer buttonNamed(const QString &text)
    {
        return [text](QWidget *modal) {
            for (QAbstractButton *b : modal->findChildren<QAbstractButton *>())
                if (b->text() == text)
                    return b->click();
        };
    }
    static Answer file(const QString &path)
    {
        return [path](QWidget *modal) {
            if (auto *dialog = qobject_cast<QFileDialog *>(modal)) {
                // Typed, as a user does: selectFile() leaves a focused name field as it is.
                dialog->setDirectory(QFileInfo(path).absolutePath());
                dialog->findChild<QLineEdit *>(u"fileNameEdit"_qs)->setText(path);
                static_cast<QDialog *>(dialog)->accept(); // QFileDialog's own, protected
            }
        };
    }

private:
    QTimer m_timer;
    QList<Answer> m_answers;
    QPointer<QWidget> m_answered;
};

} // namespace

// Opening a project whose database folder has moved says so and asks where it is now; the
// project and the window then use the folder chosen.
// The database of last time opens with the window; an index of an older catalog version is
// built again from the files with the labels it had, not left closed; a newer one is kept.
void TestMainWindow::lastDatabaseOpensAgainAndAnOldIndexIsRebuilt()
{
    QTemporaryDir dir;
    const QString folder = dir.filePath(u"mocap"_qs);
    QVERIFY(QDir().mkpath(folder));
    QVERIFY(BvhWriter::writeFile(test::syntheticWalk(40, 30), folder + u"/walk.bvh"_qs).ok());
    IndexOptions labeled;
    labeled.labelPattern = u"^(?<label>[a-z]+)"_qs;
    QVERIFY(MotionIndexer::index(folder, labeled).ok());
    const QVariant before = QSettings().value(u"database/folder"_qs);
    QSettings().setValue(u"database/folder"_qs, folder);
    // Later tests' windows must not look for this folder once it is gone, pass or fail.
    const auto restore = qScopeGuard([&] {
        if (before.isValid())
            QSettings().setValue(u"database/folder"_qs, before);
        else
            QSettings().remove(u"database/folder"_qs);
    });
    {
        MainWindow window;
        QTRY_VERIFY(window.database());
        QCOMPARE(window.database()->motionCount(), 1);
        QCOMPARE(window.database()->motion(0).label, u"walk"_qs);
    }
    {
        Catalog catalog;
        QVERIFY(catalog.open(MotionDatabase::catalogPathFor(folder)).ok());
        QVERIFY(catalog.setMeta(u"version"_qs, u"2"_qs).ok());
    }
    const Result<MotionDatabase> old = MotionDatabase::open(folder);
    QVERIFY(!old.ok());
    QVERIFY2(old.error().contains(u"another version"_qs), qPrintable(old.error()));
    {
        MainWindow window;
        window.show();
        QTRY_VERIFY(window.database());
        QCOMPARE(window.database()->motionCount(), 1);
        // The labels the folder was indexed with come through the rebuild.
        QCOMPARE(window.database()->motion(0).label, u"walk"_qs);
    }
    QVERIFY(MotionDatabase::open(folder).ok());
    // One a newer MotionSketch wrote is not replaced behind the user's back.
    {
        Catalog catalog;
        QVERIFY(catalog.open(MotionDatabase::catalogPathFor(folder)).ok());
        QVERIFY(catalog.setMeta(u"version"_qs, QString::number(Catalog::kVersion + 1)).ok());
    }
    {
        MainWindow window;
        window.show();
        QTest::qWait(200);
        QVERIFY(!window.database());
        QVERIFY2(window.statusBar()->currentMessage().contains(u"newer"_qs),
                 qPrintable(window.statusBar()->currentMessage()));
    }
    const Result<MotionDatabase> newer = MotionDatabase::open(folder);
    QVERIFY(!newer.ok());
    QVERIFY2(newer.error().contains(u"newer"_qs), qPrintable(newer.error()));
}

void TestMainWindow::movedDatabaseIsAskedFor()
{
    QTemporaryDir dir;
    const QString before = dir.filePath(u"mocap"_qs), after = dir.filePath(u"mocap-moved"_qs);
    QVERIFY(QDir().mkpath(before));
    QVERIFY(BvhWriter::writeFile(test::syntheticWalk(40, 30), before + u"/walk.bvh"_qs).ok());
    const QString path = dir.filePath(u"moved.msproj"_qs);
    {
        Project project;
        project.setDatabase(before);
        QVERIFY(ProjectFile::write(project, path).ok());
    }
    QVERIFY(QDir().rename(before, after));
    MainWindow window;
    window.show();
    DialogAnswers answers({DialogAnswers::button(QMessageBox::Ok), DialogAnswers::file(after)});
    QVERIFY(window.projects()->openProject(path));
    QVERIFY(settled(window));
    QCOMPARE(answers.titles, (QStringList{u"Database moved"_qs, u"Where Is the Database?"_qs}));
    QCOMPARE(QDir::cleanPath(window.projects()->project().databaseFolder()),
             QDir::cleanPath(after));
    QVERIFY(window.database());
    QCOMPARE(QDir::cleanPath(window.database()->folder()), QDir::cleanPath(after));
    QCOMPARE(window.database()->motionCount(), 1);
}

// Closing a window with unsaved changes asks: Cancel keeps it open, Save asks where and writes
// the project, Discard closes without.
void TestMainWindow::closeAsksToSaveDiscardOrCancel()
{
    const QString path = m_dir.filePath(u"closed.msproj"_qs);
    QFile::remove(path);
    {
        MainWindow window;
        window.show();
        window.storyboard()->addKeyframe();
        QVERIFY(window.projects()->project().isModified());
        {
            DialogAnswers answers({DialogAnswers::button(QMessageBox::Cancel)});
            QVERIFY(!window.close());
            QCOMPARE(answers.titles, QStringList{u"Unsaved changes"_qs});
        }
        QVERIFY(window.isVisible());
        DialogAnswers answers(
            {DialogAnswers::button(QMessageBox::Save), DialogAnswers::file(path)});
        QVERIFY(window.close());
        QCOMPARE(answers.titles, (QStringList{u"Unsaved changes"_qs, u"Save Project"_qs}));
        QVERIFY(QFileInfo::exists(path));
        const Result<OpenedProject> saved = ProjectFile::read(path);
        QVERIFY2(saved.ok(), qPrintable(saved.error()));
        QCOMPARE(SketchFile::toJson(saved->project.sketch()),
                 SketchFile::toJson(window.storyboard()->sketch()));
    }
    MainWindow window;
    window.show();
    window.storyboard()->addKeyframe();
    DialogAnswers answers({DialogAnswers::button(QMessageBox::Discard)});
    QVERIFY(window.close());
    QCOMPARE(answers.titles, QStringList{u"Unsaved changes"_qs});
}

// What a crashed session autosaved is offered at start-up: Restore brings its sketch back as
// an unsaved change, Discard removes it; either way it is offered once.
void TestMainWindow::crashedSessionIsOffered()
{
    const Result<Sketch> sample = SketchFile::read(u":/samples/walk_then_punch.json"_qs);
    QVERIFY(sample.ok());
    Project project;
    project.setSketch(*sample);
    MainWindow window;
    window.show();
    const QString folder = window.projects()->recovery()->folder();
    QVERIFY(QDir().mkpath(folder));
    for (const RecoveryEntry &left : ProjectRecovery::pendingRecoveries(folder))
        ProjectRecovery::discard(left); // of earlier runs that did not finish
    auto leaveRecovery = [&folder, &project](const QString &name) {
        QFile file(QDir(folder).filePath(name));
        return file.open(QIODevice::WriteOnly) &&
               file.write(ProjectRecovery::toJson(project, 999999, QDateTime::currentDateTime())) >
                   0;
    };
    QVERIFY(leaveRecovery(u"crashed-restore.msrecovery"_qs));
    {
        DialogAnswers answers({DialogAnswers::buttonNamed(u"Restore"_qs)});
        QVERIFY(window.projects()->offerRecovery());
        QCOMPARE(answers.titles, QStringList{u"Restore Project"_qs});
    }
    QCOMPARE(SketchFile::toJson(window.storyboard()->sketch()), SketchFile::toJson(*sample));
    QVERIFY(window.projects()->project().isModified());
    QVERIFY(!QFileInfo::exists(QDir(folder).filePath(u"crashed-restore.msrecovery"_qs)));

    QVERIFY(leaveRecovery(u"crashed-discard.msrecovery"_qs));
    {
        DialogAnswers answers({DialogAnswers::buttonNamed(u"Discard"_qs)});
        QVERIFY(!window.projects()->offerRecovery());
        QCOMPARE(answers.titles, QStringList{u"Restore Project"_qs});
    }
    QVERIFY(!QFileInfo::exists(QDir(folder).filePath(u"crashed-discard.msrecovery"_qs)));
    DialogAnswers none({DialogAnswers::buttonNamed(u"Discard"_qs)});
    QVERIFY(!window.projects()->offerRecovery());
    QVERIFY(none.titles.isEmpty());
    window.projects()->newProject(); // nothing to ask on close: a restored project is modified
}

// File ▸ Save Project, then Open Project in another window: the sketch, the chosen clip and
// the graph come back; the title names the project and marks changes.
void TestMainWindow::projectSavesAndOpens()
{
    const QString path = m_dir.filePath(u"walk_punch.msproj"_qs);
    QByteArray sketch, graph;
    SearchResult chosen;
    {
        MainWindow window;
        window.show();
        QVERIFY(demoWithResults(window));
        chosen = window.segments()->results(0)[1];
        QVERIFY(window.composer()->useResult(0, 1));
        QVERIFY(settled(window));
        ProjectController *projects = window.projects();
        QVERIFY(projects->project().isModified());
        QVERIFY(window.isWindowModified());
        QVERIFY(projects->saveTo(path));
        QVERIFY(!window.isWindowModified());
        QVERIFY(window.windowTitle().startsWith(u"walk_punch[*]"_qs));
        QVERIFY(projects->project().segments()[0].chosen);
        QCOMPARE(projects->project().segments()[0].chosen->startFrame, chosen.startFrame);
        sketch = SketchFile::toJson(window.storyboard()->sketch());
        graph = graphJson(*window.compositionDocks()->graph());
    }
    MainWindow window;
    window.show();
    QVERIFY(window.projects()->openProject(path));
    QVERIFY(settled(window));
    QCOMPARE(SketchFile::toJson(window.storyboard()->sketch()), sketch);
    QVERIFY(window.compositionDocks()->graph());
    QCOMPARE(graphJson(*window.compositionDocks()->graph()), graph);
    QVERIFY(window.compositionDocks()->output());
    QVERIFY(window.database());
    QTRY_VERIFY_WITH_TIMEOUT(window.chosen().count(0) == 1, 20000);
    QCOMPARE(window.chosen().at(0), 1);
    QCOMPARE(window.segments()->results(0)[1].motion, chosen.motion);
    QTRY_VERIFY_WITH_TIMEOUT(!window.segments()->results(1).empty(), 20000);
    QVERIFY(!window.projects()->project().isModified());
    QVERIFY(!window.isWindowModified());
    // An edit marks it; undone back to what was saved, nothing is left to save (nor to
    // autosave); redone, it is marked again.
    QUndoStack *history = window.storyboard()->undoStack();
    window.storyboard()->addKeyframe();
    QVERIFY(window.projects()->project().isModified());
    QVERIFY(window.isWindowModified());
    history->undo();
    QVERIFY(settled(window));
    QVERIFY(!window.isWindowModified());
    QVERIFY(!window.projects()->project().isModified());
    history->redo();
    QVERIFY(settled(window));
    QVERIFY(window.isWindowModified());
    // A change outside the history (the character) stays one whatever is undone.
    window.compositionDocks()->useCharacter(m_walk);
    QVERIFY(settled(window));
    history->undo();
    QVERIFY(settled(window));
    QVERIFY(window.isWindowModified());
}

// A new user's first start (main.cpp opens the demo library with the sample sketch): nothing
// of theirs yet, so closing asks nothing, even once the searches are back.
void TestMainWindow::aFreshStartIsUnmodified()
{
    MainWindow window;
    window.show();
    QVERIFY(demoWithResults(window));
    QTest::qWait(300);
    QVERIFY(!window.projects()->project().isModified());
    QVERIFY(!window.isWindowModified());
    // Then an edit of the user's is a change.
    window.storyboard()->addKeyframe();
    QVERIFY(window.isWindowModified());
}

// A saved project with a composition opens as it was: the composed motion plays in the 3D view,
// and nothing is marked changed, before or after its searches come back; a restored one plays
// it too (and is marked changed: it is not the file).
// A project whose graph is large (its composition followed by a chain of 2,000 Mirror nodes)
// opens at once: the graph is evaluated off the GUI thread while the window goes on (a timer
// ticks), the Output dock says how far it is and its Stop button stops it, Evaluate starts it
// again, and then the output plays.
void TestMainWindow::aLargeGraphIsEvaluatedWhileTheWindowGoesOn()
{
    const QString path = m_dir.filePath(u"large.msproj"_qs);
    {
        MainWindow window;
        window.show();
        QVERIFY(demoWithResults(window));
        QVERIFY(window.generate());
        QVERIFY(settled(window));
        QVERIFY(window.projects()->saveTo(path));
    }
    Result<OpenedProject> opened = ProjectFile::read(path);
    QVERIFY2(opened, qPrintable(opened.error()));
    MotionGraph graph = opened->project.graph();
    const int composed = int(graph.nodes().size());
    const int output = *graph.outputNode();
    const GraphEdge last = *graph.edgeInto(output, 0);
    QVERIFY(graph.disconnect(last));
    int previous = last.from;
    for (int i = 0; i < 2000; ++i) {
        const int mirror = *graph.addNode(NodeKind::Mirror, QPointF(600 + 220.0 * i, 0));
        QVERIFY(graph.connect({previous, mirror, 0}));
        previous = mirror;
    }
    QVERIFY(graph.connect({previous, output, 0}));
    opened->project.setGraph(std::move(graph));
    QVERIFY(ProjectFile::write(opened->project, path));

    MainWindow window;
    window.show();
    QVERIFY(window.projects()->openProject(path));
    CompositionDocks *docks = window.compositionDocks();
    GraphEvaluator *evaluator = docks->evaluator();
    QVERIFY(evaluator->isBusy());
    QCOMPARE(int(docks->graph()->nodes().size()), composed + 2000);
    auto *header = docks->timeline()->findChild<QLabel *>(u"outputHeader"_qs);
    auto *button = docks->timeline()->findChild<QToolButton *>(u"stopOrEvaluate"_qs);
    QVERIFY(header && button);
    int ticks = 0;
    QTimer timer;
    connect(&timer, &QTimer::timeout, this, [&ticks] { ++ticks; });
    timer.start(5);
    QTRY_VERIFY(ticks >= 3 && evaluator->nodesDone() > 0);
    QVERIFY(evaluator->isBusy());
    QVERIFY2(header->text().startsWith(OutputTimeline::tr("Evaluating the graph\u2026")),
             qPrintable(header->text()));
    QVERIFY(button->isVisible());
    QCOMPARE(button->text(), OutputTimeline::tr("Stop"));
    QTest::mouseClick(button, Qt::LeftButton);
    QVERIFY(!evaluator->isBusy());
    QCOMPARE(button->text(), OutputTimeline::tr("Evaluate"));
    QVERIFY2(header->text().startsWith(OutputTimeline::tr("Not evaluated")),
             qPrintable(header->text()));
    QVERIFY(!docks->output());
    QTest::mouseClick(button, Qt::LeftButton);
    QVERIFY(evaluator->isBusy());
    QVERIFY(settled(window));
    QVERIFY(!button->isVisible());
    QVERIFY(docks->output());
    QVERIFY(window.motion());
    QCOMPARE(window.motion()->frameCount(), docks->output()->motion.frameCount());
}

void TestMainWindow::anOpenedProjectPlaysItsComposition()
{
    const QString path = m_dir.filePath(u"composed.msproj"_qs);
    int frames = 0;
    QByteArray recovery;
    {
        MainWindow window;
        window.show();
        QVERIFY(demoWithResults(window));
        QVERIFY(window.generate());
        QVERIFY(settled(window));
        frames = window.composition()->motion->motion.frameCount();
        QVERIFY(window.projects()->saveTo(path));
        window.storyboard()->addKeyframe();
        recovery =
            ProjectRecovery::toJson(window.projects()->project(), 1, QDateTime::currentDateTime());
        QVERIFY(window.projects()->saveTo(path + u".other.msproj"_qs));
    }
    {
        MainWindow window;
        window.show();
        QVERIFY(window.projects()->openProject(path));
        QVERIFY(settled(window));
        QVERIFY(window.motion());
        QCOMPARE(window.motion()->frameCount(), frames);
        QVERIFY(!window.isWindowModified());
        QTRY_VERIFY_WITH_TIMEOUT(!window.segments()->results(1).empty(), 20000);
        QTest::qWait(300);
        QVERIFY(window.motion());
        QCOMPARE(window.motion()->frameCount(), frames);
        QVERIFY(!window.projects()->project().isModified());
        QVERIFY(!window.isWindowModified());
    }
    MainWindow window;
    window.show();
    const QString folder = window.projects()->recovery()->folder();
    QVERIFY(QDir().mkpath(folder));
    for (const RecoveryEntry &left : ProjectRecovery::pendingRecoveries(folder))
        ProjectRecovery::discard(left);
    QFile file(QDir(folder).filePath(u"crashed-composed.msrecovery"_qs));
    QVERIFY(file.open(QIODevice::WriteOnly) && file.write(recovery) > 0);
    file.close();
    {
        DialogAnswers answers({DialogAnswers::buttonNamed(u"Restore"_qs)});
        QVERIFY(window.projects()->offerRecovery());
    }
    QVERIFY(settled(window));
    QVERIFY(window.motion());
    QCOMPARE(window.motion()->frameCount(), frames);
    QVERIFY(window.projects()->project().isModified());
    DialogAnswers discard({DialogAnswers::buttonNamed(u"Discard"_qs)});
    QVERIFY(window.projects()->newProject());
}

// "Use" on a result while another segment has no results yet composes nothing, but the project
// records the pin at once: modified, autosaved, and saved and opened again with it.
void TestMainWindow::usedClipIsKeptBeforeAnyComposition()
{
    const QString path = m_dir.filePath(u"pinned.msproj"_qs);
    SearchResult pinned;
    {
        MainWindow window;
        window.show();
        QVERIFY(demoWithResults(window));
        ProjectController *projects = window.projects();
        QVERIFY(projects->saveTo(path));
        QVERIFY(!window.isWindowModified());
        pinned = window.segments()->results(1)[2];
        window.segments()->setResults(0, {}); // its search not back yet
        QVERIFY(!window.composer()->useResult(1, 2));
        QVERIFY(!window.compositionDocks()->graph());
        const std::optional<ProjectResult> chosen = projects->project().segments()[1].chosen;
        QVERIFY(chosen);
        QCOMPARE(chosen->path, window.database()->motion(pinned.motion).path);
        QCOMPARE(chosen->startFrame, pinned.startFrame);
        QCOMPARE(chosen->rank, 3);
        QVERIFY(projects->project().isModified());
        QVERIFY(window.isWindowModified());
        // A crash now would not lose it.
        QCOMPARE(projects->recovery()->autosavedRevision(), projects->project().revision());
        const QString recovery = projects->recovery()->recoveryFile();
        const Result<OpenedProject> autosaved =
            ProjectRecovery::restore({recovery, path, {}, 0, projects->project().revision(), {}});
        QVERIFY2(autosaved.ok(), qPrintable(autosaved.error()));
        QVERIFY(autosaved->project.segments()[1].chosen);
        QCOMPARE(autosaved->project.segments()[1].chosen->startFrame, pinned.startFrame);
        QVERIFY(projects->saveTo(path));
    }
    MainWindow window;
    window.show();
    QVERIFY(window.projects()->openProject(path));
    QVERIFY(settled(window));
    QTRY_VERIFY_WITH_TIMEOUT(window.chosen().count(1) == 1, 20000);
    QCOMPARE(window.chosen().at(1), 2);
    QCOMPARE(window.segments()->results(1)[2].motion, pinned.motion);
    // The next compose keeps it.
    QTRY_VERIFY_WITH_TIMEOUT(!window.segments()->results(0).empty(), 20000);
    QVERIFY(window.generate());
    QVERIFY(settled(window));
    QCOMPARE(window.composition()->segments[1].result.motion, pinned.motion);
}

// A segment searched again (the storyboard edited elsewhere, the same sketch searched once more)
// keeps the clip the user chose while the clip is still among its results, and drops it
// only when it is not: the window and the project say the same.
void TestMainWindow::aChoiceStaysWhileItsClipIsFound()
{
    MainWindow window;
    window.show();
    QVERIFY(demoWithResults(window));
    QVERIFY(window.composer()->useResult(0, 1));
    QVERIFY(settled(window));
    const SearchResult walk = window.segments()->results(0)[1];
    QSignalSpy searched(window.sketchSearch(), &SketchSearch::resultsReady);
    window.sketchSearch()->searchNow();
    QTRY_VERIFY_WITH_TIMEOUT(searched.count() >= 2, 20000);
    QCOMPARE(window.chosen().count(0), size_t(1));
    QCOMPARE(window.segments()->results(0)[size_t(window.chosen().at(0))].motion, walk.motion);
    QVERIFY(window.projects()->project().segments()[0].chosen);
    // Results that no longer hold it: no choice, here nor in the project.
    std::vector<SearchResult> others = window.segments()->results(0);
    std::erase_if(others, [&walk](const SearchResult &r) { return r.motion == walk.motion; });
    emit window.sketchSearch()->resultsReady(0, others);
    QCOMPARE(window.chosen().count(0), size_t(0));
    QVERIFY(!window.document()->pins().count(0));
}

namespace {

// The app started on its own, its settings, data and caches in home, offscreen.
QProcessEnvironment appEnvironment(const QTemporaryDir &home)
{
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert(u"QT_QPA_PLATFORM"_qs, u"offscreen"_qs);
    env.insert(u"HOME"_qs, home.path());
    env.insert(u"XDG_DATA_HOME"_qs, home.filePath(u"data"_qs));
    env.insert(u"XDG_CONFIG_HOME"_qs, home.filePath(u"config"_qs));
    env.insert(u"XDG_CACHE_HOME"_qs, home.filePath(u"cache"_qs));
    return env;
}

} // namespace

// The real app, killed: the next start finds its recovery file, and it holds what the last
// autosave had.
void TestMainWindow::killedSessionIsRestored()
{
    QTemporaryDir home;
    QVERIFY(home.isValid());
    const Result<Sketch> sample = SketchFile::read(u":/samples/walk_then_punch.json"_qs);
    QVERIFY(sample.ok());
    Project project;
    project.setSketch(*sample);
    const QString projectPath = home.filePath(u"crash.msproj"_qs);
    QVERIFY(ProjectFile::write(project, projectPath).ok());
    // Then the session draws something else: one keyframe of it.
    Sketch drawn = *sample;
    drawn.keyframes.resize(1);
    drawn.segments.clear();
    const QString drawnPath = home.filePath(u"drawn.json"_qs);
    QVERIFY(SketchFile::write(drawn, drawnPath).ok());

    const QProcessEnvironment env = appEnvironment(home);
    const QString folder = home.filePath(u"data/MotionSketch/MotionSketch/recovery"_qs);
    QProcess app;
    app.setProcessEnvironment(env);
    app.setProcessChannelMode(QProcess::ForwardedErrorChannel);
    app.start(QStringLiteral(MOTIONSKETCH_GUI_PATH),
              {u"--autosave-ms"_qs, u"200"_qs, projectPath, drawnPath});
    QVERIFY(app.waitForStarted());
    auto recoveryFiles = [&folder] {
        return QDir(folder).entryList({u"*.msrecovery"_qs}, QDir::Files);
    };
    QTRY_VERIFY_WITH_TIMEOUT(!recoveryFiles().isEmpty(), 20000);
    QTest::qWait(500); // another autosave or two: still the same state
    const qint64 pid = app.processId();
    app.kill();
    QVERIFY(app.waitForFinished());

    const std::vector<RecoveryEntry> pending = ProjectRecovery::pendingRecoveries(folder);
    QCOMPARE(pending.size(), size_t(1));
    QVERIFY2(pending[0].problem.isEmpty(), qPrintable(pending[0].problem));
    QCOMPARE(pending[0].projectPath, QFileInfo(projectPath).absoluteFilePath());
    QCOMPARE(pending[0].pid, pid);
    const Result<OpenedProject> restored = ProjectRecovery::restore(pending[0]);
    QVERIFY2(restored.ok(), qPrintable(restored.error()));
    QCOMPARE(SketchFile::toJson(restored->project.sketch()), SketchFile::toJson(drawn));
    QVERIFY(restored->project.isModified());
    ProjectRecovery::discard(pending[0]);
    QVERIFY(ProjectRecovery::pendingRecoveries(folder).empty());
}

// --quit-after (the smoke tests' way out) ends the app even while a dialog waits for an
// answer: a project that cannot be read says so in a message box at start, before the main
// event loop runs; the app used to wait there for ever.
void TestMainWindow::quitAfterEndsEvenAnOpenDialog()
{
    QTemporaryDir home;
    const QString bad = home.filePath(u"broken.msproj"_qs);
    {
        QFile f(bad);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("{ not a project");
    }
    const QProcessEnvironment env = appEnvironment(home);
    QProcess app;
    app.setProcessEnvironment(env);
    app.start(QStringLiteral(MOTIONSKETCH_GUI_PATH), {u"--quit-after"_qs, u"1500"_qs, bad});
    QVERIFY(app.waitForStarted());
    const bool ended = app.waitForFinished(30000);
    if (!ended)
        app.kill();
    QVERIFY2(ended, "still running 30 s after --quit-after 1500");
    QCOMPARE(app.exitStatus(), QProcess::NormalExit);
    QCOMPARE(app.exitCode(), 0);
}

// "keyframe 1: no second leg found" stays in the status bar only while it is true: once the
// figure reads (another drawing opened), the complaint goes.
void TestMainWindow::theReadingsComplaintGoesWhenItNoLongerHolds()
{
    MainWindow window;
    window.show();
    QVERIFY(demoWithResults(window));
    QVERIFY(window.openSketch(
        QStringLiteral(MOTIONSKETCH_SOURCE_DIR "/tests/data/sketches/not_figure_one_leg.json")));
    QTRY_VERIFY_WITH_TIMEOUT(window.statusBar()->currentMessage().contains(u"keyframe 1"_qs),
                             20000);
    QVERIFY(window.openSketch(
        QStringLiteral(MOTIONSKETCH_SOURCE_DIR "/tests/data/sketches/walk_then_punch.json")));
    QTRY_VERIFY_WITH_TIMEOUT(!window.segments()->results(0).empty(), 20000);
    QTRY_VERIFY_WITH_TIMEOUT(!window.statusBar()->currentMessage().contains(u"keyframe 1"_qs),
                             5000);
}

// The Matching Clips list shows the segment of the keyframe being drawn, also one that starts
// a segment of its own (whose search comes a moment later), and each segment's list starts at
// its best.
void TestMainWindow::resultsFollowTheSegmentBeingDrawn()
{
    MainWindow window;
    window.show();
    QVERIFY(demoWithResults(window)); // the sample: keyframes 1-3 walk, 4-5 punch
    QComboBox *segment = window.segmentChoice();
    StoryboardPanel *board = window.storyboard();
    board->setCurrentKeyframe(4);
    QCOMPARE(segment->currentIndex(), 1);
    // Scrolled down in the punch's list, then back to the walk: its list from the top.
    QScrollBar *scroll = window.results()->verticalScrollBar();
    scroll->setValue(scroll->maximum());
    board->setCurrentKeyframe(0);
    QCOMPARE(segment->currentIndex(), 0);
    QCOMPARE(scroll->value(), 0);
    // Keyframe 3 made the start of a segment of its own while it is being drawn.
    board->setCurrentKeyframe(2);
    QCheckBox *newSegment = nullptr;
    for (QCheckBox *box : board->findChildren<QCheckBox *>())
        if (box->text() == StoryboardPanel::tr("New segment"))
            newSegment = box;
    QVERIFY(newSegment);
    newSegment->click();
    QTRY_COMPARE_WITH_TIMEOUT(window.segments()->rowCount(), 3, 20000);
    QCOMPARE(segment->currentIndex(), 1);
    QCOMPARE(board->currentKeyframe(), 2);
}

// The closed segment box says which segment and how many clips match it, which fits the dock;
// the list it opens and its tooltip add each segment's best clip (once cut off as "best wa").
void TestMainWindow::theSegmentChoiceShowsWhole()
{
    MainWindow window;
    window.show();
    QVERIFY(demoWithResults(window));
    QComboBox *segment = window.segmentChoice();
    QStyleOptionComboBox option;
    option.initFrom(segment);
    option.editable = false;
    const QRect field = segment->style()->subControlRect(QStyle::CC_ComboBox, &option,
                                                         QStyle::SC_ComboBoxEditField, segment);
    // ("20 clips", or the source text's "20 clip(s)" where no test installed the English
    // translation before.)
    QVERIFY2(
        segment->currentText().startsWith(u"Segment 1: keyframes 1\u20133 \u00b7 20 clip"_qs) &&
            !segment->currentText().contains(u"best"_qs),
        qPrintable(segment->currentText()));
    QVERIFY2(segment->fontMetrics().horizontalAdvance(segment->currentText()) <= field.width(),
             qPrintable(u"%1 px of text in %2"_qs
                            .arg(segment->fontMetrics().horizontalAdvance(segment->currentText()))
                            .arg(field.width())));
    const QString best = window.resultsModel()
                             ->index(0, SearchResultsModel::Name)
                             .data()
                             .toString()
                             .section(u'\n', 0, 0);
    QVERIFY2(segment->toolTip().endsWith(u", best "_qs + best),
             qPrintable(segment->toolTip() + u" / "_qs + best));
    // The list it opens shows the best clip of each segment.
    QStyleOptionViewItem row;
    row.initFrom(segment->view());
    QAbstractItemDelegate *delegate = segment->view()->itemDelegate();
    QVERIFY(delegate->sizeHint(row, segment->model()->index(0, 0)).width() >=
            segment->view()->fontMetrics().horizontalAdvance(segment->currentText() +
                                                             u", best "_qs + best));
}

// Trimming the composition while it plays keeps it playing where it was, rather than stopping
// it at frame 0.
void TestMainWindow::aGraphEditKeepsThePlayhead()
{
    MainWindow window;
    window.show();
    QVERIFY(demoWithResults(window));
    QVERIFY(window.generate());
    QVERIFY(settled(window));
    Playback *playback = window.playback();
    QVERIFY(playback->isPlaying());
    playback->setFrame(20);
    CompositionDocks *docks = window.compositionDocks();
    const TrimTarget in = docks->timeline()->segments().segments[1].in;
    emit docks->timeline()->track()->trimRequested(in, in.value + 4);
    QVERIFY(settled(window));
    QVERIFY(playback->isPlaying());
    QVERIFY2(playback->frame() >= 20, qPrintable(QString::number(playback->frame())));
    // Paused, it stays paused at its frame.
    playback->pause();
    playback->setFrame(30);
    emit docks->timeline()->track()->trimRequested(in, in.value + 6);
    QVERIFY(settled(window));
    QVERIFY(!playback->isPlaying());
    QCOMPARE(playback->frame(), 30);
}

// A click on the Database row already chosen shows that clip again (after another motion was
// shown); the first click chooses it once, not twice.
void TestMainWindow::clickingTheChosenClipAgainShowsItAgain()
{
    MainWindow window;
    window.resize(1366, 768);
    window.show();
    QVERIFY(window.openDemo(false));
    ClipListView *list = window.browser()->view();
    const QModelIndex first = window.browser()->proxy()->index(0, 0);
    const DatabaseMotion &clip = window.database()->motion(first.data(MotionIndexRole).toInt());
    QSignalSpy chosen(window.browser(), &DatabaseBrowser::clipChosen);
    list->scrollTo(first);
    const QPoint at = list->visualRect(first).center();
    QTest::mouseClick(list->viewport(), Qt::LeftButton, {}, at);
    QCOMPARE(chosen.count(), 1);
    QCOMPARE(window.motion()->frameCount(), clip.frames);
    QVERIFY(window.openMotion(m_walk)); // something else on screen
    QCOMPARE(window.motion()->frameCount(), 60);
    QVERIFY(clip.frames != 60);
    QTest::mouseClick(list->viewport(), Qt::LeftButton, {}, at);
    QCOMPARE(chosen.count(), 2);
    QCOMPARE(window.motion()->frameCount(), clip.frames);
}

// The Node Graph tab, first raised after a Generate made its graph behind the Motion Belt,
// shows every node in view at a readable scale.
void TestMainWindow::theNodeGraphIsFramedWhenFirstShown()
{
    MainWindow window;
    window.resize(1366, 768);
    window.show();
    QVERIFY(demoWithResults(window));
    QVERIFY(window.generate());
    QVERIFY(settled(window));
    auto *dock = window.findChild<QDockWidget *>(u"nodeGraph"_qs);
    QVERIFY(dock);
    dock->raise();
    NodeEditor *editor = window.compositionDocks()->panel()->editor();
    QTRY_VERIFY(editor->isVisible());
    QApplication::processEvents();
    const QRect visible = editor->viewport()->rect();
    for (const GraphNode &node : window.compositionDocks()->graph()->nodes()) {
        const QRect shown =
            editor->mapFromScene(editor->nodeItem(node.id)->sceneBoundingRect()).boundingRect();
        QVERIFY2(visible.contains(shown),
                 qPrintable(QStringLiteral("node %1 at %2,%3 %4x%5 in %6x%7")
                                .arg(node.id)
                                .arg(shown.x())
                                .arg(shown.y())
                                .arg(shown.width())
                                .arg(shown.height())
                                .arg(visible.width())
                                .arg(visible.height())));
    }
    qInfo("zoom %.2f", editor->zoom());
}

QTEST_MAIN(TestMainWindow)
#include "test_mainwindow.moc"
