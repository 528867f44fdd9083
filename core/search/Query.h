#pragma once

#include "Result.h"
#include "analysis/PoseFeatures.h"
#include "compose/DrawnPose.h"
#include "search/SearchResult.h"

#include <functional>
#include <vector>

namespace ms {

class Motion;
class MotionDatabase;

// A search query: keyframes in order, each with its time on the sketch timeline and one or
// more pose hypotheses (a sketch's 3D lifts and left/right readings; one for an example pose).
// Features are raw; the matcher normalises them with the database's statistics.
struct QueryKeyframe
{
    double time = 0; // seconds
    std::vector<FeatureVector> hypotheses;
    DrawnPose drawing; // as the sketch drew it, for a Warp to follow (nothing for an example)
};

struct Query
{
    std::vector<QueryKeyframe> keyframes;
    // Optional: a second, costlier look at the cheapest results that may raise their costs
    // (a sketch's ViewAgreement). The search hands it its best kRescoreDepth before taking
    // the top ones, so what it demotes makes room for what it keeps.
    std::function<void(const MotionDatabase &, std::vector<SearchResult> &)> rescore;
    static constexpr int kRescoreDepth = 100;

    // Each keyframe's time, in order: the timing a composition follows.
    std::vector<double> times() const
    {
        std::vector<double> t;
        for (const QueryKeyframe &k : keyframes)
            t.push_back(k.time);
        return t;
    }

    // Each keyframe as drawn, in order: the poses a composition bends its clips towards.
    std::vector<DrawnPose> drawings() const
    {
        std::vector<DrawnPose> d;
        for (const QueryKeyframe &k : keyframes)
            d.push_back(k.drawing);
        return d;
    }

    // Poses at the given frames of a motion, timed as in the motion (query by example).
    static Result<Query> fromMotion(const Motion &motion, const std::vector<int> &frames);
};

} // namespace ms
