// The node editor as an animator uses it: nodes added from the palette and the context menu,
// connected by dragging from socket to socket, moved, deleted, all through simulated mouse and
// key events on the viewport; every edit undone exactly (the graph's JSON as before) and
// redone; a cycle refused with its reason and the graph untouched; the inspector's fields
// editing a Cut so that the output's length changes; error badges on the failing node; and
// the editor on a composed graph over Bandai clips.

#include "DemoGraphs.h"
#include "EdgeItem.h"
#include "GraphCommands.h"
#include "NodeEditor.h"
#include "NodeEditorPanel.h"
#include "NodeInspector.h"
#include "NodeItem.h"
#include "TestData.h"
#include "compose/DrawnPose.h"
#include "graph/GraphEvaluator.h"
#include "io/MotionFile.h"

#include <QGraphicsScene>
#include <QLabel>
#include <QLineEdit>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTest>
#include <QToolBar>
#include <QUndoStack>

#include <memory>

using namespace ms;

namespace {

using test::demoLoader;

QByteArray json(const MotionGraph &graph)
{
    return test::graphJson(graph);
}

struct Fixture
{
    MotionGraph graph{demoLoader()};
    QUndoStack stack;
    GraphEvaluator evaluator;
    std::unique_ptr<NodeEditorPanel> panel = std::make_unique<NodeEditorPanel>();
    NodeEditor *editor = panel->editor();

    Fixture()
    {
        evaluator.setGraph(&graph);
        panel->setEvaluator(&evaluator);
        panel->setUndoStack(&stack);
        panel->resize(1100, 560);
        panel->setGraph(&graph);
        panel->show();
        if (!QTest::qWaitForWindowExposed(panel.get()))
            qWarning("window not exposed");
    }
    QWidget *viewport() const { return editor->viewport(); }
    QPoint view(const QPointF &scenePos) const { return editor->mapFromScene(scenePos); }
    QPoint outputOf(int id) const { return view(editor->nodeItem(id)->outputPos()); }
    QPoint inputOf(int id, int port) const { return view(editor->nodeItem(id)->inputPos(port)); }
    void drag(QPoint from, QPoint to, Qt::MouseButton button = Qt::LeftButton) const
    {
        QTest::mousePress(viewport(), button, {}, from);
        for (int i = 1; i <= 6; ++i)
            QTest::mouseMove(viewport(), from + (to - from) * i / 6);
        QTest::mouseRelease(viewport(), button, {}, to);
    }
    int add(NodeKind kind, QPointF at, const QVariantMap &parameters = {})
    {
        auto command = std::make_unique<AddNodeCommand>(&graph, kind, at, parameters);
        AddNodeCommand *added = command.get();
        if (!pushGraphCommand(&stack, std::move(command)))
            return 0;
        return added->nodeId();
    }
};

} // namespace

class TestNodeEditor : public QObject
{
    Q_OBJECT

private slots:
    void paletteAddsAndUndoRemoves();
    void connectByDraggingAndUndo();
    void cycleIsRefused();
    void pickedUpEdgeMovesOrDisconnects();
    void moveMergesIntoOneStep();
    void deleteRestoresEdgesAndIds();
    void rubberBandSelectsMany();
    void zoomAroundCursorAndPan();
    void frameAllStaysInANarrowPanel();
    void theInspectorKeepsItsWidth();
    void inspectorEditsCut();
    void inspectorSetsFollowDrawingInPercent();
    void errorBadgeOnFailingNode();
    void composedGraphOverBandai();
    void screenshot();
};

void TestNodeEditor::paletteAddsAndUndoRemoves()
{
    Fixture f;
    const QByteArray empty = json(f.graph);
    QCOMPARE(f.editor->addNodeActions().size(), int(allNodeKinds().size()));
    f.editor->addNodeActions().at(0)->trigger(); // Clip
    QCOMPARE(f.graph.nodes().size(), size_t(1));
    QCOMPARE(f.graph.nodes().front().kind, NodeKind::Clip);
    QVERIFY(f.editor->nodeItem(f.graph.nodes().front().id));
    QCOMPARE(f.editor->currentNode(), f.graph.nodes().front().id);
    const QByteArray one = json(f.graph);
    f.stack.undo();
    QCOMPARE(json(f.graph), empty);
    QCOMPARE(f.editor->scene()->items().size(), 0);
    f.stack.redo();
    QCOMPARE(json(f.graph), one);
    QVERIFY(f.editor->nodeItem(f.graph.nodes().front().id));

    // A second Output is refused, with the graph's reason.
    QSignalSpy messages(f.editor, &NodeEditor::statusMessage);
    QVERIFY(f.editor->addNode(NodeKind::Output, {0, 0}) > 0);
    QCOMPARE(f.editor->addNode(NodeKind::Output, {0, 100}), 0);
    QCOMPARE(messages.size(), 1);
    QVERIFY(messages.front().front().toString().contains(u"Output"_qs));
}

void TestNodeEditor::connectByDraggingAndUndo()
{
    Fixture f;
    const int clip = f.add(NodeKind::Clip, {0, 0}, {{u"path"_qs, u"walk"_qs}});
    const int cut = f.add(NodeKind::Cut, {260, 0});
    const int out = f.add(NodeKind::Output, {520, 0});
    f.editor->frameAll();
    const QByteArray before = json(f.graph);
    f.drag(f.outputOf(clip), f.inputOf(cut, 0));
    QCOMPARE(f.graph.edges().size(), size_t(1));
    QCOMPARE(f.graph.edges().front(), (GraphEdge{clip, cut, 0}));
    QVERIFY(f.editor->edgeItem({clip, cut, 0}));
    // From an input to an output works too.
    f.drag(f.inputOf(out, 0), f.outputOf(cut));
    QCOMPARE(f.graph.edges().size(), size_t(2));
    QVERIFY(f.graph.evaluate().ok());
    QTRY_COMPARE(f.editor->nodeItem(out)->status(), NodeItem::Status::Ok);
    const QByteArray connected = json(f.graph);
    f.stack.undo();
    f.stack.undo();
    QCOMPARE(json(f.graph), before);
    QVERIFY(!f.editor->edgeItem({clip, cut, 0}));
    f.stack.redo();
    f.stack.redo();
    QCOMPARE(json(f.graph), connected);
}

void TestNodeEditor::cycleIsRefused()
{
    Fixture f;
    const int a = f.add(NodeKind::Mirror, {0, 0});
    const int b = f.add(NodeKind::Speed, {260, 0});
    f.editor->frameAll();
    f.drag(f.outputOf(a), f.inputOf(b, 0));
    QCOMPARE(f.graph.edges().size(), size_t(1));
    const QByteArray before = json(f.graph);
    const int steps = f.stack.count();
    QSignalSpy refused(f.editor, &NodeEditor::connectionRefused);
    f.drag(f.outputOf(b), f.inputOf(a, 0));
    QCOMPARE(refused.size(), 1);
    QVERIFY2(refused.front().front().toString().contains(u"cycle"_qs),
             qPrintable(refused.front().front().toString()));
    QCOMPARE(json(f.graph), before);
    QCOMPARE(f.stack.count(), steps);
    // Into itself too.
    f.drag(f.outputOf(a), f.inputOf(a, 0));
    QCOMPARE(refused.size(), 2);
    QCOMPARE(json(f.graph), before);
}

void TestNodeEditor::pickedUpEdgeMovesOrDisconnects()
{
    Fixture f;
    const int clip = f.add(NodeKind::Clip, {0, 0}, {{u"path"_qs, u"walk"_qs}});
    const int blend = f.add(NodeKind::Blend, {260, 0});
    f.editor->frameAll();
    f.drag(f.outputOf(clip), f.inputOf(blend, 0));
    const QByteArray connected = json(f.graph);
    // Dragging the fed input to the other one moves the edge, in one undo step.
    f.drag(f.inputOf(blend, 0), f.inputOf(blend, 1));
    QCOMPARE(f.graph.edges().size(), size_t(1));
    QCOMPARE(f.graph.edges().front(), (GraphEdge{clip, blend, 1}));
    f.stack.undo();
    QCOMPARE(json(f.graph), connected);
    // Dropped on the background, it is gone.
    f.drag(f.inputOf(blend, 0), f.inputOf(blend, 0) + QPoint(-120, 140));
    QVERIFY(f.graph.edges().empty());
    f.stack.undo();
    QCOMPARE(json(f.graph), connected);
}

void TestNodeEditor::moveMergesIntoOneStep()
{
    Fixture f;
    const int id = f.add(NodeKind::Mirror, {0, 0});
    f.editor->frameAll();
    const QByteArray before = json(f.graph);
    const int steps = f.stack.count();
    NodeItem *item = f.editor->nodeItem(id);
    const QPoint title = f.view(item->mapToScene(QPointF(60, 12)));
    const QPointF from = f.graph.node(id)->position;
    f.drag(title, title + QPoint(90, 45));
    const double zoom = f.editor->zoom();
    QCOMPARE(f.stack.count(), steps + 1);
    QVERIFY(std::abs(f.graph.node(id)->position.x() - (from.x() + 90 / zoom)) <= 1.01);
    QVERIFY(std::abs(f.graph.node(id)->position.y() - (from.y() + 45 / zoom)) <= 1.01);
    QCOMPARE(item->pos(), f.graph.node(id)->position);
    f.stack.undo();
    QCOMPARE(json(f.graph), before);
    QCOMPARE(item->pos(), from);
    f.stack.redo();
    QVERIFY(f.graph.node(id)->position != from);
}

void TestNodeEditor::deleteRestoresEdgesAndIds()
{
    Fixture f;
    const int a = f.add(NodeKind::Clip, {0, 0}, {{u"path"_qs, u"walk"_qs}});
    const int b = f.add(NodeKind::Clip, {0, 160}, {{u"path"_qs, u"punch"_qs}});
    const int join = f.add(NodeKind::Concatenate, {260, 60});
    const int out = f.add(NodeKind::Output, {520, 60});
    f.editor->frameAll();
    f.drag(f.outputOf(a), f.inputOf(join, 0));
    f.drag(f.outputOf(b), f.inputOf(join, 1));
    f.drag(f.outputOf(join), f.inputOf(out, 0));
    QCOMPARE(f.graph.edges().size(), size_t(3));
    const QByteArray before = json(f.graph);
    f.editor->selectNode(join);
    f.editor->setFocus();
    QTest::keyClick(f.viewport(), Qt::Key_Delete);
    QVERIFY(!f.graph.node(join));
    QVERIFY(f.graph.edges().empty());
    f.stack.undo();
    QCOMPARE(json(f.graph), before);
    QVERIFY(f.editor->nodeItem(join));
    QVERIFY(f.editor->edgeItem({join, out, 0}));
    // An edge alone, selected.
    f.editor->scene()->clearSelection();
    f.editor->edgeItem({b, join, 1})->setSelected(true);
    f.editor->deleteSelection();
    QCOMPARE(f.graph.edges().size(), size_t(2));
    f.stack.undo();
    QCOMPARE(json(f.graph), before);
}

void TestNodeEditor::rubberBandSelectsMany()
{
    Fixture f;
    const int a = f.add(NodeKind::Mirror, {0, 0});
    const int b = f.add(NodeKind::Speed, {0, 140});
    const int c = f.add(NodeKind::Cut, {400, 0});
    f.editor->frameAll();
    const QPoint topLeft = f.view({-30, -30});
    const QPoint bottomRight = f.view({200, 260});
    f.drag(topLeft, bottomRight);
    QCOMPARE(f.editor->selectedNodes(), (QList<int>{a, b}));
    QCOMPARE(f.editor->currentNode(), -1);
    f.editor->setFocus();
    QTest::keyClick(f.viewport(), Qt::Key_Delete);
    QCOMPARE(f.graph.nodes().size(), size_t(1));
    QVERIFY(f.graph.node(c));
    f.stack.undo();
    QCOMPARE(f.graph.nodes().size(), size_t(3));
}

// Frame All leads the panel's bar, so that a dock too narrow for every node kind and the undo
// buttons still shows it (the rest go to the bar's overflow menu); it frames the graph.
void TestNodeEditor::frameAllStaysInANarrowPanel()
{
    Fixture f;
    f.editor->addNodeActions().at(0)->trigger();
    f.panel->resize(260, 400);
    QCoreApplication::processEvents();
    auto *bar = f.panel->findChild<QToolBar *>();
    QVERIFY(bar);
    QAction *frame = nullptr;
    for (QAction *action : bar->actions())
        if (action->text() == u"Frame All"_qs)
            frame = action;
    QVERIFY(frame);
    QCOMPARE(bar->actions().value(0), frame);
    QWidget *button = bar->widgetForAction(frame);
    QVERIFY(button && button->isVisible());
    f.editor->scale(0.1, 0.1);
    frame->trigger();
    QVERIFY(f.editor->transform().m11() > 0.1);
}

void TestNodeEditor::zoomAroundCursorAndPan()
{
    Fixture f;
    f.add(NodeKind::Mirror, {0, 0});
    f.editor->frameAll();
    const QPoint cursor(200, 150);
    const QPointF under = f.editor->mapToScene(cursor);
    const double zoom = f.editor->zoom();
    // The plain wheel zooms about the cursor, as node editors do.
    QWheelEvent wheel(cursor, f.viewport()->mapToGlobal(cursor), {}, {0, 240}, Qt::NoButton,
                      Qt::NoModifier, Qt::NoScrollPhase, false);
    QApplication::sendEvent(f.viewport(), &wheel);
    QVERIFY(f.editor->zoom() > zoom * 1.2);
    QVERIFY((f.editor->mapToScene(cursor) - under).manhattanLength() < 3 / f.editor->zoom());
    // A touchpad's two-finger scroll (pixel deltas) pans instead.
    const double zoomed = f.editor->zoom();
    QWheelEvent swipe(cursor, f.viewport()->mapToGlobal(cursor), {0, 40}, {0, 120}, Qt::NoButton,
                      Qt::NoModifier, Qt::ScrollUpdate, false);
    QApplication::sendEvent(f.viewport(), &swipe);
    QCOMPARE(f.editor->zoom(), zoomed);
    // Middle drag pans: the scene point follows the cursor.
    const QPointF before = f.editor->mapToScene(QPoint(300, 200));
    f.drag(QPoint(300, 200), QPoint(360, 240), Qt::MiddleButton);
    QVERIFY((f.editor->mapToScene(QPoint(360, 240)) - before).manhattanLength() < 3);
}

// Choosing nodes of other kinds does not make the inspector wider or narrower, and it leaves
// the graph most of the panel.
void TestNodeEditor::theInspectorKeepsItsWidth()
{
    Fixture f;
    f.panel->resize(560, 260);
    QList<int> nodes;
    for (const NodeKind kind : allNodeKinds())
        nodes << f.add(kind, {double(nodes.size()) * 240, 0});
    QApplication::processEvents();
    QList<int> widths;
    for (const int node : nodes) {
        f.editor->selectNode(node);
        QApplication::processEvents();
        widths << f.panel->inspector()->width();
    }
    QStringList shown{u"min "_qs +
                      QString::number(f.panel->inspector()->minimumSizeHint().width())};
    for (const int w : widths)
        shown << QString::number(w);
    for (const int w : widths)
        QVERIFY2(w == widths.front() && w <= f.panel->width() * 2 / 5,
                 qPrintable(shown.join(u", "_qs) + u" of "_qs + QString::number(f.panel->width())));
}

void TestNodeEditor::inspectorEditsCut()
{
    Fixture f;
    const int clip = f.add(NodeKind::Clip, {0, 0}, {{u"path"_qs, u"walk"_qs}});
    const int cut = f.add(NodeKind::Cut, {260, 0});
    const int out = f.add(NodeKind::Output, {520, 0});
    QVERIFY(f.editor->connectNodes({clip, cut, 0}));
    QVERIFY(f.editor->connectNodes({cut, out, 0}));
    const int whole = f.graph.evaluate().result->motion.frameCount();
    QVERIFY(whole > 40);
    f.editor->frameAll();
    // Clicking the node selects it and the inspector shows its fields.
    QTest::mouseClick(f.viewport(), Qt::LeftButton, {},
                      f.view(f.editor->nodeItem(cut)->mapToScene(QPointF(60, 12))));
    NodeInspector *inspector = f.panel->inspector();
    QCOMPARE(inspector->node(), cut);
    auto *first = qobject_cast<QSpinBox *>(inspector->field(u"first"_qs));
    auto *last = qobject_cast<QSpinBox *>(inspector->field(u"last"_qs));
    QVERIFY(first && last);
    QCOMPARE(last->value(), -1);
    QCOMPARE(last->text(), NodeInspector::tr("last frame"));
    QCOMPARE(first->minimum(), 0);
    const QByteArray before = json(f.graph);
    first->setValue(10);
    last->setValue(29);
    QCOMPARE(f.graph.evaluate().result->motion.frameCount(), 20);
    QTRY_COMPARE(f.editor->nodeItem(out)->status(), NodeItem::Status::Ok);
    // Two parameters, two steps; undo brings back the whole clip.
    f.stack.undo();
    QCOMPARE(f.graph.evaluate().result->motion.frameCount(), whole - 10);
    QCOMPARE(last->value(), -1);
    f.stack.undo();
    QCOMPARE(json(f.graph), before);
    QCOMPARE(first->value(), 0);
    // Stepping merges into one step.
    const int steps = f.stack.index();
    first->stepUp();
    first->stepUp();
    first->stepUp();
    QCOMPARE(f.stack.index(), steps + 1);
    QCOMPARE(f.graph.node(cut)->intParameter(u"first"_qs), 3);
    // A path typed into the Clip's field.
    f.editor->selectNode(clip);
    auto *path = inspector->field(u"path"_qs)->findChild<QLineEdit *>();
    QVERIFY(path);
    QCOMPARE(path->text(), u"walk"_qs);
    path->setText(u"punch"_qs);
    emit path->editingFinished();
    QCOMPARE(f.graph.node(clip)->stringParameter(u"path"_qs), u"punch"_qs);
}

// A Warp's Follow drawing is a percentage in the inspector, one undoable step, and the card
// says how far the drawing is followed; its drawn poses are shown, not typed.
void TestNodeEditor::inspectorSetsFollowDrawingInPercent()
{
    Fixture f;
    DrawnPose drawing;
    drawing.weights[size_t(toIndex(StickJoint::LeftWrist))] = DrawnPose::kRead;
    drawing.joints[size_t(toIndex(StickJoint::LeftWrist))] = {0.3, 0.2};
    QList<double> drawings;
    drawing.appendTo(drawings);
    const int warp = f.add(NodeKind::Warp, {0, 0},
                           {{u"keys"_qs, QVariant::fromValue(QList<int>{20})},
                            {u"times"_qs, QVariant::fromValue(QList<int>{0})},
                            {u"follow"_qs, 1.0},
                            {u"drawings"_qs, QVariant::fromValue(drawings)}});
    QVERIFY(warp > 0);
    f.editor->selectNode(warp);
    NodeInspector *inspector = f.panel->inspector();
    QCOMPARE(inspector->node(), warp);
    auto *follow = qobject_cast<QSpinBox *>(inspector->field(u"follow"_qs));
    QVERIFY(follow);
    QCOMPARE(follow->value(), 100);
    QCOMPARE(follow->maximum(), 100);
    auto *drawn = qobject_cast<QLabel *>(inspector->field(u"drawings"_qs));
    QVERIFY(drawn);
    QCOMPARE(drawn->text(), NodeInspector::tr("%n drawn pose(s), from the sketch", "", 1));
    QVERIFY(f.editor->nodeItem(warp)->summary().contains(
        NodeItem::tr("follows the drawing %1%").arg(100)));
    const int steps = f.stack.index();
    follow->setValue(40);
    QCOMPARE(f.graph.node(warp)->doubleParameter(u"follow"_qs), 0.4);
    QCOMPARE(f.stack.index(), steps + 1);
    QVERIFY(f.editor->nodeItem(warp)->summary().contains(
        NodeItem::tr("follows the drawing %1%").arg(40)));
    f.stack.undo();
    QCOMPARE(f.graph.node(warp)->doubleParameter(u"follow"_qs), 1.0);
    QCOMPARE(follow->value(), 100);
}

void TestNodeEditor::errorBadgeOnFailingNode()
{
    Fixture f;
    const int clip = f.add(NodeKind::Clip, {0, 0}, {{u"path"_qs, u"walk"_qs}});
    const int cut = f.add(NodeKind::Cut, {260, 0}, {{u"first"_qs, 5000}});
    const int out = f.add(NodeKind::Output, {520, 0});
    QVERIFY(f.editor->connectNodes({clip, cut, 0}));
    QVERIFY(f.editor->connectNodes({cut, out, 0}));
    QTRY_COMPARE(f.editor->nodeItem(clip)->status(), NodeItem::Status::Ok);
    QTRY_COMPARE(f.editor->nodeItem(cut)->status(), NodeItem::Status::Error);
    QCOMPARE(f.editor->nodeItem(cut)->statusMessage(), f.graph.nodeError(cut));
    QVERIFY(!f.graph.nodeError(cut).isEmpty());
    QTRY_COMPARE(f.editor->nodeItem(out)->status(), NodeItem::Status::Upstream);
    // The badge carries the error as its tooltip.
    const QList<QGraphicsItem *> children = f.editor->nodeItem(cut)->childItems();
    QCOMPARE(children.size(), 1);
    QCOMPARE(children.front()->toolTip(), f.graph.nodeError(cut));
    // Unconnected inputs are the node's own error too.
    const int blend = f.add(NodeKind::Blend, {260, 200});
    QTRY_COMPARE(f.editor->nodeItem(blend)->status(), NodeItem::Status::Error);
    QVERIFY(f.editor->nodeItem(blend)->statusMessage().contains(u"not connected"_qs));
    // Fixing the cut clears it.
    QVERIFY(pushGraphCommand(&f.stack,
                             std::make_unique<SetParameterCommand>(&f.graph, cut, u"first"_qs, 4)));
    QTRY_COMPARE(f.editor->nodeItem(cut)->status(), NodeItem::Status::Ok);
    QTRY_COMPARE(f.editor->nodeItem(out)->status(), NodeItem::Status::Ok);
}

void TestNodeEditor::composedGraphOverBandai()
{
    const QString walk = test::dataFile(
        u"bandai-namco/dataset/Bandai-Namco-Research-Motiondataset-1/data/dataset-1_walk_normal_001.bvh"_qs);
    const QString punch = test::dataFile(
        u"bandai-namco/dataset/Bandai-Namco-Research-Motiondataset-1/data/dataset-1_punch_normal_001.bvh"_qs);
    MS_REQUIRE_DATA(walk);
    MS_REQUIRE_DATA(punch);
    ClipCache cache;
    Fixture f;
    f.graph.setLoader(cache.loader());
    const int a =
        f.add(NodeKind::Clip, {0, 0}, {{u"path"_qs, walk}, {u"in"_qs, 30}, {u"out"_qs, 150}});
    const int b = f.add(NodeKind::Clip, {0, 140}, {{u"path"_qs, punch}, {u"out"_qs, 90}});
    const int join = f.add(NodeKind::Concatenate, {300, 70}, {{u"blends"_qs, QVariantList{12}}});
    const int out = f.add(NodeKind::Output, {560, 70});
    f.editor->frameAll();
    f.drag(f.outputOf(a), f.inputOf(join, 0));
    f.drag(f.outputOf(b), f.inputOf(join, 1));
    f.drag(f.outputOf(join), f.inputOf(out, 0));
    const GraphEvaluation result = f.graph.evaluate();
    QVERIFY2(result.ok(), qPrintable(result.error));
    QCOMPARE(result.result->motion.frameCount(), 121 + 91 - 12);
    for (const int id : {a, b, join, out})
        QTRY_COMPARE(f.editor->nodeItem(id)->status(), NodeItem::Status::Ok);
    // Undoing the three connections and the four nodes empties the graph.
    while (f.stack.canUndo())
        f.stack.undo();
    QVERIFY(f.graph.nodes().empty());
}

void TestNodeEditor::screenshot()
{
    Fixture f;
    f.panel->resize(1100, 460);
    const int a = f.add(NodeKind::Clip, {0, 0}, {{u"path"_qs, u"walk"_qs}, {u"in"_qs, 10}});
    const int b = f.add(NodeKind::Clip, {0, 150}, {{u"path"_qs, u"punch"_qs}});
    const int speed = f.add(NodeKind::Speed, {250, 150}, {{u"factor"_qs, 1.25}});
    const int join = f.add(NodeKind::Concatenate, {500, 60}, {{u"blends"_qs, QVariantList{12}}});
    const int out = f.add(NodeKind::Output, {750, 60});
    f.add(NodeKind::Cut, {250, 300}, {{u"first"_qs, 400}});
    QVERIFY(f.editor->connectNodes({a, join, 0}));
    QVERIFY(f.editor->connectNodes({b, speed, 0}));
    QVERIFY(f.editor->connectNodes({speed, join, 1}));
    QVERIFY(f.editor->connectNodes({join, out, 0}));
    f.editor->frameAll();
    f.editor->selectNode(join);
    QTest::qWait(50);
    const QString path = QDir::temp().filePath(u"nodeeditor.png"_qs);
    QVERIFY(f.panel->grab().save(path));
    qInfo("node editor: %s", qPrintable(path));
}

QTEST_MAIN(TestNodeEditor)
#include "test_nodeeditor.moc"
