#pragma once

#include <cstddef>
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
    // How far the motion strays from the trails drawn on the query (TrailAgreement, 0..4,
    // already weighed into cost); < 0 when none was drawn or the result was not looked at.
    double trailCost = -1;

    // The same clip and matched span, whatever the cost: a choice found again among results.
    bool sameSpan(const SearchResult &other) const
    {
        return motion == other.motion && startFrame == other.startFrame &&
               endFrame == other.endFrame;
    }
};

// Where result's clip and span stand among results; -1 when they are not there.
inline int indexOfSpan(const std::vector<SearchResult> &results, const SearchResult &result)
{
    for (std::size_t i = 0; i < results.size(); ++i)
        if (results[i].sameSpan(result))
            return int(i);
    return -1;
}

} // namespace ms
