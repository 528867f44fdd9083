#include "GraphCommands.h"

#include <QUndoStack>

#include <algorithm>
#include <memory>
#include <utility>

namespace ms {

GraphCommand::GraphCommand(MotionGraph *graph, Text text)
    : TranslatedCommand(std::move(text)), m_graph(graph)
{
}

Status GraphCommand::apply()
{
    Status status = doRedo();
    m_applied = status.ok();
    return status;
}

void GraphCommand::redo()
{
    if (m_applied) {
        m_applied = false;
        return;
    }
    // Redoing what was done before on the same graph: it cannot be refused again.
    (void)doRedo();
}

void GraphCommand::undo()
{
    doUndo();
}

Status pushGraphCommand(QUndoStack *stack, std::unique_ptr<GraphCommand> command)
{
    Status status = command->apply();
    if (!status)
        return status;
    stack->push(command.release());
    return {};
}

GraphChange graphChangeOf(const QUndoCommand *command)
{
    if (dynamic_cast<const ReplaceGraphCommand *>(command))
        return GraphChange::Replaced;
    GraphChange change =
        dynamic_cast<const GraphCommand *>(command) ? GraphChange::Edited : GraphChange::None;
    for (int i = 0; i < command->childCount(); ++i) // a macro's steps
        change = std::max(change, graphChangeOf(command->child(i)));
    return change;
}

QMetaObject::Connection connectGraphChanges(QUndoStack *stack, QObject *context,
                                            std::function<void(GraphChange)> changed)
{
    auto last = std::make_shared<int>(stack->index());
    return QObject::connect(stack, &QUndoStack::indexChanged, context,
                            [stack, last, changed = std::move(changed)](int index) {
                                int from = std::min(*last, index), to = std::max(*last, index);
                                *last = index;
                                if (from == to &&
                                    index > 0) // the step pushed merged into the one before
                                    from = index - 1;
                                GraphChange change = GraphChange::None;
                                for (int i = from; i < to && i < stack->count(); ++i)
                                    change = std::max(change, graphChangeOf(stack->command(i)));
                                if (change != GraphChange::None)
                                    changed(change);
                            });
}

QString nodeKindTitle(NodeKind kind)
{
    switch (kind) {
    case NodeKind::Clip:
        return GraphCommand::tr("Clip");
    case NodeKind::Cut:
        return GraphCommand::tr("Cut");
    case NodeKind::Blend:
        return GraphCommand::tr("Blend");
    case NodeKind::Concatenate:
        return GraphCommand::tr("Concatenate");
    case NodeKind::Mirror:
        return GraphCommand::tr("Mirror");
    case NodeKind::Speed:
        return GraphCommand::tr("Speed");
    case NodeKind::Warp:
        return GraphCommand::tr("Warp");
    case NodeKind::Route:
        return GraphCommand::tr("Route");
    case NodeKind::Output:
        return GraphCommand::tr("Output");
    }
    return {};
}

// ---- add and remove -----------------------------------------------------------------------

// GraphCommand::tr, spelt out: lupdate does not give a subclass its base's
// Q_DECLARE_TR_FUNCTIONS context, and would file these strings under the subclass.

AddNodeCommand::AddNodeCommand(MotionGraph *graph, NodeKind kind, QPointF position,
                               const QVariantMap &parameters)
    : GraphCommand(graph,
                   [kind] { return GraphCommand::tr("Add %1 node").arg(nodeKindTitle(kind)); }),
      m_kind(kind), m_position(position), m_parameters(parameters)
{
}

Status AddNodeCommand::doRedo()
{
    Result<int> id = graph().addNode(m_kind, m_position, m_parameters, m_id);
    if (!id)
        return Status::failure(id.error());
    m_id = *id;
    return {};
}

void AddNodeCommand::doUndo()
{
    (void)graph().removeNode(m_id);
}

RemoveItemsCommand::RemoveItemsCommand(MotionGraph *graph, const QList<int> &nodes,
                                       const std::vector<GraphEdge> &edges)
    : GraphCommand(graph, [none = nodes.isEmpty()] {
          return none ? GraphCommand::tr("Delete connection") : GraphCommand::tr("Delete nodes");
      })
{
    for (const int id : nodes)
        if (const GraphNode *node = graph->node(id))
            m_nodes.push_back(*node);
    for (const GraphEdge &e : graph->edges()) {
        const bool touches = nodes.contains(e.from) || nodes.contains(e.to);
        if (touches || std::find(edges.begin(), edges.end(), e) != edges.end())
            m_edges.push_back(e);
    }
    if (m_nodes.size() == 1)
        say([kind = m_nodes.front().kind] {
            return GraphCommand::tr("Delete %1 node").arg(nodeKindTitle(kind));
        });
}

Status RemoveItemsCommand::doRedo()
{
    for (const GraphEdge &e : m_edges)
        (void)graph().disconnect(e);
    for (const GraphNode &n : m_nodes)
        if (Status status = graph().removeNode(n.id); !status)
            return status;
    return {};
}

void RemoveItemsCommand::doUndo()
{
    for (const GraphNode &n : m_nodes)
        (void)graph().addNode(n.kind, n.position, n.parameters, n.id);
    for (const GraphEdge &e : m_edges)
        (void)graph().connect(e);
}

// ---- move ---------------------------------------------------------------------------------

namespace {

TranslatedCommand::Text movingText(qsizetype nodes)
{
    return [nodes] {
        return nodes == 1 ? GraphCommand::tr("Move node") : GraphCommand::tr("Move nodes");
    };
}

} // namespace

MoveNodesCommand::MoveNodesCommand(MotionGraph *graph, int drag, const QHash<int, QPointF> &to)
    : GraphCommand(graph, movingText(to.size())), m_drag(drag), m_to(to)
{
    for (auto it = to.begin(); it != to.end(); ++it)
        if (const GraphNode *node = graph->node(it.key()))
            m_from.insert(it.key(), node->position);
}

bool MoveNodesCommand::mergeWith(const QUndoCommand *other)
{
    const auto *move = dynamic_cast<const MoveNodesCommand *>(other);
    if (!move || move->m_drag != m_drag)
        return false;
    for (auto it = move->m_to.begin(); it != move->m_to.end(); ++it) {
        if (!m_from.contains(it.key()))
            m_from.insert(it.key(), move->m_from.value(it.key()));
        m_to.insert(it.key(), it.value());
    }
    say(movingText(m_to.size()));
    // A drag that came back to where it started is no step at all.
    setObsolete(m_from == m_to);
    return true;
}

Status MoveNodesCommand::doRedo()
{
    for (auto it = m_to.begin(); it != m_to.end(); ++it)
        if (Status status = graph().setPosition(it.key(), it.value()); !status)
            return status;
    return {};
}

void MoveNodesCommand::doUndo()
{
    for (auto it = m_from.begin(); it != m_from.end(); ++it)
        (void)graph().setPosition(it.key(), it.value());
}

// ---- parameters ---------------------------------------------------------------------------

QString parameterTitle(NodeKind kind, const QString &name)
{
    if (name == u"path")
        return GraphCommand::tr("Clip file");
    if (name == u"take")
        return GraphCommand::tr("Take");
    if (name == u"in")
        return GraphCommand::tr("In frame");
    if (name == u"out")
        return GraphCommand::tr("Out frame");
    if (name == u"first")
        return GraphCommand::tr("First frame");
    if (name == u"last")
        return GraphCommand::tr("Last frame");
    if (name == u"frames" && kind == NodeKind::Blend)
        return GraphCommand::tr("Blend length");
    if (name == u"inputs")
        return GraphCommand::tr("Inputs");
    if (name == u"blends")
        return GraphCommand::tr("Blend lengths");
    if (name == u"factor")
        return GraphCommand::tr("Speed factor");
    if (name == u"keys")
        return GraphCommand::tr("Keyframe poses (clip frames)");
    if (name == u"times")
        return GraphCommand::tr("Keyframe times (frames)");
    if (name == u"timing")
        return GraphCommand::tr("Follow timing (1 on, 0 off)");
    if (name == u"head")
        return GraphCommand::tr("Frames before the first key");
    if (name == u"follow")
        return GraphCommand::tr("Follow drawing");
    if (name == u"drawings")
        return GraphCommand::tr("Drawn poses");
    if (name == u"keyframes")
        return kind == NodeKind::Route ? GraphCommand::tr("Pinned keyframes (from 0)")
                                       : GraphCommand::tr("Sketch keyframes (from 0)");
    if (name == u"points")
        return GraphCommand::tr("Route on the floor");
    if (name == u"at")
        return GraphCommand::tr("Pins along the route");
    if (name == u"walk")
        return GraphCommand::tr("Walk on to the end (1 on, 0 off)");
    return name;
}

SetParameterCommand::SetParameterCommand(MotionGraph *graph, int node, const QString &name,
                                         const QVariant &value, bool mergeable)
    : GraphCommand(graph, [name] { return GraphCommand::tr("Set %1").arg(name); }), m_node(node),
      m_name(name), m_value(value), m_mergeable(mergeable)
{
    if (const GraphNode *n = graph->node(node)) {
        m_before = n->parameters;
        say([kind = n->kind, name, node] {
            return GraphCommand::tr("Set %1 of %2 node %3")
                .arg(parameterTitle(kind, name), nodeKindTitle(kind))
                .arg(node);
        });
    }
    for (const GraphEdge &e : graph->edges())
        if (e.to == node)
            m_edgesBefore.push_back(e);
}

bool SetParameterCommand::mergeWith(const QUndoCommand *other)
{
    const auto *set = dynamic_cast<const SetParameterCommand *>(other);
    if (!set || !m_mergeable || !set->m_mergeable || set->m_node != m_node || set->m_name != m_name)
        return false;
    m_value = set->m_value;
    const GraphNode *node = graph().node(m_node);
    setObsolete(node && node->parameters == m_before);
    return true;
}

Status SetParameterCommand::doRedo()
{
    return graph().setParameter(m_node, m_name, m_value);
}

void SetParameterCommand::doUndo()
{
    // "inputs" first: it refits "blends", which then gets its own old value back.
    if (m_before.contains(u"inputs"_qs))
        (void)graph().setParameter(m_node, u"inputs"_qs, m_before.value(u"inputs"_qs));
    for (auto it = m_before.begin(); it != m_before.end(); ++it)
        (void)graph().setParameter(m_node, it.key(), it.value());
    for (const GraphEdge &e : m_edgesBefore)
        if (graph().edgeInto(e.to, e.port) != e)
            (void)graph().connect(e);
}

// ---- edges --------------------------------------------------------------------------------

ConnectCommand::ConnectCommand(MotionGraph *graph, const GraphEdge &edge)
    : GraphCommand(graph, [] { return GraphCommand::tr("Connect nodes"); }), m_edge(edge)
{
    m_replaced = graph->edgeInto(edge.to, edge.port);
    if (m_replaced == edge)
        m_replaced.reset();
}

Status ConnectCommand::doRedo()
{
    if (m_replaced)
        (void)graph().disconnect(*m_replaced);
    Status status = graph().connect(m_edge);
    if (!status && m_replaced)
        (void)graph().connect(*m_replaced);
    return status;
}

void ConnectCommand::doUndo()
{
    (void)graph().disconnect(m_edge);
    if (m_replaced)
        (void)graph().connect(*m_replaced);
}

DisconnectCommand::DisconnectCommand(MotionGraph *graph, const GraphEdge &edge)
    : GraphCommand(graph, [] { return GraphCommand::tr("Disconnect nodes"); }), m_edge(edge)
{
}

Status DisconnectCommand::doRedo()
{
    return graph().disconnect(m_edge);
}

void DisconnectCommand::doUndo()
{
    (void)graph().connect(m_edge);
}

// ---- the whole graph ----------------------------------------------------------------------

ReplaceGraphCommand::ReplaceGraphCommand(MotionGraph *graph, MotionGraph replacement, Text text)
    : GraphCommand(graph, std::move(text)), m_other(std::move(replacement))
{
}

Status ReplaceGraphCommand::doRedo()
{
    std::swap(graph(), m_other);
    return {};
}

void ReplaceGraphCommand::doUndo()
{
    std::swap(graph(), m_other);
}

} // namespace ms
