#include "NodeEditor.h"

#include "EdgeItem.h"
#include "GraphCommands.h"
#include "NodeItem.h"
#include "graph/GraphEvaluator.h"

#include <QAction>
#include <QContextMenuEvent>
#include <QMenu>
#include <QPainter>
#include <QScrollBar>
#include <QTimer>
#include <QUndoStack>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>
#include <utility>

namespace ms {

namespace {

constexpr double kMinZoom = 0.25, kMaxZoom = 3.0;
constexpr double kWheelZoomPerStep = 1.15;
constexpr int kFlashMs = 500;

QIcon swatch(const QColor &color)
{
    QPixmap pixmap(32, 32);
    pixmap.fill(Qt::transparent);
    QPainter painter(&pixmap);
    painter.setRenderHint(QPainter::Antialiasing);
    painter.setPen(color.darker(130));
    painter.setBrush(color);
    painter.drawRoundedRect(QRectF(5, 5, 22, 22), 5, 5);
    return QIcon(pixmap);
}

} // namespace

NodeEditor::NodeEditor(QWidget *parent)
    : QGraphicsView(parent), m_scene(new NodeEditorScene(this)), m_ownStack(new QUndoStack(this)),
      m_stack(m_ownStack)
{
    setScene(m_scene);
    setRenderHints(QPainter::Antialiasing | QPainter::TextAntialiasing);
    setDragMode(RubberBandDrag);
    setRubberBandSelectionMode(Qt::IntersectsItemShape);
    setTransformationAnchor(NoAnchor);
    setViewportUpdateMode(SmartViewportUpdate);
    setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    setVerticalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    setFrameShape(QFrame::NoFrame);
    connect(m_scene, &QGraphicsScene::selectionChanged, this, &NodeEditor::onSelectionChanged);
    connect(m_scene, &NodeEditorScene::nodeMoved, this, &NodeEditor::nodeMoved);
    connectGraphChanges(m_stack, this, [this](GraphChange) { sync(); });
    for (const NodeKind kind : allNodeKinds()) {
        auto *action = new QAction(swatch(nodeKindColor(kind)), QString(), this);
        action->setData(int(kind));
        connect(action, &QAction::triggered, this, [this, kind] {
            // In the middle of the view, a little further on for each node already there.
            QPointF at = mapToScene(viewport()->rect().center()) - QPointF(92, 40);
            const QHash<int, NodeItem *> &nodes = m_scene->nodeItems();
            while (std::any_of(nodes.begin(), nodes.end(), [&](const NodeItem *n) {
                return (n->pos() - at).manhattanLength() < 8;
            }))
                at += QPointF(24, 24);
            addNode(kind, at);
        });
        m_addActions << action;
    }
    retranslateUi();
    centerOn(300, 150);
}

void NodeEditor::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange)
        retranslateUi();
    QGraphicsView::changeEvent(event);
}

// The palette's names, and the cards' titles and footers, in the language now in use.
void NodeEditor::retranslateUi()
{
    for (QAction *action : std::as_const(m_addActions)) {
        const auto kind = NodeKind(action->data().toInt());
        action->setText(nodeKindTitle(kind));
        action->setToolTip(tr("Add a %1 node").arg(nodeKindTitle(kind)));
    }
    m_scene->updateStatuses(m_graph);
    m_scene->update();
}

NodeEditor::~NodeEditor()
{
    // The scene deletes the items after this editor is gone: nothing of theirs may call back.
    disconnect(m_scene, nullptr, this, nullptr);
}

void NodeEditor::setGraph(MotionGraph *graph)
{
    m_graph = graph;
    m_syncing = true;
    m_scene->clearGraph();
    m_syncing = false;
    sync();
    m_keepFramed = true; // and framed again once the editor has its size
    frameAll();
}

void NodeEditor::setUndoStack(QUndoStack *stack)
{
    if (m_stack)
        disconnect(m_stack, nullptr, this, nullptr);
    m_stack = stack ? stack : m_ownStack;
    connectGraphChanges(m_stack, this, [this](GraphChange) { sync(); });
}

void NodeEditor::setEvaluator(GraphEvaluator *evaluator)
{
    if (m_evaluator)
        disconnect(m_evaluator, nullptr, this, nullptr);
    m_evaluator = evaluator;
    if (!evaluator)
        return;
    auto show = [this] {
        m_scene->setEvaluating(m_evaluator && m_evaluator->isBusy());
        m_scene->updateStatuses(m_graph);
    };
    connect(evaluator, &GraphEvaluator::evaluated, this, show);
    connect(evaluator, &GraphEvaluator::busyChanged, this, show);
    show();
}

void NodeEditor::selectNode(int id)
{
    m_scene->clearSelection();
    if (NodeItem *item = nodeItem(id))
        item->setSelected(true);
}

double NodeEditor::zoom() const
{
    return transform().m11();
}

// ---- reading the graph --------------------------------------------------------------------

void NodeEditor::sync()
{
    if (m_syncing)
        return;
    m_syncing = true;
    if (m_evaluator && m_graph)
        m_evaluator->request();
    m_scene->setEvaluating(m_evaluator && m_evaluator->isBusy());
    m_scene->readGraph(m_graph, m_pickedUp);
    m_syncing = false;
    onSelectionChanged();
    emit graphChanged();
}

// ---- edits --------------------------------------------------------------------------------

int NodeEditor::addNode(NodeKind kind, const QPointF &scenePos)
{
    if (!m_graph)
        return 0;
    auto command = std::make_unique<AddNodeCommand>(m_graph, kind, scenePos);
    AddNodeCommand *added = command.get();
    if (Status status = pushGraphCommand(m_stack, std::move(command)); !status) {
        emit statusMessage(status.error());
        return 0;
    }
    const int id = added->nodeId();
    selectNode(id);
    return id;
}

bool NodeEditor::connectNodes(const GraphEdge &edge)
{
    if (!m_graph)
        return false;
    if (Status status = pushGraphCommand(m_stack, std::make_unique<ConnectCommand>(m_graph, edge));
        !status) {
        refuse(edge.to, status.error());
        return false;
    }
    return true;
}

void NodeEditor::refuse(int node, const QString &reason)
{
    if (NodeItem *item = nodeItem(node)) {
        item->setFlash(true);
        QTimer::singleShot(kFlashMs, this, [this, node] {
            if (NodeItem *flashed = nodeItem(node))
                flashed->setFlash(false);
        });
    }
    emit connectionRefused(reason);
    emit statusMessage(tr("Cannot connect: %1").arg(reason));
}

void NodeEditor::deleteSelection()
{
    if (!m_graph)
        return;
    const QList<int> nodes = selectedNodes();
    const std::vector<GraphEdge> edges = m_scene->selectedEdges();
    if (nodes.isEmpty() && edges.empty())
        return;
    if (Status status =
            pushGraphCommand(m_stack, std::make_unique<RemoveItemsCommand>(m_graph, nodes, edges));
        !status)
        emit statusMessage(status.error());
}

void NodeEditor::nodeMoved(NodeItem *item)
{
    if (m_syncing || !m_graph)
        return;
    // Every step of one drag merges into one command: the drag number is the press's.
    (void)pushGraphCommand(
        m_stack, std::make_unique<MoveNodesCommand>(
                     m_graph, m_dragSerial, QHash<int, QPointF>{{item->nodeId(), item->pos()}}));
    m_scene->updateEdgePaths();
}

void NodeEditor::onSelectionChanged()
{
    if (m_syncing)
        return;
    const QList<int> selected = selectedNodes();
    const int current = selected.size() == 1 ? selected.front() : -1;
    if (current != m_current) {
        m_current = current;
        emit currentNodeChanged(current);
    }
}

// ---- view ---------------------------------------------------------------------------------

void NodeEditor::frameAll()
{
    QRectF bounds;
    for (const NodeItem *item : m_scene->nodeItems())
        bounds |= item->sceneBoundingRect();
    if (bounds.isEmpty()) {
        resetTransform();
        centerOn(300, 150);
        return;
    }
    bounds.adjust(-40, -40, 40, 40);
    const QRectF view = viewport()->rect();
    const double scale = std::clamp(
        std::min(view.width() / bounds.width(), view.height() / bounds.height()), kMinZoom, 1.0);
    setTransform(QTransform::fromScale(scale, scale));
    centerOn(bounds.center());
}

void NodeEditor::zoomBy(double factor, const QPointF &viewPos)
{
    const double target = std::clamp(zoom() * factor, kMinZoom, kMaxZoom);
    if (target == zoom())
        return;
    // The scene point under the cursor stays under it.
    const QPointF anchor = mapToScene(viewPos.toPoint());
    setTransform(QTransform::fromScale(target, target));
    const QPointF moved = mapFromScene(anchor) - viewPos;
    horizontalScrollBar()->setValue(horizontalScrollBar()->value() + int(std::lround(moved.x())));
    verticalScrollBar()->setValue(verticalScrollBar()->value() + int(std::lround(moved.y())));
}

void NodeEditor::wheelEvent(QWheelEvent *event)
{
    m_keepFramed = false; // the user's own view from now on
    // The wheel zooms about the cursor, as node editors do (Blender, Houdini, Unreal); a
    // touchpad's two-finger scroll (pixel deltas) and the wheel with a modifier scroll.
    const bool touchpad = !event->pixelDelta().isNull();
    if (!touchpad && !(event->modifiers() & (Qt::ShiftModifier | Qt::AltModifier))) {
        zoomBy(std::pow(kWheelZoomPerStep, event->angleDelta().y() / 120.0), event->position());
        event->accept();
        return;
    }
    QGraphicsView::wheelEvent(event);
}

void NodeEditor::resizeEvent(QResizeEvent *event)
{
    QGraphicsView::resizeEvent(event);
    reframe();
}

void NodeEditor::showEvent(QShowEvent *event)
{
    QGraphicsView::showEvent(event);
    reframe();
}

// A graph shown is framed, and framed again as the editor gets or changes its size (a dock
// not shown yet, the panel's split settling), until the user zooms or pans it: never left at
// the scale of a viewport a few pixels wide.
void NodeEditor::reframe()
{
    if (m_keepFramed && isVisible() && viewport()->width() > 100 && viewport()->height() > 60)
        frameAll();
}

void NodeEditor::drawBackground(QPainter *painter, const QRectF &rect)
{
    const QColor base = palette().color(QPalette::Base).darker(106);
    painter->fillRect(rect, base);
    // A grid of 20 units with every fifth line stronger; the fine one goes when zoomed out.
    const QColor minor = base.darker(106), major = base.darker(115);
    for (const auto &[step, color] : {std::pair(20.0, minor), std::pair(100.0, major)}) {
        if (step * zoom() < 8)
            continue;
        painter->setPen(QPen(color, 0));
        for (double x = std::floor(rect.left() / step) * step; x <= rect.right(); x += step)
            painter->drawLine(QPointF(x, rect.top()), QPointF(x, rect.bottom()));
        for (double y = std::floor(rect.top() / step) * step; y <= rect.bottom(); y += step)
            painter->drawLine(QPointF(rect.left(), y), QPointF(rect.right(), y));
    }
}

void NodeEditor::contextMenuEvent(QContextMenuEvent *event)
{
    if (!m_graph)
        return;
    const QPointF at = mapToScene(event->pos());
    QGraphicsItem *under = itemAt(event->pos());
    while (under && under->parentItem())
        under = under->parentItem();
    if (under && !under->isSelected()) {
        m_scene->clearSelection();
        under->setSelected(true);
    }
    QMenu menu(this);
    QMenu *add = menu.addMenu(tr("&Add"));
    for (const NodeKind kind : allNodeKinds())
        add->addAction(swatch(nodeKindColor(kind)), nodeKindTitle(kind), this,
                       [this, kind, at] { addNode(kind, at); });
    menu.addSeparator();
    QAction *remove =
        menu.addAction(tr("&Delete"), QKeySequence::Delete, this, &NodeEditor::deleteSelection);
    remove->setEnabled(!m_scene->selectedItems().isEmpty());
    menu.addAction(tr("Select &All"), QKeySequence::SelectAll, this, [this] {
        for (QGraphicsItem *item : m_scene->items())
            item->setSelected(true);
    });
    menu.addAction(tr("&Frame All"), QKeySequence(Qt::Key_Home), this, &NodeEditor::frameAll);
    menu.exec(event->globalPos());
}

void NodeEditor::keyPressEvent(QKeyEvent *event)
{
    if (event->matches(QKeySequence::Delete) || event->key() == Qt::Key_Backspace) {
        deleteSelection();
        return;
    }
    if (event->matches(QKeySequence::SelectAll)) {
        for (QGraphicsItem *item : m_scene->items())
            item->setSelected(true);
        return;
    }
    if (event->key() == Qt::Key_Home) {
        frameAll();
        return;
    }
    if (event->key() == Qt::Key_Space) {
        if (!event->isAutoRepeat()) {
            m_spaceHeld = true;
            viewport()->setCursor(Qt::OpenHandCursor);
        }
        return;
    }
    QGraphicsView::keyPressEvent(event);
}

void NodeEditor::keyReleaseEvent(QKeyEvent *event)
{
    if (event->key() == Qt::Key_Space && !event->isAutoRepeat()) {
        m_spaceHeld = false;
        if (!m_panning)
            viewport()->unsetCursor();
        return;
    }
    QGraphicsView::keyReleaseEvent(event);
}

// ---- mouse --------------------------------------------------------------------------------

std::optional<GraphEdge> NodeEditor::edgeFor(const Link &a, const Link &b) const
{
    if (a.output == b.output)
        return std::nullopt;
    const Link &out = a.output ? a : b, &in = a.output ? b : a;
    return GraphEdge{out.node, in.node, in.port};
}

// What the graph would say, asked before the drop so that the curve can show it: an input
// that is fed takes the new edge in place of the old one.
bool NodeEditor::acceptable(const GraphEdge &edge) const
{
    const GraphNode *to = m_graph->node(edge.to);
    return m_graph->node(edge.from) && to && edge.port < to->inputCount() &&
           !m_graph->reaches(edge.to, edge.from);
}

void NodeEditor::mousePressEvent(QMouseEvent *event)
{
    if (event->button() == Qt::MiddleButton || (event->button() == Qt::LeftButton && m_spaceHeld)) {
        m_panning = true;
        m_keepFramed = false; // the user's own view from now on
        m_panLast = event->pos();
        viewport()->setCursor(Qt::ClosedHandCursor);
        event->accept();
        return;
    }
    if (event->button() == Qt::LeftButton && m_graph) {
        ++m_dragSerial;
        const QPointF at = mapToScene(event->pos());
        if (const std::optional<Link> link = m_scene->socketAt(at)) {
            m_linkFrom = link;
            if (!link->output)
                if (const std::optional<GraphEdge> fed =
                        m_graph->edgeInto(link->node, link->port)) {
                    // Picking up an edge by its input end: it hangs from its output again.
                    m_pickedUp = fed;
                    m_linkFrom = Link{fed->from, true, 0};
                    if (EdgeItem *item = edgeItem(*fed))
                        item->hide();
                }
            m_scene->beginDraggedEdge();
            updateConnectionDrag(at);
            event->accept();
            return;
        }
    }
    QGraphicsView::mousePressEvent(event);
}

void NodeEditor::mouseMoveEvent(QMouseEvent *event)
{
    if (m_panning) {
        const QPoint delta = event->pos() - m_panLast;
        m_panLast = event->pos();
        horizontalScrollBar()->setValue(horizontalScrollBar()->value() - delta.x());
        verticalScrollBar()->setValue(verticalScrollBar()->value() - delta.y());
        return;
    }
    if (m_linkFrom) {
        updateConnectionDrag(mapToScene(event->pos()));
        return;
    }
    if (!m_spaceHeld && event->buttons() == Qt::NoButton) {
        if (m_scene->socketAt(mapToScene(event->pos())))
            viewport()->setCursor(Qt::CrossCursor);
        else
            viewport()->unsetCursor();
    }
    QGraphicsView::mouseMoveEvent(event);
}

void NodeEditor::mouseReleaseEvent(QMouseEvent *event)
{
    if (m_panning && (event->button() == Qt::MiddleButton || event->button() == Qt::LeftButton)) {
        m_panning = false;
        if (m_spaceHeld)
            viewport()->setCursor(Qt::OpenHandCursor);
        else
            viewport()->unsetCursor();
        return;
    }
    if (m_linkFrom && event->button() == Qt::LeftButton) {
        finishConnectionDrag(mapToScene(event->pos()));
        return;
    }
    QGraphicsView::mouseReleaseEvent(event);
}

void NodeEditor::updateConnectionDrag(const QPointF &scenePos)
{
    const NodeItem *fromItem = nodeItem(m_linkFrom->node);
    if (!fromItem)
        return;
    const QPointF start =
        m_linkFrom->output ? fromItem->outputPos() : fromItem->inputPos(m_linkFrom->port);
    QPointF end = scenePos;
    EdgeItem::State state = EdgeItem::State::Dragging;
    NodeItem *hovered = nullptr;
    int hoveredPort = -1;
    bool accepted = false;
    if (const std::optional<Link> target = m_scene->socketAt(scenePos))
        if (const std::optional<GraphEdge> edge = edgeFor(*m_linkFrom, *target)) {
            accepted = m_pickedUp == edge || acceptable(*edge);
            state = accepted ? EdgeItem::State::Accepted : EdgeItem::State::Refused;
            const NodeItem *targetItem = nodeItem(target->node);
            end = target->output ? targetItem->outputPos() : targetItem->inputPos(target->port);
            hovered = nodeItem(edge->to);
            hoveredPort = edge->port;
        }
    if (m_linkFrom->output)
        m_scene->updateDraggedEdge(start, end, state, hovered, hoveredPort, accepted);
    else
        m_scene->updateDraggedEdge(end, start, state, hovered, hoveredPort, accepted);
}

void NodeEditor::finishConnectionDrag(const QPointF &scenePos)
{
    std::optional<GraphEdge> edge;
    if (const std::optional<Link> target = m_scene->socketAt(scenePos))
        edge = edgeFor(*m_linkFrom, *target);
    m_scene->endDraggedEdge();
    m_linkFrom.reset();
    const std::optional<GraphEdge> picked = std::exchange(m_pickedUp, std::nullopt);
    if (!picked) {
        if (edge)
            connectNodes(*edge);
        return;
    }
    if (edge == picked) {
        sync(); // put back where it was
        return;
    }
    if (!edge) {
        (void)pushGraphCommand(m_stack, std::make_unique<DisconnectCommand>(m_graph, *picked));
        return;
    }
    // Moving an edge to another input: one step of two commands, or none if refused.
    auto disconnectCommand = std::make_unique<DisconnectCommand>(m_graph, *picked);
    (void)disconnectCommand->apply();
    auto connectCommand = std::make_unique<ConnectCommand>(m_graph, *edge);
    if (Status status = connectCommand->apply(); !status) {
        disconnectCommand->undo();
        sync();
        refuse(edge->to, status.error());
        return;
    }
    TranslatedCommand::beginMacro(m_stack, [] { return tr("Reconnect nodes"); });
    m_stack->push(disconnectCommand.release());
    m_stack->push(connectCommand.release());
    TranslatedCommand::endMacro(m_stack);
}

} // namespace ms
