#pragma once

#include "EdgeItem.h"
#include "graph/MotionGraph.h"

#include <QGraphicsScene>
#include <QHash>

#include <optional>
#include <vector>

namespace ms {

class NodeItem;

// The node editor's scene: a MotionGraph's nodes as NodeItem cards and its edges as EdgeItem
// curves, made to match the graph again whenever the editor asks, with each card's badge
// saying what its node evaluates to; and, while the user drags a connection, its curve and
// the input it is over lit. It never edits the graph: NodeEditor turns gestures into commands.
class NodeEditorScene : public QGraphicsScene
{
    Q_OBJECT
public:
    // A socket: a node's output, or one of its inputs.
    struct Link
    {
        int node = 0;
        bool output = false;
        int port = 0;
    };

    explicit NodeEditorScene(QObject *parent = nullptr);
    ~NodeEditorScene() override;

    // Removes every card and curve.
    void clearGraph();
    // Cards updated, added or removed to match graph (null: none), the curves made again
    // (those selected stay selected; `hidden`, an edge picked up by a drag, is not shown), and
    // the badges.
    void readGraph(const MotionGraph *graph, const std::optional<GraphEdge> &hidden);
    // The curves follow their cards.
    void updateEdgePaths();
    // The badges and footers say what each node last evaluated to; a node whose result is
    // outdated says it is being evaluated (or, when no evaluation runs, that it is not).
    void updateStatuses(const MotionGraph *graph);
    void setEvaluating(bool evaluating) { m_evaluating = evaluating; }

    NodeItem *nodeItem(int id) const { return m_nodes.value(id); }
    const QHash<int, NodeItem *> &nodeItems() const { return m_nodes; }
    EdgeItem *edgeItem(const GraphEdge &edge) const;
    QList<int> selectedNodes() const; // sorted
    std::vector<GraphEdge> selectedEdges() const;
    // The socket at a scene point (generous, as NodeItem::socketAt), if any.
    std::optional<Link> socketAt(const QPointF &scenePos) const;

    // The curve of a connection being dragged: made, moved (from the output end to the input
    // end, in its state, with `input` of `over` lit as taking it or not), and put away.
    void beginDraggedEdge();
    void updateDraggedEdge(const QPointF &from, const QPointF &to, EdgeItem::State state,
                           NodeItem *over, int input, bool accepted);
    void endDraggedEdge();

signals:
    // The user moved a card (its position is the node's new one).
    void nodeMoved(NodeItem *item);

private:
    QHash<int, NodeItem *> m_nodes;
    bool m_evaluating = false;
    QList<EdgeItem *> m_edges;
    EdgeItem *m_draggedEdge = nullptr;
    NodeItem *m_hovered = nullptr; // the card whose input the dragged edge is over
};

} // namespace ms
