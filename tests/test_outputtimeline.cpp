// The output timeline over a composed graph: the lanes show each clip and blend where the belt
// shows their frames, at any zoom; the belt marks clip starts and blends; the playhead is the
// belt's; dragging a clip's end trims the right node's in or out (through a Speed node too),
// dragging a blend's end changes the right length, each one undo step that restores the graph
// exactly; and without an undo stack the trim is only asked for.

#include "DemoGraphs.h"
#include "GraphCommands.h"
#include "MotionBeltWidget.h"
#include "OutputTimeline.h"
#include "TestData.h"
#include "TestPoses.h"
#include "TimelineTrack.h"
#include "graph/GraphEvaluator.h"
#include "graph/OutputSegments.h"
#include "humanoid/HumanoidMap.h"
#include "motion/ForwardKinematics.h"

#include <QMenu>

#include <QSignalSpy>
#include <QTest>
#include <QUndoStack>

#include <memory>

using namespace ms;

namespace {

using test::demoLoader;

QByteArray json(const MotionGraph &graph)
{
    return test::graphJson(graph);
}

using Kind = TimelineTrack::HandleKind;

int handleOf(const OutputTimeline &timeline, Kind kind, int index)
{
    const auto &handles = timeline.track()->handles();
    for (size_t i = 0; i < handles.size(); ++i)
        if (handles[i].kind == kind && handles[i].index == index)
            return int(i);
    return -1;
}

// Drags a handle of the lanes by `frames` output frames.
void dragHandle(const OutputTimeline &timeline, int handle, double frames)
{
    TimelineTrack *track = timeline.track();
    const QPoint from = track->handleRect(handle).center().toPoint();
    const QPoint to =
        from + QPoint(int(std::lround(frames * timeline.belt()->pixelsPerFrame())), 0);
    QTest::mousePress(track, Qt::LeftButton, {}, from);
    for (int i = 1; i <= 5; ++i)
        QTest::mouseMove(track, from + (to - from) * i / 5);
    QTest::mouseRelease(track, Qt::LeftButton, {}, to);
}

// Until the evaluation the timeline asked for has come back.
bool settle(const GraphEvaluator &evaluator)
{
    return QTest::qWaitFor([&] { return !evaluator.isBusy(); }, 20000);
}

struct Fixture
{
    MotionGraph graph;
    QUndoStack stack;
    GraphEvaluator evaluator;
    OutputTimeline timeline;
    int walk = 0, punch = 0, join = 0, out = 0;

    explicit Fixture(ClipLoader loader, const QString &a, const QString &b, int walkIn = 10,
                     int walkOut = 70, int blend = 12)
        : graph(std::move(loader))
    {
        walk = *graph.addNode(NodeKind::Clip, {0, 0},
                              {{u"path"_qs, a}, {u"in"_qs, walkIn}, {u"out"_qs, walkOut}});
        punch = *graph.addNode(NodeKind::Clip, {0, 140}, {{u"path"_qs, b}});
        join =
            *graph.addNode(NodeKind::Concatenate, {300, 70}, {{u"blends"_qs, QVariantList{blend}}});
        out = *graph.addNode(NodeKind::Output, {560, 70});
        (void)graph.connect({walk, join, 0});
        (void)graph.connect({punch, join, 1});
        (void)graph.connect({join, out, 0});
        evaluator.setGraph(&graph);
        timeline.setUndoStack(&stack);
        timeline.setEvaluator(&evaluator);
        timeline.setGraph(&graph);
        evaluator.request();
        timeline.resize(1000, 240);
        timeline.show();
        if (!QTest::qWaitForWindowExposed(&timeline))
            qWarning("window not exposed");
        if (!settle())
            qWarning("the graph was not evaluated");
    }
    bool settle() const { return ::settle(evaluator); }
    TimelineTrack *track() const { return timeline.track(); }
    int handle(Kind kind, int index) const { return handleOf(timeline, kind, index); }
    void drag(int h, double frames) const { dragHandle(timeline, h, frames); }
};

} // namespace

class TestOutputTimeline : public QObject
{
    Q_OBJECT

private slots:
    void segmentsFollowTheGraph();
    void boundariesAtTheRightX();
    void playheadIsLinked();
    void trimClipInAndOut();
    void trimBlendLength();
    void trimThroughSpeedAndCut();
    void withoutStackTrimIsRequested();
    void bandaiTrim();
    void followFromTheLanes();
    void screenshot();
};

void TestOutputTimeline::segmentsFollowTheGraph()
{
    Fixture f(demoLoader(), u"walk"_qs, u"punch"_qs);
    const std::shared_ptr<const ComposedMotion> composed = f.timeline.composed();
    QVERIFY(composed);
    const OutputSegments &s = f.timeline.segments();
    QCOMPARE(s.segments.size(), size_t(2));
    QCOMPARE(s.blends.size(), size_t(1));
    // The same starts and blends as the composition's own marks.
    QCOMPARE(s.segments[0].start, composed->clipStarts[0]);
    QCOMPARE(s.segments[1].start, composed->clipStarts[1]);
    QCOMPARE(s.blends[0].start, composed->transitions[0].start);
    QCOMPARE(s.blends[0].length, composed->transitions[0].length);
    QCOMPARE(s.segments[0].end, 61); // frames 10..70
    QCOMPARE(s.segments[1].start, 61 - 12);
    QCOMPARE(s.segments[1].end, composed->motion.frameCount());
    QCOMPARE(s.segments[0].in.node, f.walk);
    QCOMPARE(s.segments[0].in.parameter, u"in"_qs);
    QCOMPARE(s.segments[0].out.parameter, u"out"_qs);
    QCOMPARE(s.segments[0].out.value, 70);
    QCOMPARE(s.segments[1].in.node, f.punch);
    QCOMPARE(s.blends[0].frames.node, f.join);
    QCOMPARE(s.blends[0].frames.parameter, u"blends"_qs);
    QCOMPARE(s.blends[0].frames.index, 0);
    QCOMPARE(f.timeline.belt()->frameCount(), composed->motion.frameCount());
}

void TestOutputTimeline::boundariesAtTheRightX()
{
    Fixture f(demoLoader(), u"walk"_qs, u"punch"_qs);
    MotionBeltWidget *belt = f.timeline.belt();
    for (const double zoom : {0.0, 6.0}) {
        if (zoom > 0)
            belt->zoomAt(zoom, belt->xForFrame(40));
        const OutputSegments &s = f.timeline.segments();
        for (int i = 0; i < 2; ++i) {
            // The boundary is the left edge of the clip's first frame on the belt, and the lane's
            // bar starts there too.
            const double expected = belt->xForFrame(s.segments[size_t(i)].start) -
                                    0.5 * belt->pixelsPerFrame() + belt->x();
            QCOMPARE(f.timeline.boundaryX(s.segments[size_t(i)].start), expected);
            QVERIFY(std::abs(f.track()->segmentRect(i).left() + f.track()->x() - expected) < 0.01);
        }
        const double blendLeft = f.track()->blendRect(0).left() + f.track()->x();
        QVERIFY(std::abs(blendLeft - f.timeline.boundaryX(s.blends[0].start)) < 0.01);
    }
    // The mark is drawn: the clip colour's line crosses the strip at the second clip's start.
    belt->zoomToFit();
    const QImage image = f.timeline.grab().toImage();
    const double x =
        f.timeline.boundaryX(f.timeline.segments().segments[1].start) * image.devicePixelRatio();
    const int y = int((belt->y() + belt->stripRect().center().y()) * image.devicePixelRatio());
    bool found = false;
    for (int dx = -1; dx <= 2 && !found; ++dx) {
        const QColor c = image.pixelColor(int(x) + dx, y);
        found = c.blue() > c.red() + 50; // the Clip blue, darker
    }
    QVERIFY(found);
}

void TestOutputTimeline::playheadIsLinked()
{
    Fixture f(demoLoader(), u"walk"_qs, u"punch"_qs);
    QSignalSpy frames(&f.timeline, &OutputTimeline::frameRequested);
    f.timeline.setPlayhead(30);
    QCOMPARE(f.timeline.playhead(), 30);
    QCOMPARE(frames.size(), 0); // setting does not echo
    // A click on the lanes moves the playhead there.
    const QRectF bar = f.track()->segmentRect(1);
    QTest::mouseClick(f.track(), Qt::LeftButton, {}, bar.center().toPoint());
    QCOMPARE(frames.size(), 1);
    const int frame = frames.front().front().toInt();
    QVERIFY(frame > f.timeline.segments().segments[1].start);
    QCOMPARE(f.timeline.playhead(), frame);
    // So does the belt's ruler.
    MotionBeltWidget *belt = f.timeline.belt();
    QTest::mouseClick(belt, Qt::LeftButton, {},
                      QPoint(int(belt->xForFrame(20)), belt->rulerRect().center().y()));
    QCOMPARE(frames.back().front().toInt(), 20);
}

void TestOutputTimeline::trimClipInAndOut()
{
    Fixture f(demoLoader(), u"walk"_qs, u"punch"_qs);
    const QByteArray before = json(f.graph);
    const int frames = f.timeline.composed()->motion.frameCount();
    // The walk's start dragged 8 frames to the right: its in goes from 10 to 18.
    f.drag(f.handle(Kind::ClipIn, 0), 8);
    QVERIFY(f.settle());
    QCOMPARE(f.graph.node(f.walk)->intParameter(u"in"_qs), 18);
    QCOMPARE(f.graph.node(f.punch)->intParameter(u"in"_qs), 0);
    QCOMPARE(f.timeline.composed()->motion.frameCount(), frames - 8);
    QCOMPARE(f.stack.count(), 1);
    f.stack.undo();
    QVERIFY(f.settle());
    QCOMPARE(json(f.graph), before);
    QCOMPARE(f.timeline.composed()->motion.frameCount(), frames);
    f.stack.redo();
    QVERIFY(f.settle());
    QCOMPARE(f.graph.node(f.walk)->intParameter(u"in"_qs), 18);
    f.stack.undo();
    QVERIFY(f.settle());
    // Its end dragged 5 frames to the left: out from 70 to 65.
    f.drag(f.handle(Kind::ClipOut, 0), -5);
    QVERIFY(f.settle());
    QCOMPARE(f.graph.node(f.walk)->intParameter(u"out"_qs), 65);
    f.stack.undo();
    QVERIFY(f.settle());
    // The punch's end, "to the last frame", becomes a frame.
    const int punchFrames =
        f.timeline.segments().segments[1].end - f.timeline.segments().segments[1].start;
    f.drag(f.handle(Kind::ClipOut, 1), -10);
    QVERIFY(f.settle());
    QCOMPARE(f.graph.node(f.punch)->intParameter(u"out"_qs), punchFrames - 1 - 10);
    f.stack.undo();
    QVERIFY(f.settle());
    QCOMPARE(json(f.graph), before);
    // An in can not pass its out.
    f.drag(f.handle(Kind::ClipIn, 0), 500);
    QVERIFY(f.settle());
    QCOMPARE(f.graph.node(f.walk)->intParameter(u"in"_qs), 69);
    f.stack.undo();
    QVERIFY(f.settle());
    QCOMPARE(json(f.graph), before);
}

void TestOutputTimeline::trimBlendLength()
{
    Fixture f(demoLoader(), u"walk"_qs, u"punch"_qs);
    const QByteArray before = json(f.graph);
    // The blend's start pulled 6 frames left: 12 -> 18.
    f.drag(f.handle(Kind::BlendStart, 0), -6);
    QVERIFY(f.settle());
    QCOMPARE(f.graph.node(f.join)->intListParameter(u"blends"_qs), (QList<int>{18}));
    QCOMPARE(f.timeline.segments().blends[0].length, 18);
    f.stack.undo();
    QVERIFY(f.settle());
    QCOMPARE(json(f.graph), before);
    // Its end pushed 4 frames right lengthens it too; pushed left it shortens.
    f.drag(f.handle(Kind::BlendEnd, 0), 4);
    QVERIFY(f.settle());
    QCOMPARE(f.graph.node(f.join)->intListParameter(u"blends"_qs), (QList<int>{16}));
    f.stack.undo();
    QVERIFY(f.settle());
    f.drag(f.handle(Kind::BlendEnd, 0), -20);
    QVERIFY(f.settle());
    QCOMPARE(f.graph.node(f.join)->intListParameter(u"blends"_qs), (QList<int>{0}));
    QVERIFY(f.graph.evaluate().ok());
    f.stack.undo();
    QVERIFY(f.settle());
    QCOMPARE(json(f.graph), before);
}

void TestOutputTimeline::trimThroughSpeedAndCut()
{
    // Walk -> Speed x2 -> Blend(from) ; punch -> Cut[5, 40] -> Blend(into) -> Output.
    MotionGraph graph(demoLoader());
    const int walk = *graph.addNode(NodeKind::Clip, {}, {{u"path"_qs, u"walk"_qs}});
    const int speed = *graph.addNode(NodeKind::Speed, {}, {{u"factor"_qs, 2.0}});
    const int punch = *graph.addNode(NodeKind::Clip, {}, {{u"path"_qs, u"punch"_qs}});
    const int cut = *graph.addNode(NodeKind::Cut, {}, {{u"first"_qs, 5}, {u"last"_qs, 40}});
    const int blend = *graph.addNode(NodeKind::Blend, {}, {{u"frames"_qs, 8}});
    const int out = *graph.addNode(NodeKind::Output, {});
    for (const GraphEdge &e :
         {GraphEdge{walk, speed, 0}, GraphEdge{speed, blend, 0}, GraphEdge{punch, cut, 0},
          GraphEdge{cut, blend, 1}, GraphEdge{blend, out, 0}})
        QVERIFY(graph.connect(e));
    QVERIFY(graph.evaluate().ok());
    const std::optional<OutputSegments> s = outputSegments(graph);
    QVERIFY(s);
    QCOMPARE(s->segments.size(), size_t(2));
    QCOMPARE(s->segments[0].in.node, walk);
    QCOMPARE(s->segments[0].in.scale, 2.0);
    QCOMPARE(s->segments[1].in.node, cut);
    QCOMPARE(s->segments[1].in.parameter, u"first"_qs);
    QCOMPARE(s->segments[1].out.parameter, u"last"_qs);
    QCOMPARE(s->segments[1].out.value, 40);
    QCOMPARE(s->blends[0].frames.node, blend);
    QCOMPARE(s->blends[0].frames.parameter, u"frames"_qs);
    QCOMPARE(s->blends[0].start, s->segments[1].start);

    QUndoStack stack;
    GraphEvaluator evaluator;
    evaluator.setGraph(&graph);
    OutputTimeline timeline;
    timeline.setUndoStack(&stack);
    timeline.setEvaluator(&evaluator);
    timeline.setGraph(&graph);
    timeline.resize(1000, 240);
    timeline.show();
    QVERIFY(QTest::qWaitForWindowExposed(&timeline));
    const QByteArray before = json(graph);
    auto handle = [&](Kind kind, int index) { return handleOf(timeline, kind, index); };
    auto drag = [&](int h, double frames) { dragHandle(timeline, h, frames); };
    // Five output frames of the sped-up walk are ten of its own.
    drag(handle(Kind::ClipIn, 0), 5);
    QVERIFY(settle(evaluator));
    QCOMPARE(graph.node(walk)->intParameter(u"in"_qs), 10);
    stack.undo();
    QVERIFY(settle(evaluator));
    // The punch's end is the Cut's last.
    drag(handle(Kind::ClipOut, 1), -6);
    QVERIFY(settle(evaluator));
    QCOMPARE(graph.node(cut)->intParameter(u"last"_qs), 34);
    QCOMPARE(graph.node(punch)->intParameter(u"out"_qs), -1);
    stack.undo();
    QVERIFY(settle(evaluator));
    drag(handle(Kind::BlendStart, 0), -3);
    QVERIFY(settle(evaluator));
    QCOMPARE(graph.node(blend)->intParameter(u"frames"_qs), 11);
    stack.undo();
    QVERIFY(settle(evaluator));
    QCOMPARE(json(graph), before);
}

void TestOutputTimeline::withoutStackTrimIsRequested()
{
    MotionGraph graph(demoLoader());
    const int walk = *graph.addNode(NodeKind::Clip, {}, {{u"path"_qs, u"walk"_qs}});
    const int out = *graph.addNode(NodeKind::Output, {});
    QVERIFY(graph.connect({walk, out, 0}));
    QVERIFY(graph.evaluate().ok()); // what the timeline shows without an evaluator of its own
    OutputTimeline timeline;
    timeline.setGraph(&graph);
    timeline.resize(900, 240);
    timeline.show();
    QVERIFY(QTest::qWaitForWindowExposed(&timeline));
    QSignalSpy requests(&timeline, &OutputTimeline::trimRequested);
    const auto &handles = timeline.track()->handles();
    QCOMPARE(handles.size(), size_t(2));
    dragHandle(timeline, 0, 7);
    QCOMPARE(requests.size(), 1);
    QCOMPARE(requests.front().at(0).toInt(), walk);
    QCOMPARE(requests.front().at(1).toString(), u"in"_qs);
    QCOMPARE(requests.front().at(2).toInt(), 7);
    QCOMPARE(graph.node(walk)->intParameter(u"in"_qs), 0); // the app does it
}

void TestOutputTimeline::bandaiTrim()
{
    const QString walk = test::dataFile(
        u"bandai-namco/dataset/Bandai-Namco-Research-Motiondataset-1/data/dataset-1_walk_normal_001.bvh"_qs);
    const QString punch = test::dataFile(
        u"bandai-namco/dataset/Bandai-Namco-Research-Motiondataset-1/data/dataset-1_punch_normal_001.bvh"_qs);
    MS_REQUIRE_DATA(walk);
    MS_REQUIRE_DATA(punch);
    ClipCache cache;
    Fixture f(cache.loader(), walk, punch, 30, 150, 15);
    QVERIFY(f.timeline.composed());
    const OutputSegments &s = f.timeline.segments();
    QCOMPARE(s.segments[1].start, 121 - 15);
    const QByteArray before = json(f.graph);
    f.drag(f.handle(Kind::ClipOut, 0), -12);
    QVERIFY(f.settle());
    QCOMPARE(f.graph.node(f.walk)->intParameter(u"out"_qs), 138);
    QCOMPARE(f.timeline.segments().segments[1].start, 121 - 12 - 15);
    f.stack.undo();
    QVERIFY(f.settle());
    QCOMPARE(json(f.graph), before);
}

// A right click on a warped clip's lanes sets how far its Warp follows the drawing and whether
// it follows the sketch's timing, each an undo step; a clip with no Warp offers nothing.
void TestOutputTimeline::followFromTheLanes()
{
    Fixture f(demoLoader(), u"walk"_qs, u"punch"_qs);
    // The walk's pose at frame 40 drawn from the side, as the key of its frame 25.
    const Result<Motion> walk = demoLoader()(u"walk"_qs, 0);
    QVERIFY(walk.ok());
    const HumanoidMap map = *HumanoidMap::detect(*walk);
    const StickPose pose = map.stickPose(worldPositions(*walk, 40));
    QList<double> drawings;
    test::drawnExactly(pose, 1.4, 0.0, false).appendTo(drawings);
    const int warp = *f.graph.addNode(NodeKind::Warp, {150, 0},
                                      {{u"keys"_qs, QVariant::fromValue(QList<int>{35})},
                                       {u"times"_qs, QVariant::fromValue(QList<int>{0})},
                                       {u"follow"_qs, 1.0},
                                       {u"drawings"_qs, QVariant::fromValue(drawings)}});
    QVERIFY(f.graph.disconnect({f.walk, f.join, 0}));
    QVERIFY(f.graph.connect({f.walk, warp, 0}));
    QVERIFY(f.graph.connect({warp, f.join, 0}));
    f.evaluator.request();
    QVERIFY(f.settle());
    f.timeline.refresh();
    QCOMPARE(f.timeline.segments().segments[0].warpNode, warp);
    QVERIFY(!std::unique_ptr<QMenu>(f.timeline.segmentMenu(1)));
    std::unique_ptr<QMenu> menu(f.timeline.segmentMenu(0));
    QVERIFY(menu);
    auto *drawing = menu->findChild<QMenu *>(u"followDrawing"_qs);
    QVERIFY(drawing);
    QCOMPARE(drawing->actions().size(), 5);
    QVERIFY(drawing->actions().last()->isChecked());
    const QByteArray before = json(f.graph);
    const Motion bent = f.timeline.composed()->motion;

    drawing->actions().first()->trigger(); // 0%
    QCOMPARE(f.graph.node(warp)->doubleParameter(u"follow"_qs), 0.0);
    QVERIFY(f.settle());
    QVERIFY(f.timeline.composed());
    double moved = 0;
    for (int j = 0; j < bent.jointCount(); ++j)
        moved = std::max(moved, bent.rotation(35, j).angularDistance(
                                    f.timeline.composed()->motion.rotation(35, j)));
    QVERIFY2(moved > 0.05, qPrintable(QString::number(moved)));
    QCOMPARE(f.stack.count(), 1);

    std::unique_ptr<QMenu> again(f.timeline.segmentMenu(0));
    QAction *timing = again->findChild<QAction *>(u"followTiming"_qs);
    QVERIFY(timing && timing->isChecked());
    timing->trigger();
    QCOMPARE(f.graph.node(warp)->intParameter(u"timing"_qs), 0);
    QCOMPARE(f.stack.count(), 2);
    f.stack.undo();
    f.stack.undo();
    QVERIFY(f.settle());
    QCOMPARE(json(f.graph), before);
}

void TestOutputTimeline::screenshot()
{
    Fixture f(demoLoader(), u"walk"_qs, u"punch"_qs);
    f.timeline.resize(1100, 240);
    f.timeline.setPlayhead(40);
    // Wait for the key poses from the worker.
    QTest::qWait(100);
    QTRY_COMPARE(f.timeline.belt()->thumbnailsPending(), 0);
    const QString path = QDir::temp().filePath(u"outputtimeline.png"_qs);
    QVERIFY(f.timeline.grab().save(path));
    qInfo("output timeline: %s", qPrintable(path));
}

QTEST_MAIN(TestOutputTimeline)
#include "test_outputtimeline.moc"
