#pragma once

#include "Result.h"
#include "analysis/PoseFeatures.h"

#include <vector>

namespace ms {

class Motion;

// A search query: keyframes in order, each with its time on the sketch timeline and one or
// more pose hypotheses (a sketch's 3D lifts and left/right readings; one for an example pose).
// Features are raw; the matcher normalises them with the database's statistics.
struct QueryKeyframe
{
    double time = 0; // seconds
    std::vector<FeatureVector> hypotheses;
};

struct Query
{
    std::vector<QueryKeyframe> keyframes;

    // Poses at the given frames of a motion, timed as in the motion (query by example).
    static Result<Query> fromMotion(const Motion &motion, const std::vector<int> &frames);
};

} // namespace ms
