#pragma once

#include "Result.h"
#include "compose/MotionSequence.h"
#include "graph/ClipLoader.h"
#include "graph/GraphNode.h"

#include <QHash>
#include <QSet>

#include <atomic>
#include <memory>
#include <optional>
#include <vector>

namespace ms {

// The output of node `from` into input `port` of node `to`.
struct GraphEdge
{
    int from = 0;
    int to = 0;
    int port = 0;
    bool operator==(const GraphEdge &) const = default;
};

// What evaluating a node gave: its motion with the composition's marks, or the first error
// upstream of it and the node that raised it.
struct GraphEvaluation
{
    std::shared_ptr<const ComposedMotion> result; // null on failure
    int errorNode = -1;
    QString error; // "node 3 (blend): ..."
    bool ok() const { return result != nullptr; }
};

// How far an evaluation of the whole graph is, read from another thread, and its brake: an
// evaluation stops before the next node once `stop` is set.
struct EvaluationProgress
{
    std::atomic<bool> stop = false;
    std::atomic<int> done = 0;  // nodes looked at
    std::atomic<int> total = 0; // nodes to look at
};

// A node graph that evaluates to a motion (DESIGN.md, "Editing and generation"). Edits are
// checked as they are made: an edge that would close a cycle, join ports of other types or
// feed an input that is already fed is refused with the reason, so a graph is always a DAG
// with at most one edge per input. Evaluation pulls from the Output node; every node keeps its
// last result, stamped, and is evaluated again only when its parameters changed or an input's
// stamp did, so editing one clip leaves the rest of the graph's work alone. A copy can be
// evaluated elsewhere (on a worker) and its results taken back (adoptResults): stamps are
// unique across all graphs, so a result never passes for another.
class MotionGraph
{
public:
    explicit MotionGraph(ClipLoader loader = {});

    // Clip nodes read through this; setting it forgets every Clip node's result.
    void setLoader(ClipLoader loader);

    // A node with the kind's default parameters overridden by `parameters`; its id, or why not
    // (a bad parameter, a second Output node). id 0 picks the next free one.
    Result<int> addNode(NodeKind kind, QPointF position = {}, const QVariantMap &parameters = {},
                        int id = 0);
    Status removeNode(int id); // and its edges
    // Setting Concatenate's "inputs" fits its "blends" to the new count (new junctions take the
    // last length) and drops the edges into ports that are gone.
    Status setParameter(int id, const QString &name, const QVariant &value);
    Status setPosition(int id, QPointF position);

    Status connect(const GraphEdge &edge);
    Status disconnect(const GraphEdge &edge);

    const std::vector<GraphNode> &nodes() const { return m_nodes; }
    const GraphNode *node(int id) const;
    const std::vector<GraphEdge> &edges() const { return m_edges; }
    std::optional<GraphEdge> edgeInto(int node, int port) const;
    std::optional<int> outputNode() const;
    // Whether `to` can be reached from `from` along edges (a node reaches itself).
    bool reaches(int from, int to) const;

    // Evaluates the Output node (or any node) and what it needs.
    GraphEvaluation evaluate();
    GraphEvaluation evaluate(int id);
    // Every node, each once, in one pass over the graph (what the node editor shows of each);
    // with `progress`, reported there and stopped when it says so.
    void evaluateAll(EvaluationProgress *progress = nullptr);
    // The nodes whose last evaluation no longer stands for the graph as it is (never evaluated,
    // edited since, or fed by one of these): what evaluateAll() would compute.
    QSet<int> outdatedNodes() const;
    // Takes the results of a copy of this graph evaluated elsewhere, for every node that is as
    // it was when copied and fed as it was; the others keep theirs (and stay outdated unless
    // they were evaluated here meanwhile).
    void adoptResults(const MotionGraph &evaluated);
    // The node's result as last evaluated, without evaluating anything; null result when it
    // never was.
    GraphEvaluation lastEvaluation(int id) const;
    // The nodes id reads from, directly or not, each after its inputs, id last: an order to
    // compute in without recursion.
    std::vector<int> upstreamOrder(int id) const;
    // For a whole pass over the graph, looked up in constant time: each node by its id, and the
    // node feeding each input, (node, port) -> node.
    QHash<int, const GraphNode *> nodesById() const;
    QHash<std::pair<int, int>, int> feeders() const;
    // The node's own error in its last evaluation (not one it only passed on), or empty.
    QString nodeError(int id) const;
    // How many times the node has been computed: what the caching tests count.
    int evaluationCount(int id) const;
    // Every node keeps its result, so a long chain over long clips holds many motions: past
    // this many bytes of results a node is refused (an error naming the limit) rather than the
    // machine running out of memory.
    static constexpr qint64 kDefaultResultBudget = qint64(1280) << 20;
    void setResultBudget(qint64 bytes) { m_resultBudget = bytes; }
    qint64 resultBudget() const { return m_resultBudget; }
    // Of the budget, bytes held elsewhere meanwhile (a copy on a worker: the results the graph
    // it came from keeps until it takes the copy's).
    void setReservedBytes(qint64 bytes) { m_reservedBytes = bytes; }
    // What the results kept take, in bytes: all of them, or those of some nodes.
    qint64 resultBytes() const;
    qint64 resultBytes(const QSet<int> &nodes) const;
    // Forgets a node's result (its file changed on disk), or every result.
    void invalidate(int id);
    void invalidateAll();

private:
    struct Cache
    {
        quint64 stamp = 0;   // 0: never evaluated
        quint64 version = 0; // of the parameters it was computed with (0: none)
        std::vector<quint64> inputStamps;
        std::shared_ptr<const ComposedMotion> result;
        qint64 bytes = 0; // result's
        int errorNode = -1;
        QString error;
        int evaluations = 0;
    };
    struct Entry
    {
        // Drawn from one count for every graph, as stamps are: a node added again under an
        // old id, or a graph swapped in, never matches a result computed for another.
        quint64 version = 0;
        Cache cache;
    };

    GraphNode *findNode(int id);
    void touch(int id);
    // The nodes the roots read from, and the roots, each after its inputs, in one walk.
    std::vector<int> upstreamOrder(const std::vector<int> &roots) const;
    // Every node, each after its inputs.
    std::vector<int> wholeOrder() const;
    // The stamps of the results feeding each input of the node now (0: none), and whether a
    // cache holds the node's result for them: the test before anything is computed or taken.
    std::vector<quint64> inputStamps(const GraphNode &node,
                                     const QHash<std::pair<int, int>, int> &feeders) const;
    static bool holds(const Cache &cache, const Entry &entry, const std::vector<quint64> &stamps)
    {
        return cache.stamp != 0 && cache.version == entry.version && cache.inputStamps == stamps;
    }
    void evaluateIn(const std::vector<int> &order, EvaluationProgress *progress = nullptr);
    void evaluateOne(const GraphNode &node, const QHash<std::pair<int, int>, int> &feeders,
                     qint64 *heldBytes);

    ClipLoader m_loader;
    std::vector<GraphNode> m_nodes;
    std::vector<GraphEdge> m_edges;
    QHash<int, Entry> m_entries;
    qint64 m_resultBudget = kDefaultResultBudget;
    qint64 m_reservedBytes = 0;
    // reaches()'s index of the edges by where they start; dropped when an edge goes.
    mutable QMultiHash<int, int> m_downstream;
    mutable bool m_downstreamValid = false;
};

} // namespace ms
