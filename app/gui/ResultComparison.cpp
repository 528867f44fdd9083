#include "gui/ResultComparison.h"

#include <QCoreApplication>

namespace ms {

std::optional<SketchComparison> resultComparison(const Sketch &sketch,
                                                 const std::vector<KeyframeReading> &readings,
                                                 const std::vector<int> &segment,
                                                 const SearchResult &result, int preferred)
{
    if (readings.size() != sketch.keyframes.size() || result.matches.empty())
        return std::nullopt;
    // The query holds the segment's keyframes that could be read, in order (SketchQuery).
    std::vector<int> queried;
    for (int k : segment)
        if (k >= 0 && k < int(readings.size()) && !readings[size_t(k)].hypotheses.empty())
            queried.push_back(k);
    int keyframe = -1, frame = 0;
    for (const auto &[query, matched] : result.matches) {
        if (query < 0 || query >= int(queried.size()))
            continue;
        const int k = queried[size_t(query)];
        if (keyframe < 0 || k == preferred) {
            keyframe = k;
            frame = matched;
        }
    }
    if (keyframe < 0)
        return std::nullopt;
    const SketchKeyframe &drawn = sketch.keyframes[size_t(keyframe)];
    const KeyframeReading &reading = readings[size_t(keyframe)];
    SketchComparison comparison;
    comparison.strokes = drawn.strokes;
    if (drawn.joints)
        comparison.joints = drawn.joints;
    else if (reading.figure)
        comparison.joints = reading.figure->joints;
    if (!reading.lifts.empty()) {
        comparison.yaw = reading.lifts.front().yaw;
        comparison.pitch = reading.lifts.front().pitch;
    }
    comparison.frame = frame;
    comparison.caption =
        QCoreApplication::translate("ResultComparison", "Keyframe %1").arg(keyframe + 1);
    return comparison;
}

} // namespace ms
