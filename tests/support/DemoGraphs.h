#pragma once

// What the node editor's and the timeline's tests share: clips from the built-in demo
// performances (no data needed) and a graph's JSON to compare before and after an undo.

#include "demo/DemoPerformances.h"
#include "graph/GraphJson.h"

#include <QJsonDocument>

namespace ms::test {

// Demo performances by action name ("walk", "punch"), in the normal style.
inline ClipLoader demoLoader()
{
    return [](const QString &path, int) -> Result<Motion> {
        Motion m = DemoPerformances::perform(path, u"normal"_qs);
        if (m.frameCount() == 0)
            return Result<Motion>::failure(u"%1: no such demo clip"_qs.arg(path));
        return m;
    };
}

inline QByteArray graphJson(const MotionGraph &graph)
{
    return QJsonDocument(GraphJson::write(graph)).toJson(QJsonDocument::Compact);
}

} // namespace ms::test
