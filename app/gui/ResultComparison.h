#pragma once

#include "SketchComparison.h"
#include "search/SearchEngine.h"
#include "sketch/Sketch.h"
#include "sketch/SketchQuery.h"

#include <optional>
#include <vector>

namespace ms {

// The side-by-side comparison of a played search result (GlSkeletonViewport): a keyframe of
// the result's segment as the search read it (its strokes, its figure, the view its best 3D
// reading was seen from) and the frame of the clip it was matched with. The keyframe is
// `preferred` (the storyboard's current one) when the result matched it, else the segment's
// first matched keyframe. readings are SketchSearch's, of the same sketch; none is made
// when they are of another sketch or the result matched no keyframe.
std::optional<SketchComparison> resultComparison(const Sketch &sketch,
                                                 const std::vector<KeyframeReading> &readings,
                                                 const std::vector<int> &segment,
                                                 const SearchResult &result, int preferred);

} // namespace ms
