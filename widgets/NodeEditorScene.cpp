#include "NodeEditorScene.h"

#include "NodeItem.h"

#include <QCoreApplication>
#include <QSet>

#include <algorithm>

namespace ms {

namespace {

// Far more room than any graph needs, so that panning and zooming around the cursor are never
// stopped by the scene's edge.
const QRectF kSceneRect(-20000, -20000, 40000, 40000);

// The footers read as the editor's own words: translators find them under NodeEditor, where
// they were before the scene had a class of its own.
struct EditorTr
{
    Q_DECLARE_TR_FUNCTIONS(ms::NodeEditor)
};

} // namespace

NodeEditorScene::NodeEditorScene(QObject *parent) : QGraphicsScene(parent)
{
    setSceneRect(kSceneRect);
}

NodeEditorScene::~NodeEditorScene()
{
    // QGraphicsScene deletes the items after this class is gone: none may call back.
    for (NodeItem *item : std::as_const(m_nodes))
        item->setMovedCallback({});
    m_nodes.clear();
    m_edges.clear();
}

void NodeEditorScene::clearGraph()
{
    for (NodeItem *item : std::as_const(m_nodes))
        delete item;
    m_nodes.clear();
    m_hovered = nullptr; // one of them, when a graph goes in the middle of an edge's drag
    qDeleteAll(m_edges);
    m_edges.clear();
}

void NodeEditorScene::readGraph(const MotionGraph *graph, const std::optional<GraphEdge> &hidden)
{
    QSet<int> present;
    if (graph) {
        for (const GraphNode &node : graph->nodes()) {
            present.insert(node.id);
            if (NodeItem *item = m_nodes.value(node.id)) {
                item->setNode(node);
                continue;
            }
            auto *item = new NodeItem(node);
            item->setMovedCallback([this](NodeItem *moved) { emit nodeMoved(moved); });
            addItem(item);
            m_nodes.insert(node.id, item);
        }
    }
    for (auto it = m_nodes.begin(); it != m_nodes.end();) {
        if (present.contains(it.key())) {
            ++it;
            continue;
        }
        if (*it == m_hovered)
            m_hovered = nullptr;
        delete *it;
        it = m_nodes.erase(it);
    }
    // Edges are few: make them again rather than match them, keeping what was selected.
    const std::vector<GraphEdge> selected = selectedEdges();
    qDeleteAll(m_edges);
    m_edges.clear();
    if (graph)
        for (const GraphEdge &edge : graph->edges()) {
            auto *item = new EdgeItem(edge);
            addItem(item);
            m_edges << item;
            item->setVisible(hidden != edge);
            item->setSelected(std::find(selected.begin(), selected.end(), edge) != selected.end());
        }
    updateEdgePaths();
    updateStatuses(graph);
}

void NodeEditorScene::updateEdgePaths()
{
    for (EdgeItem *item : std::as_const(m_edges)) {
        const NodeItem *from = nodeItem(item->edge()->from), *to = nodeItem(item->edge()->to);
        if (from && to)
            item->setEnds(from->outputPos(), to->inputPos(item->edge()->port));
    }
}

void NodeEditorScene::updateStatuses(const MotionGraph *graph)
{
    if (!graph)
        return;
    // Nothing is evaluated here: the evaluation runs off the GUI thread (GraphEvaluator) and
    // the editor calls this again when its results are in.
    const QSet<int> outdated = graph->outdatedNodes();
    for (NodeItem *item : std::as_const(m_nodes)) {
        const int id = item->nodeId();
        const GraphEvaluation result = graph->lastEvaluation(id);
        if (outdated.contains(id)) {
            item->setStatus(NodeItem::Status::Unknown,
                            m_evaluating ? EditorTr::tr("Being evaluated") : QString(),
                            m_evaluating ? EditorTr::tr("evaluating\u2026")
                                         : EditorTr::tr("not evaluated"));
        } else if (result.ok()) {
            const Motion &motion = result.result->motion;
            item->setStatus(NodeItem::Status::Ok, {},
                            EditorTr::tr("%1 frames, %2 s")
                                .arg(motion.frameCount())
                                .arg(motion.frameCount() / std::max(1.0, motion.fps()), 0, 'f', 1));
        } else if (result.errorNode == id) {
            // The footer has no room for "node 3 (cut): ": the card says which node it is.
            QString reason = result.error;
            const QString prefix = item->node().describe() + u": "_qs;
            if (reason.startsWith(prefix))
                reason = reason.mid(prefix.size());
            item->setStatus(NodeItem::Status::Error, result.error, reason);
        } else {
            item->setStatus(
                NodeItem::Status::Upstream,
                EditorTr::tr("Waits on node %1: %2").arg(result.errorNode).arg(result.error),
                EditorTr::tr("waits on node %1").arg(result.errorNode));
        }
    }
}

EdgeItem *NodeEditorScene::edgeItem(const GraphEdge &edge) const
{
    for (EdgeItem *item : m_edges)
        if (item->edge() == edge)
            return item;
    return nullptr;
}

QList<int> NodeEditorScene::selectedNodes() const
{
    QList<int> ids;
    for (const NodeItem *item : m_nodes)
        if (item->isSelected())
            ids << item->nodeId();
    std::sort(ids.begin(), ids.end());
    return ids;
}

std::vector<GraphEdge> NodeEditorScene::selectedEdges() const
{
    std::vector<GraphEdge> edges;
    for (const EdgeItem *item : std::as_const(m_edges))
        if (item->isSelected())
            edges.push_back(*item->edge());
    return edges;
}

std::optional<NodeEditorScene::Link> NodeEditorScene::socketAt(const QPointF &scenePos) const
{
    for (const NodeItem *item : m_nodes)
        if (const std::optional<NodeItem::Socket> socket = item->socketAt(scenePos))
            return Link{item->nodeId(), socket->output, socket->port};
    return std::nullopt;
}

void NodeEditorScene::beginDraggedEdge()
{
    m_draggedEdge = new EdgeItem();
    m_draggedEdge->setZValue(2);
    addItem(m_draggedEdge);
}

void NodeEditorScene::updateDraggedEdge(const QPointF &from, const QPointF &to,
                                        EdgeItem::State state, NodeItem *over, int input,
                                        bool accepted)
{
    if (m_hovered && m_hovered != over)
        m_hovered->setHighlightedInput(-1, true);
    m_hovered = over;
    if (over)
        over->setHighlightedInput(input, accepted);
    m_draggedEdge->setState(state);
    m_draggedEdge->setEnds(from, to);
}

void NodeEditorScene::endDraggedEdge()
{
    delete m_draggedEdge;
    m_draggedEdge = nullptr;
    if (m_hovered)
        m_hovered->setHighlightedInput(-1, true);
    m_hovered = nullptr;
}

} // namespace ms
