#include "sketch/Sketch.h"

namespace ms {

std::vector<std::vector<int>> Sketch::effectiveSegments() const
{
    if (!segments.empty())
        return segments;
    std::vector<int> all(keyframes.size());
    for (size_t i = 0; i < all.size(); ++i)
        all[i] = int(i);
    return {all};
}

int Sketch::pointCount() const
{
    int count = 0;
    for (const SketchKeyframe &keyframe : keyframes)
        for (const Stroke &stroke : keyframe.strokes)
            count += int(stroke.points.size());
    return count;
}

} // namespace ms
