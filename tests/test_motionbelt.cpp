// The Motion Belt widget as an animator uses it, on a real Bandai clip: the timeline maps frames
// to pixels and back under any zoom and scroll, Ctrl+wheel zooms around the cursor, dragging on
// the poses selects a range, the ruler and the playhead scrub, the keys step and extend, and
// the key poses arrive from the worker thread, are cached, and are drawn.

#include "MotionBeltWidget.h"
#include "TestData.h"
#include "analysis/MotionAnalysis.h"
#include "io/MotionFile.h"

#include <QImage>
#include <QScrollBar>
#include <QSignalSpy>
#include <QTest>
#include <QWheelEvent>

#include <memory>

using namespace ms;

namespace {

const QString kClip =
    u"bandai-namco/dataset/Bandai-Namco-Research-Motiondataset-2/data/dataset-2_walk_normal_001.bvh"_qs;

void wheel(QWidget *widget, double x, int delta, Qt::KeyboardModifiers modifiers)
{
    const QPointF pos(x, widget->height() / 2.0);
    QWheelEvent event(pos, widget->mapToGlobal(pos), QPoint(), QPoint(0, delta), Qt::NoButton,
                      modifiers, Qt::NoScrollPhase, false);
    QApplication::sendEvent(widget, &event);
}

bool isBlue(QRgb c)
{
    return qBlue(c) > qRed(c) + 60 && qBlue(c) > qGreen(c) + 30;
}
bool isRed(QRgb c)
{
    return qRed(c) > qGreen(c) + 80 && qRed(c) > qBlue(c) + 80;
}
bool isAmber(QRgb c)
{
    return qRed(c) > 200 && qGreen(c) > 130 && qGreen(c) < 200 && qBlue(c) < 90;
}

int countPixels(const QImage &image, const QRect &rect, bool (*test)(QRgb))
{
    int n = 0;
    const QRect r = rect.intersected(image.rect());
    for (int y = r.top(); y <= r.bottom(); ++y)
        for (int x = r.left(); x <= r.right(); ++x)
            n += test(image.pixel(x, y));
    return n;
}

} // namespace

class TestMotionBelt : public QObject
{
    Q_OBJECT

private:
    MotionBelt m_belt;
    int m_clipCount = 0;

    // A shown widget with the clip, its cache to itself.
    std::unique_ptr<MotionBeltWidget> makeWidget(int width = 900)
    {
        auto widget = std::make_unique<MotionBeltWidget>();
        widget->resize(width, 160);
        widget->setBelt(m_belt, u"clip-%1"_qs.arg(++m_clipCount));
        widget->show();
        if (!QTest::qWaitForWindowExposed(widget.get()))
            qWarning("window not exposed");
        return widget;
    }
    int stripY(const MotionBeltWidget &w) const { return w.stripRect().center().y(); }
    QPoint at(const MotionBeltWidget &w, int frame, int y) const
    {
        return {int(std::lround(w.xForFrame(frame))), y};
    }

private slots:
    void initTestCase();
    void framesMapToPixelsAndBack();
    void ctrlWheelZoomsAroundTheCursor();
    void draggingSelectsARange();
    void rulerAndPlayheadScrub();
    void keysStepAndExtend();
    void thumbnailsArriveAsynchronouslyAndAreCached();
    void posesSpanAndSelectionAreDrawn();
    void thumbnailsFollowTheDevicePixelRatio();
    void matchedPosesAreShownFirst();
};

void TestMotionBelt::initTestCase()
{
    const QString path = test::dataFile(kClip);
    MS_REQUIRE_DATA(path);
    const Result<Motion> motion = MotionFile::loadFirst(path);
    QVERIFY2(motion.ok(), qPrintable(motion.error()));
    const Result<MotionSummary> summary = analyzeMotion(*motion);
    QVERIFY2(summary.ok(), qPrintable(summary.error()));
    m_belt = MotionBelt::fromSummary(*summary);
    QVERIFY(m_belt.frameCount > 200);
    QVERIFY(m_belt.poses.size() >= 5 && m_belt.poses.size() == m_belt.frames.size());
    QCOMPARE(m_belt.fps, 30.0);
    m_belt.spanStart = m_belt.frameCount / 4;
    m_belt.spanEnd = m_belt.frameCount / 2;
}

void TestMotionBelt::framesMapToPixelsAndBack()
{
    auto w = makeWidget();
    const int last = w->frameCount() - 1;
    // Fitted: the whole clip is in the view.
    QCOMPARE(w->pixelsPerFrame(), w->minimumPixelsPerFrame());
    QVERIFY(w->xForFrame(0) > 0 && w->xForFrame(last) < w->width());
    QCOMPARE(w->scrollOffset(), 0);
    for (int f = 0; f <= last; ++f) {
        QCOMPARE(w->frameAt(w->xForFrame(f)), f);
        QCOMPARE(w->frameAt(w->xForFrame(f) + 0.4 * w->pixelsPerFrame()), f);
    }
    // Zoomed and scrolled: 8 pixels a frame, 137 pixels scrolled.
    w->zoomAt(8, 300);
    QCOMPARE(w->pixelsPerFrame(), 8.0);
    QVERIFY(w->findChild<QScrollBar *>()->maximum() > 0);
    w->setScrollOffset(137);
    QCOMPARE(w->scrollOffset(), 137);
    QCOMPARE(w->findChild<QScrollBar *>()->value(), 137);
    QCOMPARE(w->xForFrame(30) - w->xForFrame(20), 80.0);
    const double x40 = w->xForFrame(40);
    for (int f = 0; f <= last; ++f) {
        QCOMPARE(w->frameAt(w->xForFrame(f)), f);
        QCOMPARE(w->frameAt(w->xForFrame(f) - 3.9), f);
    }
    w->setScrollOffset(237);
    QCOMPARE(w->xForFrame(40), x40 - 100);
    // Scrolling stops at the clip's end; past the ends frameAt clamps.
    w->setScrollOffset(1000000);
    QCOMPARE(w->scrollOffset(), w->findChild<QScrollBar *>()->maximum());
    QVERIFY(w->xForFrame(last) < w->width() && w->xForFrame(last) > w->width() - 100);
    QCOMPARE(w->frameAt(w->width() + 500), last);
    w->setScrollOffset(-20);
    QCOMPARE(w->scrollOffset(), 0);
    QCOMPARE(w->frameAt(-500), 0);
    // The scroll bar scrolls the timeline.
    w->findChild<QScrollBar *>()->setValue(50);
    QCOMPARE(w->scrollOffset(), 50);
    QCOMPARE(w->frameAt(w->xForFrame(77)), 77);
    // Zoom is bounded by the fit and by the maximum.
    w->zoomAt(1e6, 100);
    QCOMPARE(w->pixelsPerFrame(), w->maximumPixelsPerFrame());
    w->zoomAt(1e-6, 100);
    QCOMPARE(w->pixelsPerFrame(), w->minimumPixelsPerFrame());
    QCOMPARE(w->scrollOffset(), 0);
}

void TestMotionBelt::ctrlWheelZoomsAroundTheCursor()
{
    auto w = makeWidget();
    const double fit = w->pixelsPerFrame();
    const double before = w->frameAtX(400);
    for (int i = 0; i < 3; ++i)
        wheel(w.get(), 400, 120, Qt::ControlModifier);
    QVERIFY2(std::abs(w->pixelsPerFrame() - fit * 1.25 * 1.25 * 1.25) < 1e-9,
             qPrintable(QString::number(w->pixelsPerFrame() / fit)));
    QVERIFY(w->scrollOffset() > 0);
    // The frame under the cursor stays under it (the scroll is kept in fractions of a pixel).
    QVERIFY2(std::abs(w->frameAtX(400) - before) < 1e-9,
             qPrintable(u"%1 -> %2"_qs.arg(before).arg(w->frameAtX(400))));
    const double under = w->frameAtX(650);
    wheel(w.get(), 650, -120, Qt::ControlModifier);
    QVERIFY(std::abs(w->pixelsPerFrame() - fit * 1.25 * 1.25) < 1e-9);
    QVERIFY(std::abs(w->frameAtX(650) - under) < 1e-9);
    // Without Ctrl the wheel scrolls and leaves the zoom.
    const double zoom = w->pixelsPerFrame();
    const int offset = w->scrollOffset();
    wheel(w.get(), 650, -120, Qt::NoModifier);
    QCOMPARE(w->pixelsPerFrame(), zoom);
    QVERIFY(w->scrollOffset() > offset);
    wheel(w.get(), 650, 240, Qt::NoModifier);
    QVERIFY(w->scrollOffset() < offset);
}

void TestMotionBelt::draggingSelectsARange()
{
    auto w = makeWidget();
    w->zoomAt(4, 0);
    w->setPlayhead(0);
    QSignalSpy ranges(w.get(), &MotionBeltWidget::rangeSelected);
    QSignalSpy frames(w.get(), &MotionBeltWidget::frameRequested);
    const int y = stripY(*w);
    QTest::mousePress(w.get(), Qt::LeftButton, {}, at(*w, 40, y));
    QTest::mouseMove(w.get(), at(*w, 70, y));
    QVERIFY(w->hasSelection()); // shown while dragging
    QCOMPARE(w->selectionLast(), 70);
    QTest::mouseMove(w.get(), at(*w, 95, y));
    QTest::mouseRelease(w.get(), Qt::LeftButton, {}, at(*w, 95, y));
    QCOMPARE(ranges.count(), 1);
    QCOMPARE(ranges.at(0).at(0).toInt(), 40);
    QCOMPARE(ranges.at(0).at(1).toInt(), 95);
    QCOMPARE(w->selectionFirst(), 40);
    QCOMPARE(w->selectionLast(), 95);
    QCOMPARE(frames.count(), 0); // selecting leaves the playhead
    // Backwards, the range still runs first to last.
    QTest::mousePress(w.get(), Qt::LeftButton, {}, at(*w, 120, y));
    QTest::mouseMove(w.get(), at(*w, 60, y));
    QTest::mouseRelease(w.get(), Qt::LeftButton, {}, at(*w, 30, y));
    QCOMPARE(ranges.count(), 2);
    QCOMPARE(ranges.at(1).at(0).toInt(), 30);
    QCOMPARE(ranges.at(1).at(1).toInt(), 120);
    // A click (a pixel's wobble) beside the thumbnails clears the selection and moves the
    // playhead there.
    const int lane = w->stripRect().bottom() - 4;
    QVERIFY(w->thumbnailAt(at(*w, 80, lane)) < 0);
    QTest::mousePress(w.get(), Qt::LeftButton, {}, at(*w, 80, lane));
    QTest::mouseMove(w.get(), at(*w, 80, lane) + QPoint(1, 0));
    QTest::mouseRelease(w.get(), Qt::LeftButton, {}, at(*w, 80, lane) + QPoint(1, 0));
    QCOMPARE(ranges.count(), 3);
    QCOMPARE(ranges.at(2).at(0).toInt(), -1);
    QVERIFY(!w->hasSelection());
    QCOMPARE(frames.count(), 1);
    QCOMPARE(frames.at(0).at(0).toInt(), 80);
    QCOMPARE(w->playhead(), 80);
    // A click on a thumbnail, off its own frame, goes to its key pose.
    int k = 1;
    while (k < int(m_belt.frames.size()) && w->thumbnailRect(k).isEmpty())
        ++k;
    QVERIFY(k < int(m_belt.frames.size()));
    const QRect thumb = w->thumbnailRect(k);
    const QPoint offFrame(thumb.left() + 3, thumb.center().y());
    QVERIFY(w->frameAt(offFrame.x()) != m_belt.frames[k]);
    QTest::mouseClick(w.get(), Qt::LeftButton, {}, offFrame);
    QCOMPARE(w->playhead(), m_belt.frames[k]);
    QCOMPARE(frames.last().at(0).toInt(), m_belt.frames[k]);
    QCOMPARE(ranges.count(), 3);
}

void TestMotionBelt::rulerAndPlayheadScrub()
{
    auto w = makeWidget();
    w->zoomAt(3, 0);
    QSignalSpy frames(w.get(), &MotionBeltWidget::frameRequested);
    QSignalSpy ranges(w.get(), &MotionBeltWidget::rangeSelected);
    w->setPlayhead(10); // from the player: no request back
    QCOMPARE(w->playhead(), 10);
    QCOMPARE(frames.count(), 0);
    const int ruler = w->rulerRect().center().y();
    QTest::mouseClick(w.get(), Qt::LeftButton, {}, at(*w, 50, ruler));
    QCOMPARE(frames.count(), 1);
    QCOMPARE(frames.at(0).at(0).toInt(), 50);
    QCOMPARE(w->playhead(), 50);
    // The playhead line is grabbed on the strip too, a little beside it, without a jump.
    const int y = stripY(*w);
    const QPoint grab(2, 0);
    QTest::mousePress(w.get(), Qt::LeftButton, {}, at(*w, 50, y) + grab);
    QCOMPARE(frames.count(), 1);
    QTest::mouseMove(w.get(), at(*w, 65, y) + grab);
    QTest::mouseMove(w.get(), at(*w, 80, y) + grab);
    QTest::mouseRelease(w.get(), Qt::LeftButton, {}, at(*w, 80, y) + grab);
    QCOMPARE(frames.count(), 3);
    QCOMPARE(frames.at(1).at(0).toInt(), 65);
    QCOMPARE(frames.last().at(0).toInt(), 80);
    QCOMPARE(w->playhead(), 80);
    QCOMPARE(ranges.count(), 0);
    QVERIFY(!w->hasSelection());
    // Scrubbing along the ruler, past the clip's end, stops at the last frame.
    QTest::mousePress(w.get(), Qt::LeftButton, {}, at(*w, 20, ruler));
    QTest::mouseMove(w.get(), QPoint(w->width() - 1, ruler));
    QTest::mouseRelease(w.get(), Qt::LeftButton, {}, QPoint(w->width() - 1, ruler));
    QCOMPARE(w->playhead(), w->frameAt(w->width() - 1));
}

void TestMotionBelt::keysStepAndExtend()
{
    auto w = makeWidget();
    w->setFocus();
    QSignalSpy frames(w.get(), &MotionBeltWidget::frameRequested);
    QSignalSpy ranges(w.get(), &MotionBeltWidget::rangeSelected);
    w->setPlayhead(10);
    QTest::keyClick(w.get(), Qt::Key_Right);
    QCOMPARE(w->playhead(), 11);
    QCOMPARE(frames.last().at(0).toInt(), 11);
    QTest::keyClick(w.get(), Qt::Key_Left);
    QTest::keyClick(w.get(), Qt::Key_Left);
    QCOMPARE(w->playhead(), 9);
    for (int i = 0; i < 3; ++i)
        QTest::keyClick(w.get(), Qt::Key_Right, Qt::ShiftModifier);
    QCOMPARE(ranges.count(), 3);
    QCOMPARE(ranges.last().at(0).toInt(), 9);
    QCOMPARE(ranges.last().at(1).toInt(), 12);
    QCOMPARE(w->playhead(), 12);
    for (int i = 0; i < 5; ++i)
        QTest::keyClick(w.get(), Qt::Key_Left, Qt::ShiftModifier);
    QCOMPARE(ranges.last().at(0).toInt(), 7);
    QCOMPARE(ranges.last().at(1).toInt(), 9);
    QTest::keyClick(w.get(), Qt::Key_End, Qt::ShiftModifier);
    QCOMPARE(ranges.last().at(0).toInt(), 9);
    QCOMPARE(ranges.last().at(1).toInt(), w->frameCount() - 1);
    QTest::keyClick(w.get(), Qt::Key_Escape);
    QCOMPARE(ranges.last().at(0).toInt(), -1);
    QVERIFY(!w->hasSelection());
    QTest::keyClick(w.get(), Qt::Key_Home);
    QCOMPARE(w->playhead(), 0);
    QTest::keyClick(w.get(), Qt::Key_Left); // nothing before the first frame
    QCOMPARE(w->playhead(), 0);
    QTest::keyClick(w.get(), Qt::Key_Right, Qt::ControlModifier);
    QCOMPARE(w->playhead(), m_belt.frames[1]);
    QTest::keyClick(w.get(), Qt::Key_Right, Qt::ControlModifier);
    QCOMPARE(w->playhead(), m_belt.frames[2]);
    QTest::keyClick(w.get(), Qt::Key_Left, Qt::ControlModifier);
    QCOMPARE(w->playhead(), m_belt.frames[1]);
    QTest::keyClick(w.get(), Qt::Key_End);
    QCOMPARE(w->playhead(), w->frameCount() - 1);
    QCOMPARE(frames.last().at(0).toInt(), w->frameCount() - 1);
    // Zoomed in, stepping past the edge scrolls the playhead into view.
    w->zoomAt(20, 0);
    QTest::keyClick(w.get(), Qt::Key_Home);
    QCOMPARE(w->scrollOffset(), 0);
    QTest::keyClick(w.get(), Qt::Key_End);
    QVERIFY(w->xForFrame(w->playhead()) >= 0 && w->xForFrame(w->playhead()) <= w->width());
}

void TestMotionBelt::thumbnailsArriveAsynchronouslyAndAreCached()
{
    auto w = makeWidget();
    QSignalSpy ready(w.get(), &MotionBeltWidget::thumbnailReady);
    std::vector<int> visible;
    for (int k = 0; k < int(m_belt.frames.size()); ++k)
        if (!w->thumbnailRect(k).isEmpty())
            visible.push_back(k);
    QVERIFY2(visible.size() >= 4, qPrintable(QString::number(visible.size())));
    // The first paint asks the worker and draws placeholders: nothing is ready yet, since
    // results are taken in on the UI thread's event loop.
    const QImage placeholders = w->grab().toImage();
    QCOMPARE(w->thumbnailsRequested(), int(visible.size()));
    for (const int k : visible)
        QVERIFY(!w->isThumbnailCached(k));
    QTRY_COMPARE_WITH_TIMEOUT(ready.count(), int(visible.size()), 10000);
    QCOMPARE(w->thumbnailsPending(), 0);
    for (const int k : visible)
        QVERIFY(w->isThumbnailCached(k));
    // Painted again, and with the clip set again, nothing is rendered a second time.
    (void)w->grab();
    w->setBelt(m_belt, u"clip-%1"_qs.arg(m_clipCount));
    (void)w->grab();
    QCOMPARE(w->thumbnailsRequested(), int(visible.size()));
    QCOMPARE(w->thumbnailsPending(), 0);
    // The placeholders had no pose in them.
    for (const int k : visible)
        QCOMPARE(countPixels(placeholders, w->thumbnailRect(k), isBlue), 0);
    // Another clip is rendered anew.
    w->setBelt(m_belt, u"another clip"_qs);
    (void)w->grab();
    QCOMPARE(w->thumbnailsRequested(), 2 * int(visible.size()));
}

void TestMotionBelt::posesSpanAndSelectionAreDrawn()
{
    auto w = makeWidget();
    w->setPlayhead(0);
    (void)w->grab();
    QTRY_COMPARE_WITH_TIMEOUT(w->thumbnailsPending(), 0, 10000);
    const QImage image = w->grab().toImage();
    const double playheadX = w->xForFrame(w->playhead());
    int drawn = 0, checked = 0;
    for (int k = 0; k < int(m_belt.frames.size()); ++k) {
        const QRect rect = w->thumbnailRect(k);
        if (rect.isEmpty() || rect.contains(int(playheadX), rect.center().y()))
            continue;
        ++checked;
        // Left limbs in blue, right limbs in red, inside the card.
        const QRect inside = rect.adjusted(2, 2, -2, -2);
        const int blue = countPixels(image, inside, isBlue);
        const int red = countPixels(image, inside, isRed);
        drawn += blue > 15 && red > 15;
    }
    QVERIFY(checked >= 4);
    QCOMPARE(drawn, checked);
    // The matched span: an amber band under the poses, only inside the span.
    const QRect strip = w->stripRect();
    auto amberInColumn = [&](const QImage &im, int frame) {
        return countPixels(
            im, QRect(int(std::lround(w->xForFrame(frame))), strip.top(), 1, strip.height()),
            isAmber);
    };
    const int mid = (m_belt.spanStart + m_belt.spanEnd) / 2;
    QVERIFY(amberInColumn(image, mid) >= 2);
    QCOMPARE(amberInColumn(image, m_belt.spanStart / 2), 0);
    QCOMPARE(amberInColumn(image, (m_belt.spanEnd + m_belt.frameCount) / 2), 0);
    // The selection: tinted blue above the cards, only inside the range.
    const int first = m_belt.frameCount / 2 + 10, last = first + 30;
    w->setSelection(first, last);
    const QImage selected = w->grab().toImage();
    const int y = strip.top() + 3;
    auto blueTint = [&](const QImage &im, int frame) {
        const QRgb c = im.pixel(int(std::lround(w->xForFrame(frame))), y);
        return qBlue(c) - qRed(c);
    };
    // Against the same picture unselected: bluer inside the range, unchanged outside it.
    auto bluer = [&](int frame) { return blueTint(selected, frame) - blueTint(image, frame); };
    QVERIFY2(bluer(first + 15) > 20, qPrintable(QString::number(bluer(first + 15))));
    QVERIFY2(bluer(first + 1) > 20, qPrintable(QString::number(bluer(first + 1))));
    QCOMPARE(bluer(first - 20), 0);
    QCOMPARE(bluer(last + 20), 0);
}

void TestMotionBelt::thumbnailsFollowTheDevicePixelRatio()
{
    const StickPose &pose = m_belt.poses[1];
    const QImage one = MotionBeltPainter::renderPose(pose, QSize(60, 80), 1);
    const QImage two = MotionBeltPainter::renderPose(pose, QSize(60, 80), 2);
    QCOMPARE(one.size(), QSize(60, 80));
    QCOMPARE(two.size(), QSize(120, 160));
    QCOMPARE(two.devicePixelRatio(), 2.0);
    QCOMPARE(two.deviceIndependentSize(), QSizeF(60, 80));
    // The same figure, at twice the pixels: its drawn height doubles and fills most of the image.
    auto drawnRows = [](const QImage &image) {
        int top = image.height(), bottom = -1;
        for (int y = 0; y < image.height(); ++y)
            for (int x = 0; x < image.width(); ++x)
                if (qAlpha(image.pixel(x, y)) > 0) {
                    top = std::min(top, y);
                    bottom = std::max(bottom, y);
                }
        return bottom - top + 1;
    };
    const int h1 = drawnRows(one), h2 = drawnRows(two);
    QVERIFY2(h1 > 80 * 0.6 && h1 <= 80, qPrintable(QString::number(h1)));
    QVERIFY2(std::abs(h2 - 2 * h1) <= 3, qPrintable(u"%1 vs %2"_qs.arg(h2).arg(h1)));
}

// Where thumbnails would overlap some are left out, never the ones of the matched span.
void TestMotionBelt::matchedPosesAreShownFirst()
{
    MotionBelt belt = m_belt;
    belt.spanStart = belt.spanEnd = -1;
    auto w = makeWidget(600);
    w->setBelt(belt);
    int hidden = -1;
    for (int k = 1; k + 1 < int(belt.frames.size()) && hidden < 0; ++k)
        if (w->thumbnailRect(k).isEmpty())
            hidden = k;
    QVERIFY2(hidden > 0, "at this width some key poses should not fit");
    belt.spanStart = belt.frames[size_t(hidden)] - 2;
    belt.spanEnd = belt.frames[size_t(hidden)] + 2;
    w->setBelt(belt);
    QVERIFY(!w->thumbnailRect(hidden).isEmpty());
    // Still no two thumbnails overlap.
    QRect previous;
    int shown = 0;
    for (int k = 0; k < int(belt.frames.size()); ++k) {
        const QRect rect = w->thumbnailRect(k);
        if (rect.isEmpty())
            continue;
        ++shown;
        QVERIFY(!rect.intersects(previous));
        previous = rect;
    }
    QVERIFY(shown >= 4);
}

QTEST_MAIN(TestMotionBelt)
#include "test_motionbelt.moc"
