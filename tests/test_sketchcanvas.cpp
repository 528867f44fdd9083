// The keyframe canvas as an animator uses it: strokes drawn with the mouse (or a tablet) land
// in the keyframe with their times, the drawing is read after every edit, each stroke is one
// undo step, the eraser and clear are undoable, the left-limb pen marks strokes, a dragged
// joint becomes a placed joint, and a drawing that is no stick figure says why.

#include "SketchCanvas.h"
#include "project/Storyboard.h"
#include "sketch/SketchFile.h"

#include <QImage>
#include <QMenu>
#include <QPointingDevice>
#include <QSignalSpy>
#include <QTabletEvent>
#include <QTest>
#include <QUndoStack>

#include <memory>

using namespace ms;
using S = StickJoint;
using Vec2 = Eigen::Vector2d;

namespace {

const QString kSketchDir = QStringLiteral(MOTIONSKETCH_SOURCE_DIR "/tests/data/sketches");

std::vector<Stroke> fileStrokes(const QString &name)
{
    const Result<Sketch> sketch = SketchFile::read(kSketchDir + u'/' + name);
    if (!sketch || sketch->keyframes.empty())
        qFatal("cannot read %s: %s", qPrintable(name), qPrintable(sketch.error()));
    return sketch->keyframes.front().strokes;
}

bool samePoints(const Stroke &a, const Stroke &b)
{
    if (a.points.size() != b.points.size() || a.pen != b.pen)
        return false;
    for (size_t i = 0; i < a.points.size(); ++i)
        if (a.points[i].position != b.points[i].position)
            return false;
    return true;
}

Vec2 joint(const SketchJoints &joints, S j)
{
    return joints[toIndex(j)];
}

} // namespace

class TestSketchCanvas : public QObject
{
    Q_OBJECT

private:
    std::unique_ptr<QUndoStack> m_stack;
    std::unique_ptr<SketchCanvas> m_canvas;

    QPoint at(const Vec2 &scene) const
    {
        return m_canvas->mapFromScene(QPointF(scene.x(), scene.y()));
    }

    // Presses at the first point, moves through the others, releases at the last.
    void drag(const std::vector<Vec2> &points, Qt::MouseButton button = Qt::LeftButton)
    {
        QWidget *viewport = m_canvas->viewport();
        QTest::mousePress(viewport, button, {}, at(points.front()));
        for (size_t i = 1; i < points.size(); ++i)
            QTest::mouseMove(viewport, at(points[i]));
        QTest::mouseRelease(viewport, button, {}, at(points.back()));
    }
    void draw(const Stroke &stroke)
    {
        std::vector<Vec2> points;
        for (const StrokePoint &p : stroke.points)
            points.push_back(p.position);
        drag(points);
    }
    void drawFigure()
    {
        for (const Stroke &stroke : fileStrokes(u"standing_circle_head.json"_qs))
            draw(stroke);
    }
    void click(const Vec2 &scene, Qt::MouseButton button)
    {
        QTest::mouseClick(m_canvas->viewport(), button, {}, at(scene));
    }

private slots:
    void init()
    {
        m_stack = std::make_unique<QUndoStack>();
        m_canvas = std::make_unique<SketchCanvas>();
        m_canvas->setUndoStack(m_stack.get());
        m_canvas->resize(820, 820); // about two viewport pixels per canvas pixel
        m_canvas->show();
        QVERIFY(QTest::qWaitForWindowExposed(m_canvas.get()));
    }

    void cleanup()
    {
        m_canvas.reset();
        m_stack.reset();
    }

    void drawnStrokesLandInTheKeyframe()
    {
        QSignalSpy changed(m_canvas.get(), &SketchCanvas::keyframeChanged);
        const std::vector<Stroke> source = fileStrokes(u"standing_circle_head.json"_qs);
        drawFigure();
        const SketchKeyframe &keyframe = m_canvas->keyframe();
        QCOMPARE(keyframe.strokes.size(), source.size());
        QCOMPARE(changed.count(), int(source.size()));
        QCOMPARE(m_stack->count(), int(source.size()));
        for (size_t s = 0; s < source.size(); ++s) {
            const Stroke &drawn = keyframe.strokes[s];
            QCOMPARE(drawn.pen, Pen::Body);
            QCOMPARE(drawn.points.size(), source[s].points.size()); // 8 px apart: none dropped
            QCOMPARE(drawn.points.front().time, 0.0);
            for (size_t i = 0; i < drawn.points.size(); ++i) {
                QVERIFY((drawn.points[i].position - source[s].points[i].position).norm() < 0.75);
                QCOMPARE(drawn.points[i].pressure, -1.0); // a mouse has no pressure
                if (i > 0)
                    QVERIFY(drawn.points[i].time > drawn.points[i - 1].time);
            }
        }
    }

    void closePointsAreDropped()
    {
        drag({{100, 100}, {100.4, 100}, {100.8, 100}, {120, 100}, {140, 100}});
        QCOMPARE(m_canvas->keyframe().strokes.front().points.size(), size_t(3));
    }

    void theOverlayShowsTheRecognizedFigure()
    {
        QVERIFY(!m_canvas->recognition().ok()); // an empty canvas
        QVERIFY(m_canvas->statusText().isEmpty());
        drawFigure();
        QVERIFY2(m_canvas->recognition().ok(), qPrintable(m_canvas->recognition().error()));
        QVERIFY(m_canvas->statusText().isEmpty());
        const std::optional<SketchJoints> shown = m_canvas->shownJoints();
        QVERIFY(shown);
        QCOMPARE(*shown, m_canvas->recognition()->joints);
        // Left and right of a plain drawing are arbitrary: either assignment will do.
        const std::pair<S, Vec2> expected[] = {
            {S::Neck, {200, 100}},       {S::Pelvis, {200, 210}},    {S::LeftElbow, {168, 152}},
            {S::LeftWrist, {158, 212}},  {S::LeftKnee, {180, 280}},  {S::LeftAnkle, {184, 350}},
            {S::RightElbow, {232, 152}}, {S::RightAnkle, {216, 350}}};
        for (const auto &[j, where] : expected) {
            const double error = std::min((joint(*shown, j) - where).norm(),
                                          (joint(*shown, mirrored(j)) - where).norm());
            QVERIFY2(error < 15, qPrintable(stickJointName(j)));
        }
    }

    void undoAndRedoGoStrokeByStroke()
    {
        drawFigure();
        const std::vector<Stroke> all = m_canvas->keyframe().strokes;
        QSignalSpy changed(m_canvas.get(), &SketchCanvas::keyframeChanged);
        m_stack->undo();
        QCOMPARE(m_canvas->keyframe().strokes.size(), all.size() - 1);
        QVERIFY(!m_canvas->recognition().ok()); // one leg short
        m_stack->undo();
        QCOMPARE(m_canvas->keyframe().strokes.size(), all.size() - 2);
        m_stack->redo();
        m_stack->redo();
        QCOMPARE(m_canvas->keyframe().strokes.size(), all.size());
        QVERIFY(samePoints(m_canvas->keyframe().strokes.back(), all.back()));
        QVERIFY(m_canvas->recognition().ok());
        QCOMPARE(changed.count(), 4);
    }

    void theEraserRemovesTheStrokeUnderTheCursor()
    {
        drawFigure();
        const std::vector<Stroke> all = m_canvas->keyframe().strokes;
        // Right button, on the first leg's thigh.
        click(all[4].points[5].position, Qt::RightButton);
        QCOMPARE(m_canvas->keyframe().strokes.size(), all.size() - 1);
        QVERIFY(samePoints(m_canvas->keyframe().strokes[4], all[5]));
        // The eraser tool, on the trunk.
        m_canvas->setTool(SketchCanvas::Tool::Erase);
        click({200, 160}, Qt::LeftButton);
        QCOMPARE(m_canvas->keyframe().strokes.size(), all.size() - 2);
        QVERIFY(samePoints(m_canvas->keyframe().strokes[1], all[2]));
        // Nothing under the cursor: nothing erased, no undo step.
        const int steps = m_stack->count();
        click({350, 30}, Qt::LeftButton);
        QCOMPARE(m_stack->count(), steps);
        // Each erase is undone on its own, back into its place.
        m_stack->undo();
        QVERIFY(samePoints(m_canvas->keyframe().strokes[1], all[1]));
        m_stack->undo();
        QCOMPARE(m_canvas->keyframe().strokes.size(), all.size());
        for (size_t s = 0; s < all.size(); ++s)
            QVERIFY(samePoints(m_canvas->keyframe().strokes[s], all[s]));
    }

    void clearIsOneUndoStep()
    {
        drawFigure();
        const std::vector<Stroke> all = m_canvas->keyframe().strokes;
        QVERIFY(m_canvas->clearAction()->isEnabled());
        m_canvas->clearAction()->trigger();
        QVERIFY(m_canvas->keyframe().strokes.empty());
        QVERIFY(!m_canvas->clearAction()->isEnabled());
        m_stack->undo();
        QCOMPARE(m_canvas->keyframe().strokes.size(), all.size());
        for (size_t s = 0; s < all.size(); ++s)
            QVERIFY(samePoints(m_canvas->keyframe().strokes[s], all[s]));
        QVERIFY(m_canvas->recognition().ok());
    }

    void theLeftPenMarksStrokes()
    {
        QSignalSpy toggled(m_canvas.get(), &SketchCanvas::leftPenChanged);
        m_canvas->leftPenAction()->trigger();
        QVERIFY(m_canvas->leftPen());
        QCOMPARE(toggled.count(), 1);
        drag({{100, 100}, {120, 120}, {140, 140}});
        m_canvas->setLeftPen(false);
        QVERIFY(!m_canvas->leftPenAction()->isChecked());
        drag({{200, 100}, {220, 120}, {240, 140}});
        QCOMPARE(m_canvas->keyframe().strokes.at(0).pen, Pen::Left);
        QCOMPARE(m_canvas->keyframe().strokes.at(1).pen, Pen::Body);
    }

    void aTabletGivesPressureAndTime()
    {
        const QPointingDevice stylus(
            u"test stylus"_qs, 1000, QInputDevice::DeviceType::Stylus,
            QPointingDevice::PointerType::Pen,
            QInputDevice::Capability::Position | QInputDevice::Capability::Pressure, 1, 3);
        const double pressures[] = {0.2, 0.5, 0.9, 0.4};
        for (int i = 0; i <= 4; ++i) {
            const QEvent::Type type = i == 0   ? QEvent::TabletPress
                                      : i == 4 ? QEvent::TabletRelease
                                               : QEvent::TabletMove;
            const QPointF pos = at({100.0 + 20 * std::min(i, 3), 200});
            QTabletEvent event(type, &stylus, pos, m_canvas->viewport()->mapToGlobal(pos),
                               i == 4 ? 0.0 : pressures[i], 0, 0, 0, 0, 0, {}, Qt::LeftButton,
                               i == 4 ? Qt::NoButton : Qt::LeftButton);
            event.setTimestamp(5000 + 10 * i);
            QCoreApplication::sendEvent(m_canvas->viewport(), &event);
            QVERIFY(event.isAccepted());
        }
        QCOMPARE(m_canvas->keyframe().strokes.size(), size_t(1));
        const Stroke &stroke = m_canvas->keyframe().strokes.front();
        QCOMPARE(stroke.points.size(), size_t(4)); // the release's zero pressure is not a point
        for (int i = 0; i < 4; ++i) {
            QVERIFY(std::abs(stroke.points[size_t(i)].pressure - pressures[i]) < 1e-6);
            QCOMPARE(stroke.points[size_t(i)].time, 10.0 * i);
        }
    }

    void aDraggedJointIsPlaced()
    {
        drawFigure();
        QVERIFY(m_canvas->recognition().ok());
        const SketchJoints recognized = m_canvas->recognition()->joints;
        const Vec2 elbow = joint(recognized, S::LeftElbow);
        const int steps = m_stack->count();
        m_canvas->setTool(SketchCanvas::Tool::Joints);
        drag({elbow, elbow + Vec2(10, -4), elbow + Vec2(30, -10)});
        QCOMPARE(m_stack->count(), steps + 1);
        const std::optional<SketchJoints> &placed = m_canvas->keyframe().joints;
        QVERIFY(placed);
        QVERIFY((joint(*placed, S::LeftElbow) - (elbow + Vec2(30, -10))).norm() < 0.75);
        for (int j = 0; j < kStickJointCount; ++j)
            if (j != toIndex(S::LeftElbow))
                QCOMPARE((*placed)[size_t(j)], recognized[size_t(j)]);
        QCOMPARE(m_canvas->shownJoints(), placed); // the overlay follows the placed joints
        QVERIFY(!m_canvas->statusText().isEmpty());
        QVERIFY(m_canvas->resetJointsAction()->isEnabled());

        m_stack->undo();
        QVERIFY(!m_canvas->keyframe().joints);
        QCOMPARE(m_canvas->shownJoints(), std::optional(recognized));
        m_stack->redo();
        QVERIFY(m_canvas->keyframe().joints);

        // The Neck carries the shoulders with it.
        const Vec2 neck = joint(recognized, S::Neck);
        drag({neck, neck + Vec2(0, 10), neck + Vec2(0, 20)});
        const SketchJoints &again = *m_canvas->keyframe().joints;
        QVERIFY((joint(again, S::Neck) - (neck + Vec2(0, 20))).norm() < 0.75);
        QCOMPARE(joint(again, S::LeftShoulder), joint(again, S::Neck));
        QCOMPARE(joint(again, S::RightShoulder), joint(again, S::Neck));
        QVERIFY((joint(again, S::LeftElbow) - (elbow + Vec2(30, -10))).norm() < 0.75);

        // Reset joints is one more undo step.
        m_canvas->resetJointsAction()->trigger();
        QVERIFY(!m_canvas->keyframe().joints);
        QVERIFY(!m_canvas->resetJointsAction()->isEnabled());
        m_stack->undo();
        QVERIFY(m_canvas->keyframe().joints);
    }

    void aJointsToolPressAwayFromDotsDoesNothing()
    {
        drawFigure();
        const int steps = m_stack->count();
        m_canvas->setTool(SketchCanvas::Tool::Joints);
        drag({{350, 350}, {360, 360}, {370, 370}});
        QCOMPARE(m_stack->count(), steps);
        QVERIFY(!m_canvas->keyframe().joints);
    }

    void aDrawingThatIsNoFigureSaysWhy()
    {
        std::vector<Vec2> line;
        for (int i = 0; i <= 20; ++i)
            line.push_back({100.0 + 10 * i, 200});
        drag(line);
        QVERIFY(!m_canvas->recognition().ok());
        QVERIFY(!m_canvas->recognition().error().isEmpty());
        QVERIFY2(m_canvas->statusText().contains(m_canvas->recognition().error()),
                 qPrintable(m_canvas->statusText()));
        QVERIFY(!m_canvas->shownJoints());
    }

    // An upper body drawn with the mouse is read as a partial figure, and the canvas says what
    // the search leaves out; drawing the legs makes it whole again.
    void aPartialFigureSaysWhatIsLeftOut()
    {
        const std::vector<Stroke> strokes = fileStrokes(u"standing_circle_head.json"_qs);
        for (size_t k = 0; k < 4; ++k) // head, trunk and the arms
            draw(strokes[k]);
        QVERIFY2(m_canvas->recognition().ok(), qPrintable(m_canvas->statusText()));
        QVERIFY(m_canvas->recognition()->partial());
        QVERIFY2(m_canvas->statusText().contains(u"upper body only"_qs),
                 qPrintable(m_canvas->statusText()));
        QVERIFY(m_canvas->shownJoints());
        // Placing its joints by hand keeps the legs out of the search (marked any), in one
        // undo step; the missing knees have no dot to drag.
        const SketchJoints read = m_canvas->recognition()->joints;
        m_canvas->setTool(SketchCanvas::Tool::Joints);
        const int steps = m_stack->count();
        const Vec2 knee = joint(read, S::LeftKnee);
        drag({knee, knee + Vec2(20, 0)});
        QCOMPARE(m_stack->count(), steps);
        const Vec2 elbow = joint(read, S::LeftElbow);
        drag({elbow, elbow + Vec2(10, -4), elbow + Vec2(20, -8)});
        QCOMPARE(m_stack->count(), steps + 1);
        QVERIFY(m_canvas->keyframe().joints);
        QVERIFY(m_canvas->keyframe().anyLimbs.legs);
        QVERIFY(!m_canvas->keyframe().anyLimbs.leftArm && !m_canvas->keyframe().anyLimbs.rightArm);
        m_stack->undo();
        QVERIFY(!m_canvas->keyframe().joints);
        QVERIFY(!m_canvas->keyframe().anyLimbs.legs);
        m_canvas->setTool(SketchCanvas::Tool::Draw);
        for (size_t k = 4; k < strokes.size(); ++k)
            draw(strokes[k]);
        QVERIFY(m_canvas->recognition().ok());
        QVERIFY(!m_canvas->recognition()->partial());
        QVERIFY(m_canvas->statusText().isEmpty());
    }

    // Marking drawn legs as "any" is one undo step: the figure is then read as partial, and the
    // mark goes with the keyframe.
    void limbsMarkedAnyAreLeftOut()
    {
        drawFigure();
        QVERIFY(m_canvas->recognition().ok());
        QVERIFY(!m_canvas->recognition()->partial());
        const int before = m_stack->count();
        QAction *legs = m_canvas->anyLimbsMenu()->actions().at(2);
        legs->trigger();
        QCOMPARE(m_stack->count(), before + 1);
        QVERIFY(m_canvas->keyframe().anyLimbs.legs);
        QVERIFY(m_canvas->recognition()->partial());
        QCOMPARE(m_canvas->recognition()->missingLimbs(), QStringList{u"legs"_qs});
        QVERIFY(m_canvas->statusText().contains(u"legs are not searched"_qs));
        m_stack->undo();
        QVERIFY(!m_canvas->keyframe().anyLimbs.legs);
        QVERIFY(!legs->isChecked());
        QVERIFY(!m_canvas->recognition()->partial());
        m_stack->redo();
        QVERIFY(legs->isChecked());
    }

    void showingAKeyframeAndOnionSkinAreNoEdits()
    {
        const Result<Sketch> read = SketchFile::read(kSketchDir + u"/standing_circle_head.json"_qs);
        QVERIFY(read);
        // The drawing and an empty keyframe after it, on the canvas's storyboard.
        Sketch sketch = *read;
        sketch.keyframes.resize(1);
        sketch.keyframes.emplace_back().time = 0.5;
        Storyboard storyboard;
        storyboard.reset(sketch);
        m_canvas->setStoryboard(&storyboard);
        QSignalSpy changed(m_canvas.get(), &SketchCanvas::keyframeChanged);
        QCOMPARE(m_canvas->keyframe().strokes.size(), sketch.keyframes.front().strokes.size());
        QVERIFY(m_canvas->recognition().ok());
        QCOMPARE(m_stack->count(), 0);
        QCOMPARE(changed.count(), 0);

        // The onion skin is painted (faintly) but is not part of the keyframe.
        m_canvas->showKeyframe(storyboard.keyAt(1));
        QCOMPARE(changed.count(), 0);
        const SketchKeyframe previous = sketch.keyframes.front();
        m_canvas->setOnionSkin(&previous);
        QVERIFY(m_canvas->keyframe().strokes.empty());
        const QImage image = m_canvas->viewport()->grab().toImage();
        const QColor onTrunk = image.pixelColor(at({200, 160}));
        QVERIFY2(onTrunk != QColor(Qt::white) && onTrunk.lightness() > 150,
                 qPrintable(onTrunk.name()));
        QCOMPARE(image.pixelColor(at({300, 330})), QColor(Qt::white));
        m_canvas->setOnionSkin(nullptr);
        QCOMPARE(m_canvas->viewport()->grab().toImage().pixelColor(at({200, 160})),
                 QColor(Qt::white));
        m_canvas->setStoryboard(nullptr); // before the storyboard goes
    }

    // The trail tool: a stroke from a hand says how that hand moves. It is no stroke of the
    // figure (the reading stays), one undo step; a second trail of the hand replaces the first,
    // the eraser takes it, clear takes it with the drawing; one drawn far from the figure is
    // refused with a reason.
    void aTrailLeavesTheJointItStartsOn()
    {
        drawFigure();
        QVERIFY(m_canvas->recognition().ok());
        const SketchJoints joints = m_canvas->recognition()->joints;
        const size_t strokes = m_canvas->keyframe().strokes.size();
        const int steps = m_stack->count();
        m_canvas->trailAction()->trigger();
        QCOMPARE(m_canvas->tool(), SketchCanvas::Tool::Trail);
        // From a few pixels off the right wrist, sweeping out and up.
        const Vec2 wrist = joint(joints, S::RightWrist);
        std::vector<Vec2> sweep;
        for (int i = 0; i <= 12; ++i)
            sweep.push_back(wrist + Vec2(4 + 6 * i, -3 - 0.4 * i * i));
        drag(sweep);
        QCOMPARE(m_stack->count(), steps + 1);
        QCOMPARE(m_canvas->keyframe().strokes.size(), strokes);
        QCOMPARE(m_canvas->keyframe().trails.size(), size_t(1));
        const Trail &trail = m_canvas->keyframe().trails[0];
        QCOMPARE(trail.joint, S::RightWrist);
        QVERIFY((trail.points.front() - sweep.front()).norm() < 1);
        QVERIFY((trail.points.back() - sweep.back()).norm() < 1);
        QVERIFY(m_canvas->recognition().ok());
        QVERIFY(m_stack->undoText().contains(u"trail"_qs));

        // Again from the same hand, the other way: it replaces the first.
        drag(std::vector<Vec2>(sweep.begin(), sweep.begin() + 6));
        QCOMPARE(m_canvas->keyframe().trails.size(), size_t(1));
        QCOMPARE(m_canvas->keyframe().trails[0].points.size(), size_t(6));
        // From the pelvis: a second trail.
        const Vec2 pelvis = joint(joints, S::Pelvis);
        drag({pelvis, pelvis + Vec2(30, 2), pelvis + Vec2(60, 8), pelvis + Vec2(90, 20)});
        QCOMPARE(m_canvas->keyframe().trails.size(), size_t(2));
        QCOMPARE(m_canvas->keyframe().trails[1].joint, S::Pelvis);

        // Far from every joint: nothing is added, and the canvas says why.
        const int before = m_stack->count();
        drag({{20, 380}, {60, 380}, {100, 375}});
        QCOMPARE(m_stack->count(), before);
        QVERIFY2(m_canvas->statusText().contains(u"hand, a foot or the pelvis"_qs),
                 qPrintable(m_canvas->statusText()));

        // The eraser takes the trail under it, not the stroke beneath.
        m_canvas->setTool(SketchCanvas::Tool::Erase);
        QVERIFY(m_canvas->statusText().contains(u"hand, a foot"_qs)); // until the next gesture
        click(pelvis + Vec2(60, 8), Qt::LeftButton);
        QVERIFY(m_canvas->statusText().isEmpty());
        QCOMPARE(m_canvas->keyframe().trails.size(), size_t(1));
        QCOMPARE(m_canvas->keyframe().strokes.size(), strokes);
        m_stack->undo();
        QCOMPARE(m_canvas->keyframe().trails.size(), size_t(2));

        // Clear takes the trails with the strokes; undo brings all back.
        m_canvas->clearAction()->trigger();
        QVERIFY(m_canvas->keyframe().trails.empty() && m_canvas->keyframe().strokes.empty());
        m_stack->undo();
        QCOMPARE(m_canvas->keyframe().trails.size(), size_t(2));
        // Back to before the first trail.
        while (m_stack->count() > steps && m_stack->canUndo() && m_stack->index() > steps)
            m_stack->undo();
        QVERIFY(m_canvas->keyframe().trails.empty());
        QCOMPARE(m_canvas->keyframe().strokes.size(), strokes);
    }

    // Without a figure read there is no joint for a trail to leave.
    void aTrailNeedsAFigure()
    {
        m_canvas->setTool(SketchCanvas::Tool::Trail);
        drag({{100, 100}, {150, 110}, {200, 130}});
        QVERIFY(m_canvas->keyframe().trails.empty());
        QCOMPARE(m_stack->count(), 0);
        QVERIFY2(m_canvas->statusText().contains(u"Draw the figure first"_qs),
                 qPrintable(m_canvas->statusText()));
    }

    void withoutAStackEditsStillApply()
    {
        m_canvas->setUndoStack(nullptr);
        drag({{100, 100}, {120, 120}, {140, 140}});
        QCOMPARE(m_canvas->keyframe().strokes.size(), size_t(1));
        QCOMPARE(m_stack->count(), 0);
    }
};

QTEST_MAIN(TestSketchCanvas)
#include "test_sketchcanvas.moc"
