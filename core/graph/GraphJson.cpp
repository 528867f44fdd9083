#include "graph/GraphJson.h"

#include <QCoreApplication>
#include <QJsonArray>

#include <algorithm>

namespace ms {

namespace {

// Tr::tr, not a free tr(): lupdate files a call under the class it sits in unless the
// context comes from Q_DECLARE_TR_FUNCTIONS, and then its translation would never be found.
struct Tr
{
    Q_DECLARE_TR_FUNCTIONS(MotionGraph)
};

// More than a user would ever wire: a hostile file is refused before it costs anything.
constexpr int kMaxNodes = 10000;
constexpr int kMaxEdges = 4 * kMaxNodes;

template <typename T> QJsonArray jsonArray(const QList<T> &items)
{
    QJsonArray list;
    for (const T &item : items)
        list.append(item);
    return list;
}

QJsonValue parameterToJson(const QVariant &value)
{
    if (value.typeId() == qMetaTypeId<QList<int>>())
        return jsonArray(value.value<QList<int>>());
    if (value.typeId() == qMetaTypeId<QList<double>>())
        return jsonArray(value.value<QList<double>>());
    return QJsonValue::fromVariant(value);
}

std::optional<int> intField(const QJsonObject &o, const QString &key)
{
    const QJsonValue v = o.value(key);
    if (!v.isDouble() || v.toDouble() != double(v.toInt()))
        return std::nullopt;
    return v.toInt();
}

} // namespace

QJsonObject GraphJson::write(const MotionGraph &graph)
{
    // In a canonical order (nodes by id, edges by the input they feed), not the order of the
    // edits: a graph edited and then undone writes the same file it wrote before.
    std::vector<const GraphNode *> sortedNodes;
    for (const GraphNode &n : graph.nodes())
        sortedNodes.push_back(&n);
    std::sort(sortedNodes.begin(), sortedNodes.end(),
              [](const GraphNode *a, const GraphNode *b) { return a->id < b->id; });
    std::vector<GraphEdge> sortedEdges = graph.edges();
    std::sort(sortedEdges.begin(), sortedEdges.end(), [](const GraphEdge &a, const GraphEdge &b) {
        return std::pair(a.to, a.port) < std::pair(b.to, b.port);
    });
    QJsonArray nodes, edges;
    for (const GraphNode *node : sortedNodes) {
        const GraphNode &n = *node;
        QJsonObject parameters;
        for (auto it = n.parameters.begin(); it != n.parameters.end(); ++it)
            parameters.insert(it.key(), parameterToJson(it.value()));
        nodes.append(QJsonObject{{u"id"_qs, n.id},
                                 {u"kind"_qs, nodeKindName(n.kind)},
                                 {u"x"_qs, n.position.x()},
                                 {u"y"_qs, n.position.y()},
                                 {u"parameters"_qs, parameters}});
    }
    for (const GraphEdge &e : sortedEdges)
        edges.append(QJsonObject{{u"from"_qs, e.from}, {u"to"_qs, e.to}, {u"port"_qs, e.port}});
    return {{u"format"_qs, u"motionsketch-graph"_qs},
            {u"version"_qs, 1},
            {u"nodes"_qs, nodes},
            {u"edges"_qs, edges}};
}

Result<MotionGraph> GraphJson::read(const QJsonObject &json, ClipLoader loader)
{
    using R = Result<MotionGraph>;
    auto fail = [](const QString &why) { return R::failure(Tr::tr("graph: %1").arg(why)); };
    if (json.value(u"format"_qs).toString() != u"motionsketch-graph")
        return fail(Tr::tr("not a motionsketch-graph"));
    if (json.value(u"version"_qs).toInt() != 1)
        return fail(Tr::tr("version %1 is not one this program reads")
                        .arg(json.value(u"version"_qs).toVariant().toString()));
    if (!json.value(u"nodes"_qs).isArray() || !json.value(u"edges"_qs).isArray())
        return fail(Tr::tr("\"nodes\" and \"edges\" must be lists"));
    const QJsonArray nodes = json.value(u"nodes"_qs).toArray();
    const QJsonArray edges = json.value(u"edges"_qs).toArray();
    if (nodes.size() > kMaxNodes || edges.size() > kMaxEdges)
        return fail(Tr::tr("%1 nodes and %2 edges are more than a graph can hold")
                        .arg(nodes.size())
                        .arg(edges.size()));

    MotionGraph graph(std::move(loader));
    for (qsizetype i = 0; i < nodes.size(); ++i) {
        const QJsonObject o = nodes[i].toObject();
        const QString where = Tr::tr("node %1 in the list").arg(i + 1);
        const std::optional<int> id = intField(o, u"id"_qs);
        if (!id || *id <= 0)
            return fail(Tr::tr("%1 has no positive whole \"id\"").arg(where));
        const std::optional<NodeKind> kind = nodeKindFromName(o.value(u"kind"_qs).toString());
        if (!kind)
            return fail(Tr::tr("node %1 is of no known kind (\"%2\")")
                            .arg(*id)
                            .arg(o.value(u"kind"_qs).toString()));
        const QJsonValue x = o.value(u"x"_qs), y = o.value(u"y"_qs);
        if (!(x.isDouble() || x.isUndefined()) || !(y.isDouble() || y.isUndefined()))
            return fail(Tr::tr("node %1: \"x\" and \"y\" must be numbers").arg(*id));
        if (!o.value(u"parameters"_qs).isObject() && !o.value(u"parameters"_qs).isUndefined())
            return fail(Tr::tr("node %1: \"parameters\" must be an object").arg(*id));
        const Result<int> added =
            graph.addNode(*kind, QPointF(x.toDouble(), y.toDouble()),
                          o.value(u"parameters"_qs).toObject().toVariantMap(), *id);
        if (!added)
            return fail(added.error());
    }
    for (qsizetype i = 0; i < edges.size(); ++i) {
        const QJsonObject o = edges[i].toObject();
        const std::optional<int> from = intField(o, u"from"_qs), to = intField(o, u"to"_qs),
                                 port = intField(o, u"port"_qs);
        if (!from || !to || !port)
            return fail(
                Tr::tr("edge %1 needs whole numbers \"from\", \"to\" and \"port\"").arg(i + 1));
        const Status connected = graph.connect({*from, *to, *port});
        if (!connected)
            return fail(Tr::tr("edge %1: %2").arg(i + 1).arg(connected.error()));
    }
    return graph;
}

} // namespace ms
