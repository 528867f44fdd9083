#pragma once

#include <QJsonObject>

class QIODevice;

namespace ms {

// How deep a file's structure nests, measured without recursion and without reading more than
// a pass over the file: Collada's XML elements, FBX's blocks (ASCII) or node records (binary),
// glTF's node hierarchy. assimp 5.2.5 reads all three recursively and overflows its stack
// somewhere between 3,000 and 10,000 levels, which kills the process (an index run with it).
// Each stops counting once past `limit`, so a hostile file costs no more than a real one.
struct NestingDepth
{
    // The deepest element nesting; a malformed document is measured up to where it breaks.
    static int ofXml(QIODevice &device, int limit);
    // Collada: the deeper of the element nesting and the longest chain of nodes through child
    // nodes and <instance_node> references (which assimp follows the same way); nodes that
    // instance one another round a circle set *cycle.
    static int ofCollada(QIODevice &device, int limit, bool *cycle);
    // The deepest block (ASCII: braces outside strings and comments) or node record (binary).
    static int ofFbx(QIODevice &device, int limit);
    // The longest chain of "children" from any node (a cycle is not followed round).
    static int ofGltfNodes(const QJsonObject &gltf, int limit);
};

} // namespace ms
