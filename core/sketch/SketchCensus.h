#pragma once

#include <QByteArray>

namespace ms {

// What a sketch file really holds, counted on the raw bytes before QJsonDocument builds a tree
// of it: that tree costs about 150 bytes per array, so a 60 MB file of points would take
// gigabytes. The scan does not validate; on text that is not JSON its counts are meaningless
// but bounded, and QJsonDocument then reports the syntax error.
struct SketchCensus
{
    qint64 points = 0; // elements of keyframes[].strokes[].points
    qint64 values = 0; // every value: containers, numbers, strings, literals

    static SketchCensus of(const QByteArray &json);
};

} // namespace ms
