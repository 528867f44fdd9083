#pragma once

#include "Result.h"
#include "graph/MotionGraph.h"

#include <QJsonObject>

namespace ms {

// A MotionGraph as JSON, the form it takes inside a project file:
//   {"format": "motionsketch-graph", "version": 1,
//    "nodes": [{"id": 1, "kind": "clip", "x": 0, "y": 0, "parameters": {"path": "...", ...}}],
//    "edges": [{"from": 1, "to": 3, "port": 0}]}
// Reading checks everything a graph's edits check (kinds, parameters, ports, cycles) and names
// the first problem and where it is. Every parameter is written, defaults too, so that a file
// still says what the graph was after a default changes.
class GraphJson
{
public:
    static QJsonObject write(const MotionGraph &graph);
    // A graph read from JSON, with the given loader for its clips.
    static Result<MotionGraph> read(const QJsonObject &json, ClipLoader loader = {});
};

} // namespace ms
