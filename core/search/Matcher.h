#pragma once

#include "analysis/PoseFeatures.h"
#include "search/FeatureDistance.h"
#include "search/Query.h"

#include <limits>
#include <vector>

namespace ms {

// The costs of the matching DP (DESIGN.md, "Matching"), chosen with bench_retrieval
// (MOTIONSKETCH_SWEEP=1 prints the alternatives). Passing over motion keyframes costs nothing
// by default: the timing term already prices the time they take, and charging them as well
// lowered P@10 from 0.654 to 0.648 (0.02) and 0.632 (0.05).
struct MatchCosts
{
    double skipQuery = 2.0;    // a query keyframe left unmatched (the vertical step)
    double skipKeyframe = 0.0; // each motion keyframe passed over between two matches
    double timing = 0.1;       // times |log(motion interval / sketch interval)| per transition
    double weightFloor = 0.25; // uniform part of the per-feature weights
    bool ordered = true;       // false: every query keyframe takes its best keyframe, in any order
    bool varianceWeights = true;
};

struct Match
{
    double cost = 0;
    std::vector<int> keyframeOfQuery; // index into the motion's keyframes, -1 when skipped
                                      // (empty when matched without the path)
    int first = -1, last = -1;        // first and last matched motion keyframe
    bool pruned = false;              // the cost is only a lower bound above the threshold
};

// Scores motions against one query: weighted L1 distance between normalised features (the
// weight of a feature grows with its spread across the query's keyframes), then a DP over
// (query keyframe x motion keyframe) that keeps the query's order, prices skips and compares
// the motion's timing with the sketch's. Motion keyframes before the first and after the last
// match are free, so a short query finds its part of a long clip.
class Matcher
{
public:
    // Buffers reused from one motion to the next; a search keeps one per thread and passes it
    // in (a thread_local lookup per motion costs as much as a small motion's matching).
    struct Scratch
    {
        std::vector<float> distances, hypotheses, best, prefix, cost, logMotion;
    };

    Matcher(const Query &query, const FeatureNormalizer &normalizer, const MatchCosts &costs = {},
            FeatureDistance::Kernel kernel = FeatureDistance::bestKernel());

    int queryLength() const { return int(m_times.size()); }
    const std::vector<float> &weights() const { return m_weights; }

    // features: n rows of kFeatureCount normalised floats; frames: the keyframes' frame numbers.
    // A motion whose cost cannot come below pruneAbove is not matched in full: the result is
    // then marked pruned and carries a lower bound (the DP without its timing term, checked
    // after each query keyframe), which is what keeps top-K searches near memory speed.
    // Without withPath only the cost is computed (the search's first pass over every motion).
    Match match(const float *features, const int *frames, int n, double fps,
                double pruneAbove = std::numeric_limits<double>::infinity(),
                bool withPath = true) const;

    // The first half of match for many motions at once: out[i * stride + j] = distance of
    // query keyframe i to rows[j]. The search computes a run of consecutive motions' rows in
    // one call (full vector blocks, no per-motion tails) and then matches each motion's slice.
    void distances(const float *rows, int rowCount, float *out, size_t stride,
                   Scratch &scratch) const;
    // match() on distances already computed: d[i * stride + j] for the motion's n keyframes.
    Match matchDistances(const float *d, size_t stride, const int *frames, int n, double fps,
                         double pruneAbove, bool withPath, Scratch &scratch) const;

    // The weighted distance of query keyframe i (best hypothesis) to one normalised row.
    double distance(int i, const float *row) const;
    FeatureDistance::Kernel kernel() const { return m_distance.kernel(); }

private:
    // One query keyframe's row of the timeless DP; returns its cheapest cell.
    float timelessRow(int i, const float *distances, int n, float *prefix, float *cost) const;

    MatchCosts m_costs;
    std::vector<double> m_times;
    std::vector<double> m_logInterval; // log of the sketch time from keyframe a to b, [a * m + b]
    std::vector<std::vector<FeatureVector>> m_hypotheses; // normalised
    std::vector<float> m_weights;
    FeatureDistance m_distance;
};

} // namespace ms
