#include "cli/SketchInput.h"

#include "database/MotionDatabase.h"
#include "sketch/SketchFile.h"
#include "sketch/SketchQuery.h"

#include <QCoreApplication>

namespace ms {

Result<SketchInput> SketchInput::read(const QString &path, const MotionDatabase &database,
                                      QTextStream &log)
{
    using R = Result<SketchInput>;
    const Result<Sketch> drawing = SketchFile::read(path);
    if (!drawing)
        return R::failure(drawing.error());
    if (!database.hasPoses())
        return R::failure(
            QCoreApplication::translate(
                "Cli", "the index of %1 holds no poses to read sketches with; run index again")
                .arg(database.folder()));
    const PoseLifter lifter(database);
    std::vector<KeyframeReading> readings;
    Result<std::vector<Query>> queries = SketchQuery::queries(*drawing, lifter, {}, &readings);
    for (size_t k = 0; k < readings.size(); ++k)
        if (readings[k].hypotheses.empty())
            log << QCoreApplication::translate("Cli", "keyframe %1 left out: %2\n")
                       .arg(k + 1)
                       .arg(readings[k].reason);
    log.flush();
    if (!queries)
        return R::failure(QStringLiteral("%1: %2").arg(path, queries.error()));
    SketchInput input;
    input.queries = std::move(*queries);
    input.keyframeCount = int(drawing->keyframes.size());
    input.segments = SketchQuery::readKeyframes(*drawing, readings);
    input.sketch = std::move(*drawing);
    return input;
}

} // namespace ms
