// The storyboard's timeline: keyframes sit at their times, a drag moves one in time (snapped,
// or not with Shift), past a neighbour it reorders them with their drawings, a click picks the
// keyframe, and segment starts move with their keyframes; one history undoes every edit of the
// storyboard in the order it was made, a removed keyframe coming back with its own.

#include "KeyframeTimeline.h"
#include "SketchCanvas.h"
#include "StoryboardCommands.h"
#include "StoryboardPanel.h"
#include "project/Storyboard.h"
#include "sketch/SketchFile.h"

#include <QSignalSpy>
#include <QTest>
#include <QToolBar>
#include <QToolButton>
#include <QUndoGroup>
#include <QUndoStack>

using namespace ms;

namespace {

// A press, moves and a release on the timeline, as the user drags.
void drag(KeyframeTimeline *t, QPointF from, QPointF to, Qt::KeyboardModifiers modifiers = {})
{
    QTest::mousePress(t, Qt::LeftButton, modifiers, from.toPoint());
    for (int step = 1; step <= 5; ++step)
        QTest::mouseMove(t, (from + (to - from) * step / 5.0).toPoint());
    QTest::mouseRelease(t, Qt::LeftButton, modifiers, to.toPoint());
}

Sketch sample()
{
    const Result<Sketch> s = SketchFile::read(QFINDTESTDATA("data/sketches/walk_then_punch.json"));
    return s ? *s : Sketch{};
}

// Dark pixels inside keyframe k's card on the timeline: its drawing shows.
int inkOnCard(KeyframeTimeline *t, int k)
{
    const QImage image = t->grab().toImage();
    const QRect card = t->cardRect(k).toRect().adjusted(4, 4, -4, -14);
    int ink = 0;
    for (int y = card.top(); y <= card.bottom(); ++y)
        for (int x = card.left(); x <= card.right(); ++x)
            ink += qGray(image.pixel(x * image.width() / t->width(),
                                     y * image.height() / t->height())) < 120;
    return ink;
}

// The sample shown on a panel of a usual size; returns it.
Sketch showSample(StoryboardPanel &panel)
{
    panel.resize(600, 500);
    const Sketch original = sample();
    panel.setSketch(original);
    panel.show();
    return original;
}

} // namespace

class TestStoryboard : public QObject
{
    Q_OBJECT
private slots:
    void keyframesSitAtTheirTimes();
    void dragMovesAKeyframeInTime();
    void dragPastANeighborReorders();
    void clickPicksTheKeyframe();
    void aFilesOwnSegmentsAreKept();
    void pinsOnTheRouteFollowTheirKeyframes();
    void aRouteClearedTakesItsPinsAndUndoBringsBoth();
    void segmentStartMovedFirstIsKept();
    void oneHistoryWalksBackEveryEdit();
    void removedKeyframeComesBackWithItsHistory();
    void theModelNamesKeyframesByKey();
    void aFilesOwnLayoutFollowsAddAndRemove();
    void theCurrentCardShowsItsDrawingAtOnce();
    void closeKeyframesGetCardsOfTheirOwn();
    void undoStepsSayThemselvesAgain();
    void aNarrowPanelKeepsEveryTool();
};

void TestStoryboard::keyframesSitAtTheirTimes()
{
    StoryboardPanel panel;
    panel.resize(600, 500);
    panel.setSketch(sample());
    panel.show();
    KeyframeTimeline *t = panel.timeline();
    QCOMPARE(panel.sketch().keyframes.size(), size_t(5));
    for (int k = 0; k < 5; ++k)
        QVERIFY(std::abs(t->cardRect(k).center().x() -
                         t->xForTime(panel.sketch().keyframes[k].time)) < 1e-6);
    // Later keyframes further right, and all of them inside the widget.
    for (int k = 1; k < 5; ++k)
        QVERIFY(t->cardRect(k).center().x() > t->cardRect(k - 1).center().x());
    QVERIFY(t->rect().contains(t->cardRect(4).toRect()));
    // The drawn cards show the drawings: dark ink inside each card.
    for (int k = 0; k < 5; ++k) {
        const int ink = inkOnCard(t, k);
        QVERIFY2(ink > 10,
                 qPrintable(QStringLiteral("keyframe %1: %2 ink pixels").arg(k + 1).arg(ink)));
    }
}

void TestStoryboard::dragMovesAKeyframeInTime()
{
    StoryboardPanel panel;
    panel.resize(600, 500);
    panel.setSketch(sample());
    panel.show();
    KeyframeTimeline *t = panel.timeline();
    QSignalSpy changed(&panel, &StoryboardPanel::sketchChanged);
    const double before = panel.sketch().keyframes[1].time; // 0.5 s
    const QPointF from = t->cardRect(1).center();
    // A third of the way to keyframe 3: snapped to a twentieth of a second.
    const double target = before + 0.17;
    drag(t, from, QPointF(t->xForTime(target), from.y()));
    QCOMPARE(changed.count(), 1);
    const double after = panel.sketch().keyframes[1].time;
    QVERIFY2(std::abs(after - 0.65) < 1e-9 || std::abs(after - 0.7) < 1e-9,
             qPrintable(QString::number(after)));
    QCOMPARE(panel.currentKeyframe(), 1);
    // With Shift, no snapping.
    drag(t, t->cardRect(1).center(), QPointF(t->xForTime(0.83), from.y()), Qt::ShiftModifier);
    QVERIFY(std::abs(panel.sketch().keyframes[1].time - 0.83) < 0.02);
    const double steps = panel.sketch().keyframes[1].time / 0.05;
    QVERIFY(std::abs(steps - std::round(steps)) > 1e-6); // not on the snapping grid
}

void TestStoryboard::dragPastANeighborReorders()
{
    StoryboardPanel panel;
    panel.resize(600, 500);
    Sketch sketch = sample();
    panel.setSketch(sketch);
    panel.show();
    KeyframeTimeline *t = panel.timeline();
    // Keyframe 1 (the first stride) dragged past keyframe 2 (0.5 s) to 0.75 s.
    panel.setCurrentKeyframe(0);
    const size_t strokes0 = sketch.keyframes[0].strokes.size();
    const size_t strokes1 = sketch.keyframes[1].strokes.size();
    panel.canvas()->clear(); // an undoable edit in keyframe 1's history
    QVERIFY(panel.undoStack()->canUndo());
    const QPointF from = t->cardRect(0).center();
    drag(t, from, QPointF(t->xForTime(0.75), from.y()));
    const Sketch &now = panel.sketch();
    QCOMPARE(now.keyframes[0].time, 0.5);
    QCOMPARE(now.keyframes[0].strokes.size(), strokes1); // the old second keyframe comes first
    QCOMPARE(now.keyframes[1].time, 0.75);
    QCOMPARE(now.keyframes[1].strokes.size(), size_t(0)); // the cleared one, now second
    QCOMPARE(panel.currentKeyframe(), 1); // the dragged keyframe stays the current one
    // Its history went with it: undo moves it back in time and place, then brings back its
    // drawing; redo does both again.
    panel.undoStack()->undo();
    QCOMPARE(panel.sketch().keyframes[0].time, 0.0);
    QCOMPARE(panel.sketch().keyframes[0].strokes.size(), size_t(0));
    QCOMPARE(panel.sketch().keyframes[1].strokes.size(), strokes1);
    QCOMPARE(panel.currentKeyframe(), 0);
    panel.undoStack()->undo();
    QCOMPARE(panel.sketch().keyframes[0].strokes.size(), strokes0);
    panel.undoStack()->redo();
    panel.undoStack()->redo();
    QCOMPARE(panel.sketch().keyframes[1].time, 0.75);
    QCOMPARE(panel.sketch().keyframes[1].strokes.size(), size_t(0));
    panel.undoStack()->undo(); // the last edit first: the move
    QCOMPARE(panel.sketch().keyframes[0].time, 0.0);
    QCOMPARE(panel.sketch().keyframes[0].strokes.size(), size_t(0));
    // The segments keep their keyframes: the punch still starts at the fourth.
    QCOMPARE(panel.sketch().segments, (std::vector<std::vector<int>>{{0, 1, 2}, {3, 4}}));
    // Dragging the punch's first keyframe before the walk's last moves the boundary with it.
    drag(t, t->cardRect(3).center(), QPointF(t->xForTime(0.9), from.y()));
    QCOMPARE(panel.sketch().keyframes[2].time, 0.9);
    QCOMPARE(panel.sketch().segments, (std::vector<std::vector<int>>{{0, 1}, {2, 3, 4}}));
}

void TestStoryboard::clickPicksTheKeyframe()
{
    StoryboardPanel panel;
    panel.resize(600, 500);
    panel.setSketch(sample());
    panel.show();
    KeyframeTimeline *t = panel.timeline();
    QSignalSpy changed(&panel, &StoryboardPanel::sketchChanged);
    QTest::mouseClick(t, Qt::LeftButton, {}, t->cardRect(3).center().toPoint());
    QCOMPARE(panel.currentKeyframe(), 3);
    QCOMPARE(t->current(), 3);
    QCOMPARE(changed.count(), 0); // picking is not an edit
    // And the other way: the panel's choice shows on the timeline.
    panel.setCurrentKeyframe(1);
    QCOMPARE(t->current(), 1);
}

void TestStoryboard::aFilesOwnSegmentsAreKept()
{
    // Segments that are not consecutive runs (a file's own layout) follow their keyframes.
    StoryboardPanel panel;
    panel.resize(600, 500);
    Sketch sketch = sample();
    sketch.segments = {{0, 2}, {1, 3, 4}};
    panel.setSketch(sketch);
    panel.show();
    KeyframeTimeline *t = panel.timeline();
    const QPointF from = t->cardRect(1).center();
    drag(t, from, QPointF(t->xForTime(0.6), from.y())); // in time only
    QCOMPARE(panel.sketch().segments, (std::vector<std::vector<int>>{{0, 2}, {1, 3, 4}}));
    drag(t, t->cardRect(0).center(), QPointF(t->xForTime(0.8), from.y())); // past keyframe 2
    // Keyframe 0 is now second, keyframe 1 first: {0, 2} becomes {1, 2}, {1, 3, 4} {0, 3, 4}.
    QCOMPARE(panel.sketch().segments, (std::vector<std::vector<int>>{{1, 2}, {0, 3, 4}}));
}

// A floor route's pins name keyframes by number: as keyframes are removed, put back and moved
// in time, each pin stays on its own keyframe, and what is saved reads back.
void TestStoryboard::pinsOnTheRouteFollowTheirKeyframes()
{
    Storyboard board;
    Sketch sketch;
    for (const double time : {0.0, 0.5, 1.0})
        sketch.keyframes.push_back({time, {}, {}, {}, {}});
    sketch.path.points = {{0, 0}, {4, 0}};
    sketch.path.pins = {{2, 1.0}, {0, 0.25}};
    board.reset(sketch);
    using Pins = std::vector<FloorPath::Pin>;
    QCOMPARE(board.sketch().path.pins, (Pins{{2, 1.0}, {0, 0.25}}));
    const int first = board.keyAt(0), second = board.keyAt(1);
    const SketchKeyframe middle = board.keyframe(1);
    board.removeKeyframe(1);
    QCOMPARE(board.sketch().path.pins, (Pins{{1, 1.0}, {0, 0.25}}));
    board.insertKeyframe(1, middle, second, false); // the removal undone
    QCOMPARE(board.sketch().path.pins, (Pins{{2, 1.0}, {0, 0.25}}));
    board.setTime(first, 2.0); // the first keyframe now plays last
    QCOMPARE(board.sketch().path.pins, (Pins{{1, 1.0}, {2, 0.25}}));
    board.removeKeyframe(2); // a pinned keyframe gone takes its pin with it
    QCOMPARE(board.sketch().path.pins, (Pins{{1, 1.0}}));
    const Result<Sketch> back = SketchFile::parse(SketchFile::toJson(board.sketch()));
    QVERIFY2(back.ok(), qPrintable(back.error()));
    QCOMPARE(back->path, board.sketch().path);
}

// The floor plan's edits: a route drawn anew keeps its pins along it, one cleared takes them
// with it (no pin is left where nothing can unpin it), and undo brings back both.
void TestStoryboard::aRouteClearedTakesItsPinsAndUndoBringsBoth()
{
    Storyboard board;
    board.reset(sample());
    QUndoStack stack;
    const std::vector<Eigen::Vector2d> route{{0, 0}, {10, 0}};
    stack.push(new RouteCommand(&board, route));
    const int punch = board.keyAt(board.size() - 1);
    stack.push(new PinCommand(&board, punch, 0.85));
    QCOMPARE(board.sketch().path.pins.size(), size_t(1));
    stack.push(new RouteCommand(&board, {{0, 0}, {0, 5}}));
    QCOMPARE(board.pinOf(punch), std::optional<double>(0.85));
    stack.push(new RouteCommand(&board, {}));
    QVERIFY(board.sketch().path.empty());
    QVERIFY(board.sketch().path.pins.empty() && !board.pinOf(punch));
    stack.undo();
    QCOMPARE(board.sketch().path.points.size(), size_t(2));
    QCOMPARE(board.pinOf(punch), std::optional<double>(0.85));
    stack.undo();
    QCOMPARE(board.sketch().path.points, route);
    // A share that is no number is no pin.
    board.setPin(punch, std::numeric_limits<double>::quiet_NaN());
    QCOMPARE(board.pinOf(punch), std::optional<double>(0.85));
}

void TestStoryboard::segmentStartMovedFirstIsKept()
{
    // The punch's first keyframe dragged before everything: two segments remain.
    StoryboardPanel panel;
    panel.resize(600, 500);
    Sketch sketch = sample();
    sketch.keyframes[0].time = 0.2;
    panel.setSketch(sketch);
    panel.show();
    KeyframeTimeline *t = panel.timeline();
    const QPointF from = t->cardRect(3).center();
    drag(t, from, QPointF(t->xForTime(0), from.y()));
    QCOMPARE(panel.sketch().keyframes[0].time, 0.0);
    QCOMPARE(panel.sketch().keyframes[1].time, 0.2);
    QCOMPARE(panel.sketch().segments.size(), size_t(2));
    QCOMPARE(panel.sketch().segments.front(), std::vector<int>{0});
}

// Edits on several keyframes and of the keyframes themselves are undone in the order they were
// made, whichever keyframe is shown: each undo brings its keyframe onto the canvas first.
void TestStoryboard::oneHistoryWalksBackEveryEdit()
{
    StoryboardPanel panel;
    const Sketch original = showSample(panel);
    panel.setCurrentKeyframe(1);
    panel.canvas()->clear();
    panel.addKeyframe();
    QCOMPARE(panel.currentKeyframe(), 5);
    panel.setCurrentKeyframe(0);
    panel.canvas()->clear();
    QUndoStack *history = panel.undoStack();
    QCOMPARE(history->count(), 3);

    history->undo(); // keyframe 1's drawing, where it is shown
    QCOMPARE(panel.currentKeyframe(), 0);
    QCOMPARE(panel.sketch().keyframes[0].strokes.size(), original.keyframes[0].strokes.size());
    history->undo(); // the keyframe added
    QCOMPARE(panel.sketch().keyframes.size(), size_t(5));
    panel.setCurrentKeyframe(3);
    history->undo(); // keyframe 2's drawing: it comes onto the canvas again
    QCOMPARE(panel.currentKeyframe(), 1);
    QCOMPARE(panel.canvas()->keyframe().strokes.size(), original.keyframes[1].strokes.size());
    QCOMPARE(SketchFile::toJson(panel.sketch()), SketchFile::toJson(original));
    // And forward again the same way.
    history->redo();
    history->redo();
    history->redo();
    QCOMPARE(panel.sketch().keyframes.size(), size_t(6));
    QVERIFY(panel.sketch().keyframes[0].strokes.empty());
    QVERIFY(panel.sketch().keyframes[1].strokes.empty());
}

void TestStoryboard::removedKeyframeComesBackWithItsHistory()
{
    StoryboardPanel panel;
    const Sketch original = showSample(panel);
    panel.setCurrentKeyframe(3); // the punch's first keyframe, a segment start
    panel.canvas()->clear();     // an edit in its history
    const Sketch cleared = panel.sketch();
    panel.removeKeyframe();
    QCOMPARE(panel.sketch().keyframes.size(), size_t(4));
    QVERIFY(panel.sketch().segments.empty()); // its segment start went with it

    panel.undoStack()->undo(); // back where it was, as it was when removed
    QCOMPARE(panel.currentKeyframe(), 3);
    QCOMPARE(SketchFile::toJson(panel.sketch()), SketchFile::toJson(cleared));
    panel.undoStack()->undo(); // and its own history with it
    QCOMPARE(panel.currentKeyframe(), 3);
    QCOMPARE(SketchFile::toJson(panel.sketch()), SketchFile::toJson(original));
    panel.undoStack()->redo();
    panel.undoStack()->redo();
    QCOMPARE(panel.sketch().keyframes.size(), size_t(4));
}

void TestStoryboard::undoStepsSayThemselvesAgain()
{
    // Each time the language changes the history says its steps again, macros included; a
    // stack with other children (here a plain QObject) is no trouble.
    QUndoStack stack;
    new QObject(&stack);
    int said = 0;
    TranslatedCommand::beginMacro(&stack, [&said] { return u"macro %1"_qs.arg(said++); });
    stack.push(new TranslatedCommand([&said] { return u"step %1"_qs.arg(said++); }));
    TranslatedCommand::endMacro(&stack);
    stack.push(new TranslatedCommand([] { return u"later"_qs; }));
    QCOMPARE(stack.text(0), u"macro 0"_qs);
    QCOMPARE(stack.command(0)->child(0)->text(), u"step 1"_qs);
    TranslatedCommand::retranslate(&stack);
    QCOMPARE(stack.text(0), u"macro 2"_qs);
    QCOMPARE(stack.command(0)->child(0)->text(), u"step 3"_qs);
    QCOMPARE(stack.text(1), u"later"_qs);
    // A macro someone else renamed since keeps that name.
    const_cast<QUndoCommand *>(stack.command(0))->setText(u"renamed"_qs);
    TranslatedCommand::retranslate(&stack);
    QCOMPARE(stack.text(0), u"renamed"_qs);
}

// The drawing tools do not fit a narrow panel (nor every language's words): they used to set
// its least width, and a window with less room cut the last ones off. What does not fit now
// waits behind the toolbar's » button.
void TestStoryboard::aNarrowPanelKeepsEveryTool()
{
    StoryboardPanel panel;
    auto *tools = panel.findChild<QToolBar *>(u"drawingTools"_qs);
    QVERIFY(tools);
    const int allTools = tools->sizeHint().width();
    QVERIFY2(panel.minimumSizeHint().width() < allTools,
             qPrintable(u"%1 against %2"_qs.arg(panel.minimumSizeHint().width()).arg(allTools)));
    const int narrowest = panel.minimumSizeHint().width();
    panel.resize(narrowest, 500);
    panel.show();
    QVERIFY(QTest::qWaitForWindowExposed(&panel));
    QCOMPARE(panel.width(), narrowest);
    int shown = 0;
    for (QAction *action : tools->actions())
        if (QWidget *button = tools->widgetForAction(action); button && button->isVisible())
            ++shown;
    QVERIFY2(shown < tools->actions().size(), qPrintable(QString::number(shown)));
    // Every tool is still there, and the » button that shows the others.
    for (const char *name :
         {"Draw", "Erase", "Adjust joints", "Left-limb pen", "Clear drawing", "Any limb"}) {
        bool found = false;
        for (QAction *action : tools->actions())
            found = found || action->text() == QString::fromLatin1(name);
        QVERIFY2(found, name);
    }
    auto *more = tools->findChild<QToolButton *>(u"qt_toolbar_ext_button"_qs);
    QVERIFY(more && more->isVisible());
}

QTEST_MAIN(TestStoryboard)
#include "test_storyboard.moc"

void TestStoryboard::theModelNamesKeyframesByKey()
{
    Storyboard board;
    board.reset(sample());
    QCOMPARE(board.size(), 5);
    const int walkEnd = board.keyAt(2), punch = board.keyAt(3);
    QSignalSpy laidOut(&board, &Storyboard::layoutChanged);
    QSignalSpy drawn(&board, &Storyboard::drawingChanged);
    // Past the punch's first keyframe: the key goes with the keyframe, the segment start too.
    board.setTime(walkEnd, 2.1);
    QCOMPARE(board.indexOf(walkEnd), 3);
    QCOMPARE(board.indexOf(punch), 2);
    QCOMPARE(laidOut.count(), 1);
    QCOMPARE(laidOut.last().at(0).toInt(), 3); // the moved keyframe
    QCOMPARE(board.sketch().segments, (std::vector<std::vector<int>>{{0, 1}, {2, 3, 4}}));
    // A drawing edit reaches the keyframe wherever it sits, and says which.
    const size_t strokes = board.keyframe(3).strokes.size();
    board.removeStroke(walkEnd, 0);
    QCOMPARE(board.keyframe(3).strokes.size(), strokes - 1);
    QCOMPARE(drawn.count(), 1);
    QCOMPARE(drawn.last().at(0).toInt(), 3);
    // A removed key names nothing; its edits do nothing.
    board.removeKeyframe(3);
    QCOMPARE(board.indexOf(walkEnd), -1);
    board.addStroke(walkEnd, Stroke{});
    QCOMPARE(drawn.count(), 1);
    // The last keyframe stays.
    while (board.size() > 1)
        board.removeKeyframe(0);
    board.removeKeyframe(0);
    QCOMPARE(board.size(), 1);
}

void TestStoryboard::aFilesOwnLayoutFollowsAddAndRemove()
{
    // Segments {0, 2} and {1, 3, 4}: removing keyframe 1 and putting it back keeps the layout.
    StoryboardPanel panel;
    Sketch sketch = sample();
    sketch.segments = {{0, 2}, {1, 3, 4}};
    panel.setSketch(sketch);
    panel.setCurrentKeyframe(1);
    panel.removeKeyframe();
    QCOMPARE(panel.sketch().segments, (std::vector<std::vector<int>>{{0, 1}, {2, 3}}));
    panel.undoStack()->undo();
    QCOMPARE(panel.sketch().segments, (std::vector<std::vector<int>>{{0, 2}, {1, 3, 4}}));
    // A keyframe added after the last joins the last one's segment.
    panel.addKeyframe();
    QCOMPARE(panel.sketch().segments, (std::vector<std::vector<int>>{{0, 2}, {1, 3, 4, 5}}));
}

void TestStoryboard::theCurrentCardShowsItsDrawingAtOnce()
{
    StoryboardPanel panel;
    showSample(panel);
    KeyframeTimeline *t = panel.timeline();
    panel.addKeyframe(); // an empty sixth keyframe, the current one
    QCOMPARE(panel.currentKeyframe(), 5);
    auto inkOf = [t](int k) { return inkOnCard(t, k); };
    const int empty = inkOf(5);
    // The first keyframe's drawing put on it, as a dropped pose is: the card shows it while
    // it is still the keyframe being drawn.
    panel.insertKeyframe(sample().keyframes.front(), [] { return u"pose"_qs; });
    QCOMPARE(panel.currentKeyframe(), 5);
    QVERIFY2(inkOf(5) > empty + 10, qPrintable(QStringLiteral("%1 → %2").arg(empty).arg(inkOf(5))));
}

void TestStoryboard::closeKeyframesGetCardsOfTheirOwn()
{
    // The sample's punch keyframes are 0.3 s apart: in a narrow panel their cards would lie
    // on each other. They are pushed apart, in order, and each is picked by a click.
    StoryboardPanel panel;
    panel.resize(330, 500);
    panel.setSketch(sample());
    panel.show();
    QVERIFY(QTest::qWaitForWindowExposed(&panel));
    KeyframeTimeline *t = panel.timeline();
    QVERIFY2((t->xForTime(2.3) - t->xForTime(2.0)) < t->cardRect(3).width(),
             "the panel is wide enough for the cards to sit at their times");
    for (int k = 1; k < 5; ++k) {
        QVERIFY2(!t->cardRect(k).intersects(t->cardRect(k - 1)), qPrintable(QString::number(k)));
        QVERIFY(t->rect().contains(t->cardRect(k).toRect()));
    }
    for (int k : {4, 3}) {
        QTest::mouseClick(t, Qt::LeftButton, {}, t->cardRect(k).center().toPoint());
        QCOMPARE(panel.currentKeyframe(), k);
    }
}
