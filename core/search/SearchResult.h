#pragma once

#include <utility>
#include <vector>

namespace ms {

// One motion's best match to a query.
struct SearchResult
{
    int motion = -1; // index in the database
    double cost = 0;
    int startFrame = 0, endFrame = 0;         // the matched span
    std::vector<std::pair<int, int>> matches; // (query keyframe, frame)
};

} // namespace ms
