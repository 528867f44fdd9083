#include "graph/MotionGraph.h"

#include "graph/NodeEvaluator.h"

#include <QCoreApplication>
#include <QSet>

#include <algorithm>

namespace ms {

namespace {

// Tr::tr, not a free tr(): lupdate files a call under the class it sits in unless the
// context comes from Q_DECLARE_TR_FUNCTIONS, and then its translation would never be found.
struct Tr
{
    Q_DECLARE_TR_FUNCTIONS(MotionGraph)
};

// A Concatenate node's blend lengths made one per junction: new junctions take the last length.
void fitBlends(GraphNode &node)
{
    QList<int> blends = node.intListParameter(u"blends"_qs);
    const int junctions = std::max(node.intParameter(u"inputs"_qs) - 1, 0);
    const int fill = blends.isEmpty() ? 0 : blends.back();
    blends.resize(junctions, fill);
    node.parameters[u"blends"_qs] = QVariant::fromValue(blends);
}

// One count for every graph: a copy evaluated on a worker and the graph it came from never give
// two different results the same stamp, nor two different parameter sets the same version.
std::atomic<quint64> nextStamp = 1;
std::atomic<quint64> nextVersion = 1;

} // namespace

MotionGraph::MotionGraph(ClipLoader loader) : m_loader(std::move(loader)) {}

void MotionGraph::setLoader(ClipLoader loader)
{
    m_loader = std::move(loader);
    for (const GraphNode &n : m_nodes)
        if (n.kind == NodeKind::Clip)
            touch(n.id);
}

void MotionGraph::touch(int id)
{
    m_entries[id].version = nextVersion++;
}

GraphNode *MotionGraph::findNode(int id)
{
    auto it = std::find_if(m_nodes.begin(), m_nodes.end(),
                           [id](const GraphNode &n) { return n.id == id; });
    return it == m_nodes.end() ? nullptr : &*it;
}

const GraphNode *MotionGraph::node(int id) const
{
    return const_cast<MotionGraph *>(this)->findNode(id);
}

std::optional<int> MotionGraph::outputNode() const
{
    for (const GraphNode &n : m_nodes)
        if (n.kind == NodeKind::Output)
            return n.id;
    return std::nullopt;
}

Result<int> MotionGraph::addNode(NodeKind kind, QPointF position, const QVariantMap &parameters,
                                 int id)
{
    using R = Result<int>;
    if (kind == NodeKind::Output && outputNode())
        return R::failure(
            Tr::tr("the graph already has an Output node (node %1)").arg(*outputNode()));
    if (id < 0)
        return R::failure(Tr::tr("node ids are positive, not %1").arg(id));
    if (id > 0 && node(id))
        return R::failure(Tr::tr("there already is a node %1").arg(id));
    if (id == 0) {
        for (const GraphNode &n : m_nodes)
            id = std::max(id, n.id);
        ++id;
    }
    GraphNode created = defaultNode(kind);
    created.id = id;
    created.position = position;
    for (auto it = parameters.begin(); it != parameters.end(); ++it) {
        QString why;
        const std::optional<QVariant> value = normalizedParameter(kind, it.key(), it.value(), &why);
        if (!value)
            return R::failure(created.describe() + u": "_qs + why);
        created.parameters[it.key()] = *value;
    }
    if (kind == NodeKind::Concatenate && !parameters.contains(u"blends"_qs))
        fitBlends(created);
    m_nodes.push_back(std::move(created));
    m_entries[id] = Entry();
    touch(id);
    return id;
}

Status MotionGraph::removeNode(int id)
{
    if (!node(id))
        return Status::failure(Tr::tr("there is no node %1").arg(id));
    for (const GraphEdge &e : m_edges)
        if (e.from == id)
            touch(e.to);
    std::erase_if(m_edges, [id](const GraphEdge &e) { return e.from == id || e.to == id; });
    m_downstreamValid = false;
    std::erase_if(m_nodes, [id](const GraphNode &n) { return n.id == id; });
    m_entries.remove(id);
    return {};
}

Status MotionGraph::setParameter(int id, const QString &name, const QVariant &value)
{
    GraphNode *n = findNode(id);
    if (!n)
        return Status::failure(Tr::tr("there is no node %1").arg(id));
    QString why;
    const std::optional<QVariant> normalized = normalizedParameter(n->kind, name, value, &why);
    if (!normalized)
        return Status::failure(n->describe() + u": "_qs + why);
    if (n->parameters.value(name) == *normalized)
        return {};
    n->parameters[name] = *normalized;
    if (n->kind == NodeKind::Concatenate && name == u"inputs") {
        fitBlends(*n);
        std::erase_if(m_edges,
                      [&](const GraphEdge &e) { return e.to == id && e.port >= n->inputCount(); });
        m_downstreamValid = false;
    }
    touch(id);
    return {};
}

Status MotionGraph::setPosition(int id, QPointF position)
{
    GraphNode *n = findNode(id);
    if (!n)
        return Status::failure(Tr::tr("there is no node %1").arg(id));
    n->position = position;
    return {};
}

std::optional<GraphEdge> MotionGraph::edgeInto(int id, int port) const
{
    for (const GraphEdge &e : m_edges)
        if (e.to == id && e.port == port)
            return e;
    return std::nullopt;
}

bool MotionGraph::reaches(int from, int to) const
{
    // Along an index of the edges, kept while edges are only added: a project read edge by
    // edge asks this for every edge, and scanning every edge at every node made that cubic.
    if (!m_downstreamValid) {
        m_downstream.clear();
        for (const GraphEdge &e : m_edges)
            m_downstream.insert(e.from, e.to);
        m_downstreamValid = true;
    }
    const QMultiHash<int, int> &downstream = m_downstream;
    std::vector<int> pending = {from};
    QSet<int> seen;
    while (!pending.empty()) {
        const int id = pending.back();
        pending.pop_back();
        if (id == to)
            return true;
        if (seen.contains(id))
            continue;
        seen.insert(id);
        for (auto it = downstream.constFind(id); it != downstream.cend() && it.key() == id; ++it)
            pending.push_back(it.value());
    }
    return false;
}

Status MotionGraph::connect(const GraphEdge &edge)
{
    const GraphNode *from = node(edge.from), *to = node(edge.to);
    if (!from || !to)
        return Status::failure(Tr::tr("there is no node %1").arg(from ? edge.to : edge.from));
    if (from->outputCount() == 0)
        return Status::failure(Tr::tr("%1 has no output to connect").arg(from->describe()));
    if (edge.port < 0 || edge.port >= to->inputCount())
        return Status::failure(Tr::tr("%1 has no input %2 (it has %3)")
                                   .arg(to->describe())
                                   .arg(edge.port + 1)
                                   .arg(to->inputCount()));
    if (from->outputType(0) != to->inputType(edge.port))
        return Status::failure(
            Tr::tr("the output of %1 does not fit input \"%2\" of %3")
                .arg(from->describe(), to->inputName(edge.port), to->describe()));
    if (const std::optional<GraphEdge> taken = edgeInto(edge.to, edge.port))
        return Status::failure(Tr::tr("input \"%1\" of %2 is already fed by node %3")
                                   .arg(to->inputName(edge.port), to->describe())
                                   .arg(taken->from));
    if (reaches(edge.to, edge.from))
        return Status::failure(
            Tr::tr("connecting %1 to %2 would make a cycle").arg(from->describe(), to->describe()));
    m_edges.push_back(edge);
    if (m_downstreamValid)
        m_downstream.insert(edge.from, edge.to);
    touch(edge.to);
    return {};
}

Status MotionGraph::disconnect(const GraphEdge &edge)
{
    const auto it = std::find(m_edges.begin(), m_edges.end(), edge);
    if (it == m_edges.end())
        return Status::failure(Tr::tr("node %1 does not feed input %2 of node %3")
                                   .arg(edge.from)
                                   .arg(edge.port + 1)
                                   .arg(edge.to));
    m_edges.erase(it);
    m_downstreamValid = false;
    touch(edge.to);
    return {};
}

std::vector<int> MotionGraph::upstreamOrder(int id) const
{
    return upstreamOrder(std::vector<int>{id});
}

std::vector<int> MotionGraph::upstreamOrder(const std::vector<int> &roots) const
{
    // Depth first without recursion (a graph read from a file may be a long chain): a node goes
    // out after everything it reads from, which is an order to evaluate in.
    QMultiHash<int, int> upstream;
    for (const GraphEdge &e : m_edges)
        upstream.insert(e.to, e.from);
    std::vector<int> order;
    QSet<int> done;
    std::vector<std::pair<int, bool>> stack;
    for (auto root = roots.rbegin(); root != roots.rend(); ++root)
        stack.push_back({*root, false});
    while (!stack.empty()) {
        const auto [n, expanded] = stack.back();
        stack.pop_back();
        if (done.contains(n))
            continue;
        if (expanded) {
            done.insert(n);
            order.push_back(n);
            continue;
        }
        stack.push_back({n, true});
        for (auto it = upstream.constFind(n); it != upstream.cend() && it.key() == n; ++it)
            if (!done.contains(it.value()))
                stack.push_back({it.value(), false});
    }
    return order;
}

void MotionGraph::evaluateOne(const GraphNode &n, const QHash<std::pair<int, int>, int> &feeders,
                              qint64 *heldBytes)
{
    Entry &e = m_entries[n.id];
    std::vector<quint64> stamps = inputStamps(n, feeders);
    if (holds(e.cache, e, stamps))
        return;
    std::vector<const Cache *> inputs;
    for (int port = 0; port < n.inputCount(); ++port) {
        const auto feeder = feeders.constFind({n.id, port});
        inputs.push_back(feeder != feeders.cend() ? &m_entries[*feeder].cache : nullptr);
    }

    Cache c;
    c.evaluations = e.cache.evaluations;
    c.version = e.version;
    c.inputStamps = std::move(stamps);
    c.stamp = nextStamp++;
    std::vector<const ComposedMotion *> motions;
    for (size_t port = 0; port < inputs.size() && c.errorNode < 0; ++port) {
        if (!inputs[port]) {
            c.errorNode = n.id;
            c.error = n.describe() + u": "_qs +
                      Tr::tr("input \"%1\" is not connected").arg(n.inputName(int(port)));
        } else if (!inputs[port]->result) {
            c.errorNode = inputs[port]->errorNode;
            c.error = inputs[port]->error;
        } else {
            motions.push_back(inputs[port]->result.get());
        }
    }
    if (c.errorNode < 0) {
        ++c.evaluations;
        Result<ComposedMotion> result = evaluateNode(n, motions, m_loader);
        const qint64 bytes = result ? result->motion.memoryBytes() : 0;
        if (result && m_reservedBytes + *heldBytes - e.cache.bytes + bytes > m_resultBudget) {
            c.errorNode = n.id;
            c.error = n.describe() + u": "_qs +
                      Tr::tr("the graph's results would take more than %1 MB of memory; "
                             "a graph this large is not evaluated")
                          .arg(m_resultBudget >> 20);
        } else if (result) {
            c.result = std::make_shared<const ComposedMotion>(std::move(*result));
            c.bytes = bytes;
        } else {
            c.errorNode = n.id;
            c.error = n.describe() + u": "_qs + result.error();
        }
    }
    *heldBytes += c.bytes - e.cache.bytes;
    e.cache = std::move(c);
}

GraphEvaluation MotionGraph::evaluate()
{
    const std::optional<int> output = outputNode();
    if (!output)
        return {nullptr, -1, Tr::tr("the graph has no Output node")};
    return evaluate(*output);
}

GraphEvaluation MotionGraph::evaluate(int id)
{
    if (!node(id))
        return {nullptr, -1, Tr::tr("there is no node %1").arg(id)};
    evaluateIn(upstreamOrder(id));
    return lastEvaluation(id);
}

std::vector<int> MotionGraph::wholeOrder() const
{
    std::vector<int> all;
    for (const GraphNode &n : m_nodes)
        all.push_back(n.id);
    return upstreamOrder(all);
}

std::vector<quint64> MotionGraph::inputStamps(const GraphNode &node,
                                              const QHash<std::pair<int, int>, int> &feeders) const
{
    std::vector<quint64> stamps;
    for (int port = 0; port < node.inputCount(); ++port) {
        const auto feeder = feeders.constFind({node.id, port});
        const auto fed = feeder == feeders.cend() ? m_entries.cend() : m_entries.constFind(*feeder);
        stamps.push_back(fed == m_entries.cend() ? 0 : fed->cache.stamp);
    }
    return stamps;
}

void MotionGraph::evaluateAll(EvaluationProgress *progress)
{
    evaluateIn(wholeOrder(), progress); // one pass: every node after its inputs
}

QSet<int> MotionGraph::outdatedNodes() const
{
    const QHash<int, const GraphNode *> nodes = nodesById();
    const QHash<std::pair<int, int>, int> feeders = this->feeders();
    QSet<int> outdated;
    // The test evaluateOne makes before it computes, along the same order; a node fed by an
    // outdated one is outdated too, whatever its own cache says.
    for (const int id : wholeOrder()) {
        const GraphNode *n = nodes.value(id);
        const auto e = m_entries.constFind(id);
        bool stale = !n || e == m_entries.cend() || !holds(e->cache, *e, inputStamps(*n, feeders));
        for (int port = 0; !stale && port < n->inputCount(); ++port) {
            const auto feeder = feeders.constFind({id, port});
            stale = feeder != feeders.cend() && outdated.contains(*feeder);
        }
        if (stale)
            outdated.insert(id);
    }
    return outdated;
}

void MotionGraph::adoptResults(const MotionGraph &evaluated)
{
    const QHash<int, const GraphNode *> nodes = nodesById();
    const QHash<std::pair<int, int>, int> feeders = this->feeders();
    // Inputs first, so that a result is taken only when it was computed from what feeds the
    // node here now: a node edited since the copy, and everything it feeds, keeps its own.
    for (const int id : wholeOrder()) {
        const GraphNode *n = nodes.value(id);
        const auto there = evaluated.m_entries.constFind(id);
        if (!n || there == evaluated.m_entries.cend())
            continue;
        Entry &e = m_entries[id];
        const std::vector<quint64> stamps = inputStamps(*n, feeders);
        if (!holds(e.cache, e, stamps) && holds(there->cache, e, stamps))
            e.cache = there->cache;
    }
}

QHash<int, const GraphNode *> MotionGraph::nodesById() const
{
    QHash<int, const GraphNode *> nodes;
    for (const GraphNode &n : m_nodes)
        nodes.insert(n.id, &n);
    return nodes;
}

QHash<std::pair<int, int>, int> MotionGraph::feeders() const
{
    QHash<std::pair<int, int>, int> feeders;
    for (const GraphEdge &e : m_edges)
        feeders.insert({e.to, e.port}, e.from);
    return feeders;
}

void MotionGraph::evaluateIn(const std::vector<int> &order, EvaluationProgress *progress)
{
    // Looked up once for the whole pass, so that evaluating is linear in the graph's size.
    const QHash<int, const GraphNode *> nodes = nodesById();
    const QHash<std::pair<int, int>, int> feeders = this->feeders();
    if (progress)
        progress->total = int(order.size());
    qint64 held = resultBytes();
    for (const int n : order) {
        if (progress && progress->stop)
            return;
        if (const GraphNode *node = nodes.value(n))
            evaluateOne(*node, feeders, &held);
        if (progress)
            ++progress->done;
    }
}

GraphEvaluation MotionGraph::lastEvaluation(int id) const
{
    const auto it = m_entries.constFind(id);
    if (it == m_entries.constEnd() || it->cache.stamp == 0)
        return {nullptr, -1, Tr::tr("node %1 has not been evaluated").arg(id)};
    return {it->cache.result, it->cache.errorNode, it->cache.error};
}

QString MotionGraph::nodeError(int id) const
{
    const auto it = m_entries.constFind(id);
    return it != m_entries.constEnd() && it->cache.errorNode == id ? it->cache.error : QString();
}

qint64 MotionGraph::resultBytes() const
{
    qint64 bytes = 0;
    for (const Entry &e : m_entries)
        bytes += e.cache.bytes;
    return bytes;
}

qint64 MotionGraph::resultBytes(const QSet<int> &nodes) const
{
    qint64 bytes = 0;
    for (const int id : nodes)
        if (const auto e = m_entries.constFind(id); e != m_entries.cend())
            bytes += e->cache.bytes;
    return bytes;
}

int MotionGraph::evaluationCount(int id) const
{
    const auto it = m_entries.constFind(id);
    return it == m_entries.constEnd() ? 0 : it->cache.evaluations;
}

void MotionGraph::invalidate(int id)
{
    if (m_entries.contains(id))
        touch(id);
}

void MotionGraph::invalidateAll()
{
    for (const GraphNode &n : m_nodes)
        touch(n.id);
}

} // namespace ms
