#pragma once

#include "Result.h"
#include "search/Query.h"
#include "sketch/Sketch.h"

#include <QString>
#include <QTextStream>

#include <vector>

namespace ms {

class MotionDatabase;

// A sketch file read as the search reads it: one query per segment and the keyframes each
// kept (a keyframe that could not be read is left out, with a line on `log` saying why).
struct SketchInput
{
    std::vector<Query> queries;
    std::vector<std::vector<int>> segments; // the keyframes each query searched
    int keyframeCount = 0;                  // the sketch's, read or not
    Sketch sketch;                          // as the file has it

    static Result<SketchInput> read(const QString &path, const MotionDatabase &database,
                                    QTextStream &log);
};

} // namespace ms
