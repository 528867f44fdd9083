#pragma once

#include "Result.h"
#include "TranslatedCommand.h"
#include "graph/MotionGraph.h"

#include <QCoreApplication>
#include <QHash>
#include <QUndoCommand>

#include <functional>
#include <memory>
#include <vector>

class QUndoStack;

namespace ms {

// The undo steps of a MotionGraph, shared by the node editor, its inspector and the output
// timeline. Views do not listen to the commands: they re-read the graph when the stack's
// index changes. A command is applied once before it is pushed (pushGraphCommand), so that an
// edit the graph refuses (a cycle, a second Output) never reaches the stack and its reason can
// be shown; the stack's own first redo() then does nothing.
class GraphCommand : public TranslatedCommand
{
    Q_DECLARE_TR_FUNCTIONS(GraphCommand)
public:
    void redo() final;
    void undo() final;
    // Applies the edit now; a failure leaves the graph as it was.
    Status apply();

protected:
    GraphCommand(MotionGraph *graph, Text text);
    virtual Status doRedo() = 0;
    virtual void doUndo() = 0;
    MotionGraph &graph() const { return *m_graph; }

private:
    MotionGraph *m_graph;
    bool m_applied = false;
};

// Applies the command and pushes it, or deletes it and says why the graph refused it.
Status pushGraphCommand(QUndoStack *stack, std::unique_ptr<GraphCommand> command);

// What a move of the document's history did to its graph. The history holds every edit of the
// project, strokes and keyframes among graph edits, and the graph's views redraw (and its
// output plays again) only when a step done, undone or merged was the graph's.
enum class GraphChange { None, Edited, Replaced };
// What one step (a macro with its children) does to a graph.
GraphChange graphChangeOf(const QUndoCommand *command);
// Calls changed whenever stack's index moves over graph commands (merges included), as long as
// context lives.
QMetaObject::Connection connectGraphChanges(QUndoStack *stack, QObject *context,
                                            std::function<void(GraphChange)> changed);

class AddNodeCommand : public GraphCommand
{
public:
    AddNodeCommand(MotionGraph *graph, NodeKind kind, QPointF position,
                   const QVariantMap &parameters = {});
    int nodeId() const { return m_id; } // once applied; the same on every redo

protected:
    Status doRedo() override;
    void doUndo() override;

private:
    NodeKind m_kind;
    QPointF m_position;
    QVariantMap m_parameters;
    int m_id = 0;
};

// Nodes with every edge they have, and loose edges: undo brings back the same ids, positions,
// parameters and edges.
class RemoveItemsCommand : public GraphCommand
{
public:
    RemoveItemsCommand(MotionGraph *graph, const QList<int> &nodes,
                       const std::vector<GraphEdge> &edges);

protected:
    Status doRedo() override;
    void doUndo() override;

private:
    std::vector<GraphNode> m_nodes;
    std::vector<GraphEdge> m_edges; // all that go, the nodes' own included
};

// Nodes dragged: every move of one drag merges into one step (same drag number).
class MoveNodesCommand : public GraphCommand
{
public:
    MoveNodesCommand(MotionGraph *graph, int drag, const QHash<int, QPointF> &to);
    int id() const override { return 0x4d4f5645; }
    bool mergeWith(const QUndoCommand *other) override;

protected:
    Status doRedo() override;
    void doUndo() override;

private:
    int m_drag;
    QHash<int, QPointF> m_from, m_to;
};

// One parameter. A mergeable edit (a spin box stepped) merges with the mergeable edit of the
// same parameter before it, so stepping a value from 10 to 20 is one step. Undo also brings back
// the edges that a smaller Concatenate "inputs" dropped, and the blends it refitted.
class SetParameterCommand : public GraphCommand
{
public:
    SetParameterCommand(MotionGraph *graph, int node, const QString &name, const QVariant &value,
                        bool mergeable = false);
    int id() const override { return 0x50415241; }
    bool mergeWith(const QUndoCommand *other) override;

protected:
    Status doRedo() override;
    void doUndo() override;

private:
    int m_node;
    QString m_name;
    QVariant m_value;
    bool m_mergeable;
    QVariantMap m_before;
    std::vector<GraphEdge> m_edgesBefore;
};

// An edge made; when its input was fed, the old edge goes in the same step.
class ConnectCommand : public GraphCommand
{
public:
    ConnectCommand(MotionGraph *graph, const GraphEdge &edge);

protected:
    Status doRedo() override;
    void doUndo() override;

private:
    GraphEdge m_edge;
    std::optional<GraphEdge> m_replaced;
};

class DisconnectCommand : public GraphCommand
{
public:
    DisconnectCommand(MotionGraph *graph, const GraphEdge &edge);

protected:
    Status doRedo() override;
    void doUndo() override;

private:
    GraphEdge m_edge;
};

// The whole graph replaced (Compose ▸ Generate): nodes, edges and their evaluated results are
// swapped with `replacement`, so undo brings back the graph before exactly, hand edits
// included, without evaluating it again. The replacement brings its loader along: give it the
// one the graph reads its clips through.
class ReplaceGraphCommand : public GraphCommand
{
public:
    ReplaceGraphCommand(MotionGraph *graph, MotionGraph replacement, Text text);

protected:
    Status doRedo() override;
    void doUndo() override;

private:
    MotionGraph m_other; // the graph not shown: the replacement before redo, the old one after
};

// The name a kind has in the user interface ("Clip", "Concatenate").
QString nodeKindTitle(NodeKind kind);
// The name a node's parameter has in the user interface ("Blend lengths" for Concatenate's
// "blends"): the inspector's labels and the undo steps' texts.
QString parameterTitle(NodeKind kind, const QString &name);

} // namespace ms
