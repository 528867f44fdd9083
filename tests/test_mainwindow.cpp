// The main window as an animator uses it: open a file, play it, see it, survive a bad file.

#include "MotionBeltDelegate.h"
#include "MotionBeltWidget.h"
#include "SkeletonView.h"
#include "StoryboardPanel.h"
#include "TestData.h"
#include "gui/MainWindow.h"
#include "gui/SketchSearch.h"
#include "io/BvhWriter.h"
#include "playback/Playback.h"

#include <QApplication>
#include <QComboBox>
#include <QFile>
#include <QFileInfo>
#include <QImage>
#include <QListWidget>
#include <QSignalSpy>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTest>

using namespace ms;

class TestMainWindow : public QObject
{
    Q_OBJECT
private slots:
    void initTestCase();
    void opensAndPlays();
    void badFileKeepsTheCurrentMotion();
    void viewDrawsTheSkeleton();
    void playbackStopsAtTheEndWithoutLoop();
    void sketchIsSearchedPerSegment();
    void motionBeltFollowsAndScrubsPlayback();

private:
    QTemporaryDir m_dir;
    QString m_walk;
};

void TestMainWindow::initTestCase()
{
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
    const QStringList bandai = test::bandaiFiles();
    if (bandai.isEmpty())
        QSKIP("motion data not found: run ../shared/data/unpack.sh or set MOTIONSKETCH_DATA");
    // A small library: every punch, and walks and runs to tell them from.
    QTemporaryDir library;
    int copied = 0;
    for (const QString &file : bandai) {
        const QString name = QFileInfo(file).fileName();
        const bool wanted = name.contains(u"_punch_"_qs) ||
                            (name.startsWith(u"dataset-2_walk_"_qs) && copied % 3 == 0) ||
                            (name.startsWith(u"dataset-2_run_"_qs) && copied % 3 == 1) ||
                            name.startsWith(u"dataset-2_wave-both-hands_"_qs);
        ++copied;
        if (wanted)
            QVERIFY(QFile::copy(file, library.filePath(name)));
    }
    MainWindow window;
    window.show();
    QVERIFY(window.openDatabase(library.path()));
    QVERIFY(window.openSketch(
        QStringLiteral(MOTIONSKETCH_SOURCE_DIR "/tests/data/sketches/walk_then_punch.json")));
    QCOMPARE(window.storyboard()->sketch().keyframes.size(), size_t(5));
    QCOMPARE(window.storyboard()->sketch().segments,
             (std::vector<std::vector<int>>{{0, 1, 2}, {3, 4}}));
    QTRY_COMPARE_WITH_TIMEOUT(window.sketchSearch()->segmentCount(), 2, 10000);
    auto *segments = window.findChild<QComboBox *>();
    QVERIFY(segments);
    QCOMPARE(segments->count(), 2);
    QTRY_VERIFY_WITH_TIMEOUT(window.results()->count() > 0, 20000);
    QVERIFY(window.results()->item(0)->data(Qt::UserRole).canConvert<MotionBelt>());
    const MotionBelt belt = window.results()->item(0)->data(Qt::UserRole).value<MotionBelt>();
    QVERIFY(!belt.poses.empty() && belt.poses.size() == belt.frames.size());
    QVERIFY(belt.spanStart >= 0 && belt.spanEnd >= belt.spanStart &&
            belt.spanEnd < belt.frameCount);
    const QString walkTop = window.results()->item(0)->text();
    qInfo("segment 1, first result: %s", qPrintable(walkTop.section(u'\n', 0, 0)));
    QVERIFY2(walkTop.contains(u"_walk_"_qs) || walkTop.contains(u"_run_"_qs), qPrintable(walkTop));
    segments->setCurrentIndex(1);
    QTRY_VERIFY_WITH_TIMEOUT(window.results()->count() > 0, 20000);
    const QString punchTop = window.results()->item(0)->text();
    qInfo("segment 2, first result: %s", qPrintable(punchTop.section(u'\n', 0, 0)));
    QVERIFY2(punchTop.contains(u"_punch_"_qs), qPrintable(punchTop));
    // Choosing a result plays its matched span.
    window.results()->setCurrentRow(0);
    QVERIFY(window.motion());
    QVERIFY(window.playback()->isPlaying());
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

QTEST_MAIN(TestMainWindow)
#include "test_mainwindow.moc"
