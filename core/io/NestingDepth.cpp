#include "io/NestingDepth.h"

#include <QHash>
#include <QIODevice>
#include <QJsonArray>
#include <QXmlStreamReader>
#include <QtEndian>

#include <algorithm>
#include <vector>

namespace ms {

namespace {

constexpr char kBinaryFbx[] = "Kaydara FBX Binary  ";

// Binary FBX: node records nest by their end offsets (FBX 7.5 and later: 64-bit ones); a null
// record closes a nested list, and a parent's end closes any list an exporter left open.
int binaryFbxDepth(QIODevice &device, int limit)
{
    QByteArray header = device.read(27);
    if (header.size() < 27)
        return 0;
    const quint32 version = qFromLittleEndian<quint32>(header.constData() + 23);
    const int wide = version >= 7500 ? 8 : 4;
    const qint64 size = device.size();
    std::vector<quint64> ends;
    int deepest = 0;
    quint64 at = 27;
    while (at < quint64(size)) {
        while (!ends.empty() && at >= ends.back())
            ends.pop_back();
        if (!device.seek(qint64(at)))
            break;
        const QByteArray record = device.read(3 * wide + 1);
        if (record.size() < 3 * wide + 1)
            break;
        auto field = [&](int i) {
            return wide == 8 ? qFromLittleEndian<quint64>(record.constData() + i * 8)
                             : quint64(qFromLittleEndian<quint32>(record.constData() + i * 4));
        };
        const quint64 end = field(0), properties = field(2);
        const auto nameLength = quint8(record[3 * wide]);
        if (end == 0) { // a null record: the list it closes ends here
            if (ends.empty())
                break;
            at = ends.back();
            ends.pop_back();
            continue;
        }
        if (end <= at || end > quint64(size))
            break; // malformed: assimp says so itself
        const quint64 children = at + quint64(3 * wide + 1) + nameLength + properties;
        if (children < end) {
            ends.push_back(end);
            deepest = std::max(deepest, int(ends.size()));
            if (deepest > limit)
                break;
            at = children;
        } else {
            at = end;
        }
    }
    return deepest;
}

int asciiFbxDepth(QIODevice &device, int limit)
{
    int depth = 0, deepest = 0;
    bool inString = false, inComment = false;
    char c = 0;
    while (device.getChar(&c)) {
        if (inComment) {
            inComment = c != '\n';
        } else if (inString) {
            inString = c != '"';
        } else if (c == ';') {
            inComment = true;
        } else if (c == '"') {
            inString = true;
        } else if (c == '{') {
            deepest = std::max(deepest, ++depth);
            if (deepest > limit)
                break;
        } else if (c == '}') {
            depth = std::max(0, depth - 1);
        }
    }
    return deepest;
}

// The longest chain of nodes along `children` (node i's are children[i]), each node counting
// one, found without recursion; past `limit` it stops. A child already on the way down is a
// cycle: not followed round, and said.
// *expanded (when asked): how many nodes the tree grows to when every reference is copied out,
// as assimp does with instanced nodes; it saturates at kMostExpanded.
constexpr qint64 kMostExpanded = qint64(1) << 22;

int longestChain(const std::vector<std::vector<int>> &children, int limit, bool *cycle,
                 qint64 *expanded = nullptr)
{
    const size_t n = children.size();
    std::vector<int> below(n, -1); // -1 not seen, -2 on the stack now
    std::vector<qint64> size(n, 1);
    int deepest = 0;
    for (size_t root = 0; root < n && deepest <= limit; ++root) {
        if (below[root] >= 0)
            continue;
        std::vector<std::pair<size_t, size_t>> stack{{root, 0}}; // node, next child
        below[root] = -2;
        while (!stack.empty()) {
            auto &[node, next] = stack.back();
            if (next < children[node].size()) {
                const int child = children[node][next++];
                if (child < 0 || size_t(child) >= n)
                    continue;
                if (int(stack.size()) > limit)
                    return limit + 1;
                if (below[size_t(child)] == -2 && cycle)
                    *cycle = true;
                if (below[size_t(child)] == -1) {
                    below[size_t(child)] = -2;
                    stack.emplace_back(size_t(child), 0);
                }
                continue;
            }
            int depth = 1;
            for (const int child : children[node])
                if (child >= 0 && size_t(child) < n) {
                    depth = std::max(depth, below[size_t(child)] + 1);
                    size[node] = std::min(kMostExpanded, size[node] + size[size_t(child)]);
                }
            below[node] = depth;
            if (expanded)
                *expanded = std::max(*expanded, size[node]);
            deepest = std::max(deepest, depth);
            stack.pop_back();
        }
    }
    return deepest;
}

} // namespace

int NestingDepth::ofCollada(QIODevice &device, int limit, bool *cycle)
{
    // assimp follows <instance_node url="#id"> into the node it names as it follows a child
    // node, so the depth it recurses to is that of the nodes joined both ways, not the XML's.
    QXmlStreamReader xml(&device);
    int depth = 0, deepest = 0;
    std::vector<std::vector<int>> children;
    std::vector<int> open;                          // the <node>s around this point
    std::vector<std::pair<int, QString>> instances; // (node, id it instances)
    // assimp finds an instanced node by its id and, failing that, by its name: both lead.
    QMultiHash<QString, int> names;
    constexpr size_t kMostNodes = size_t(1) << 22;
    while (!xml.atEnd() && deepest <= limit) {
        if (children.size() >= kMostNodes)
            return limit + 1; // no skeleton has this many nodes; not measured further
        const QXmlStreamReader::TokenType token = xml.readNext();
        if (token == QXmlStreamReader::StartElement) {
            deepest = std::max(deepest, ++depth);
            if (xml.name() == u"node") {
                const int node = int(children.size());
                children.emplace_back();
                if (!open.empty())
                    children[size_t(open.back())].push_back(node);
                for (const char *key : {"id", "name"})
                    if (const QString value = xml.attributes().value(QLatin1String(key)).toString();
                        !value.isEmpty())
                        names.insert(value, node);
                open.push_back(node);
            } else if (xml.name() == u"instance_node" && !open.empty()) {
                const QStringView url = xml.attributes().value(QStringLiteral("url"));
                if (url.startsWith(u'#'))
                    instances.emplace_back(open.back(), url.mid(1).toString());
            }
        } else if (token == QXmlStreamReader::EndElement) {
            --depth;
            if (xml.name() == u"node" && !open.empty())
                open.pop_back();
        }
    }
    if (deepest > limit)
        return deepest;
    for (const auto &[node, id] : instances)
        for (auto target = names.constFind(id); target != names.cend() && target.key() == id;
             ++target)
            children[size_t(node)].push_back(*target);
    // The elements around the outermost nodes (COLLADA, library_visual_scenes, visual_scene)
    // are a few levels on top of the node chain.
    qint64 expanded = 0;
    const int chain = longestChain(children, limit, cycle, &expanded);
    // Shallow but wide: a node instanced a thousand times, a few levels deep, is copied out
    // into a billion nodes. Counted as nesting past the limit, since assimp cannot read it.
    if (expanded >= kMostExpanded)
        return limit + 1;
    return std::max(deepest, chain + 3);
}

int NestingDepth::ofXml(QIODevice &device, int limit)
{
    QXmlStreamReader xml(&device);
    int depth = 0, deepest = 0;
    while (!xml.atEnd() && deepest <= limit) {
        const QXmlStreamReader::TokenType token = xml.readNext();
        if (token == QXmlStreamReader::StartElement)
            deepest = std::max(deepest, ++depth);
        else if (token == QXmlStreamReader::EndElement)
            --depth;
    }
    return deepest;
}

int NestingDepth::ofFbx(QIODevice &device, int limit)
{
    if (device.peek(int(sizeof kBinaryFbx) - 1) == kBinaryFbx)
        return binaryFbxDepth(device, limit);
    return asciiFbxDepth(device, limit);
}

int NestingDepth::ofGltfNodes(const QJsonObject &gltf, int limit)
{
    const QJsonArray nodes = gltf.value(u"nodes").toArray();
    std::vector<std::vector<int>> children(size_t(nodes.size()));
    for (qsizetype i = 0; i < nodes.size(); ++i)
        for (const QJsonValue &c : nodes[i].toObject().value(u"children").toArray())
            children[size_t(i)].push_back(int(c.toInteger(-1)));
    // A cycle is not followed round: assimp refuses it with its own message.
    return longestChain(children, limit, nullptr);
}

} // namespace ms
