// The main window as an animator uses it: open a file, play it, see it, survive a bad file.

#include "SkeletonView.h"
#include "TestData.h"
#include "gui/MainWindow.h"
#include "io/BvhWriter.h"
#include "playback/Playback.h"

#include <QApplication>
#include <QImage>
#include <QSignalSpy>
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

QTEST_MAIN(TestMainWindow)
#include "test_mainwindow.moc"
