#include "io/NestingDepth.h"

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

} // namespace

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
    const qsizetype n = nodes.size();
    // Depth below each node, found children first (an explicit stack, no recursion).
    std::vector<int> below(size_t(n), -1); // -1 not seen, -2 on the stack now
    int deepest = 0;
    for (qsizetype root = 0; root < n && deepest <= limit; ++root) {
        if (below[size_t(root)] >= 0)
            continue;
        std::vector<std::pair<qsizetype, qsizetype>> stack{{root, 0}}; // node, next child
        below[size_t(root)] = -2;
        while (!stack.empty()) {
            auto &[node, next] = stack.back();
            const QJsonArray children = nodes[node].toObject().value(u"children").toArray();
            if (next < children.size()) {
                const qsizetype child = children[next++].toInteger(-1);
                if (child < 0 || child >= n)
                    continue; // assimp refuses it with its own message
                if (int(stack.size()) > limit)
                    return limit + 1;
                if (below[size_t(child)] == -1) { // (one on the stack: a cycle, which assimp
                                                  // refuses with its own message)
                    below[size_t(child)] = -2;
                    stack.emplace_back(child, 0);
                }
                continue;
            }
            int depth = 1;
            for (const QJsonValue &c : children) {
                const qsizetype child = c.toInteger(-1);
                if (child >= 0 && child < n)
                    depth = std::max(depth, below[size_t(child)] + 1);
            }
            below[size_t(node)] = depth;
            deepest = std::max(deepest, depth);
            stack.pop_back();
        }
    }
    return deepest;
}

} // namespace ms
