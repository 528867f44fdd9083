#pragma once

#include "NodeEditorScene.h"
#include "graph/MotionGraph.h"

#include <QGraphicsView>
#include <QHash>
#include <QPointer>

#include <optional>

class QUndoStack;

namespace ms {

class EdgeItem;
class GraphEvaluator;
class NodeItem;

// The node editor (issue 7, part 3): a MotionGraph as node cards joined by curves.
//
// Mouse: drag from an output socket to an input socket connects (over an input that is fed
// the new edge replaces the old one; an edge the graph refuses makes the node flash and its
// reason goes out in connectionRefused); dragging a fed input picks its edge up, to move it to
// another input or drop it on the background to disconnect. Drag a node to move it, drag on
// the background to select with a rubber band; Ctrl+wheel zooms around the cursor, the middle
// button or Space+drag pans, the context menu adds nodes where it opened. Keys: Delete removes
// the selection, Ctrl+A selects everything, Home frames the graph.
//
// Every edit goes through the undo stack as a GraphCommand; the view re-reads the graph when
// the stack's index changes, so undo, redo and the inspector's edits all show here. After
// every change it asks its GraphEvaluator to evaluate the graph and shows the results on the
// nodes' badges when they come; the editor itself never evaluates. The cards and curves
// themselves are NodeEditorScene's; this view turns gestures on them into edits.
class NodeEditor : public QGraphicsView
{
    Q_OBJECT
public:
    explicit NodeEditor(QWidget *parent = nullptr);
    ~NodeEditor() override;

    // Neither is owned. Without a stack of its own the editor keeps one; a new graph needs a
    // new (or cleared) stack, since the commands point at the graph they edited.
    void setGraph(MotionGraph *graph);
    MotionGraph *graph() const { return m_graph; }
    void setUndoStack(QUndoStack *stack);
    QUndoStack *undoStack() const { return m_stack; }
    // Not owned; its graph is this editor's. Without one the badges show what the graph was
    // last evaluated to by someone else.
    void setEvaluator(GraphEvaluator *evaluator);

    NodeItem *nodeItem(int id) const { return m_scene->nodeItem(id); }
    EdgeItem *edgeItem(const GraphEdge &edge) const { return m_scene->edgeItem(edge); }
    QList<int> selectedNodes() const { return m_scene->selectedNodes(); }
    // The one node selected, or -1.
    int currentNode() const { return m_current; }
    void selectNode(int id);

    // One action per node kind, adding it in the middle of the view: the editor's palette.
    QList<QAction *> addNodeActions() const { return m_addActions; }

    // The edits the gestures make, for menus and tests: the new node's id or 0, and whether
    // the graph took the edge (the reason is signalled when it did not).
    int addNode(NodeKind kind, const QPointF &scenePos);
    bool connectNodes(const GraphEdge &edge);
    void deleteSelection();
    void frameAll();
    double zoom() const;

public slots:
    // Re-reads the graph: nodes, edges, badges.
    void sync();

signals:
    void connectionRefused(const QString &reason);
    // Something the status bar should say (a refusal, an edit the graph did not take).
    void statusMessage(const QString &message);
    void currentNodeChanged(int id);
    void graphChanged();

protected:
    void mousePressEvent(QMouseEvent *event) override;
    void mouseMoveEvent(QMouseEvent *event) override;
    void mouseReleaseEvent(QMouseEvent *event) override;
    void wheelEvent(QWheelEvent *event) override;
    void resizeEvent(QResizeEvent *event) override;
    void showEvent(QShowEvent *event) override;
    void keyPressEvent(QKeyEvent *event) override;
    void keyReleaseEvent(QKeyEvent *event) override;
    void contextMenuEvent(QContextMenuEvent *event) override;
    void drawBackground(QPainter *painter, const QRectF &rect) override;
    void changeEvent(QEvent *event) override;

private:
    void reframe();
    using Link = NodeEditorScene::Link;

    void retranslateUi();
    void nodeMoved(NodeItem *item);
    std::optional<GraphEdge> edgeFor(const Link &a, const Link &b) const;
    bool acceptable(const GraphEdge &edge) const;
    void updateConnectionDrag(const QPointF &scenePos);
    void finishConnectionDrag(const QPointF &scenePos);
    void refuse(int node, const QString &reason);
    void zoomBy(double factor, const QPointF &viewPos);
    void onSelectionChanged();

    NodeEditorScene *m_scene;
    MotionGraph *m_graph = nullptr;
    QUndoStack *m_ownStack;
    QPointer<QUndoStack> m_stack;
    QPointer<GraphEvaluator> m_evaluator;
    QList<QAction *> m_addActions;
    bool m_syncing = false;
    int m_current = -1;
    int m_dragSerial = 0;

    // A connection being dragged: from a socket, or an edge picked up by its input end.
    std::optional<Link> m_linkFrom;
    std::optional<GraphEdge> m_pickedUp;

    bool m_panning = false;
    bool m_spaceHeld = false;
    bool m_keepFramed = false; // frame again on a resize: the user has not zoomed or panned
    QPoint m_panLast;
};

} // namespace ms
