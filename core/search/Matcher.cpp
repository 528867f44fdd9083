#include "search/Matcher.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ms {

namespace {

std::vector<std::vector<FeatureVector>> normalized(const Query &query,
                                                   const FeatureNormalizer &normalizer)
{
    std::vector<std::vector<FeatureVector>> result;
    for (const QueryKeyframe &k : query.keyframes) {
        std::vector<FeatureVector> poses;
        for (const FeatureVector &h : k.hypotheses)
            poses.push_back(normalizer.apply(h));
        result.push_back(std::move(poses));
    }
    return result;
}

// Features that change across the query's keyframes are what the user is drawing: they weigh
// more. The floor keeps single-keyframe queries (no spread at all) uniform.
std::vector<float> featureWeights(const std::vector<std::vector<FeatureVector>> &hypotheses,
                                  const MatchCosts &costs)
{
    std::vector<float> weights(kFeatureCount, 1.0f);
    const int m = int(hypotheses.size());
    if (!costs.varianceWeights || m < 2)
        return weights;
    double total = 0;
    for (int k = 0; k < kFeatureCount; ++k) {
        // Over the keyframes that draw the feature (a partial figure's missing limbs do not).
        int drawn = 0;
        for (int i = 0; i < m; ++i)
            drawn += hypotheses[i].empty() || !std::isnan(hypotheses[i].front()[k]);
        double mean = 0, square = 0;
        for (int i = 0; i < m; ++i) {
            const double v = hypotheses[i].empty() ? 0.0 : hypotheses[i].front()[k];
            if (std::isnan(v))
                continue;
            mean += v / drawn;
            square += v * v / drawn;
        }
        weights[k] = float(costs.weightFloor + std::sqrt(std::max(0.0, square - mean * mean)));
        total += weights[k];
    }
    for (float &w : weights)
        w = float(w * kFeatureCount / total);
    return weights;
}

} // namespace

Matcher::Matcher(const Query &query, const FeatureNormalizer &normalizer, const MatchCosts &costs,
                 FeatureDistance::Kernel kernel)
    : m_costs(costs), m_hypotheses(normalized(query, normalizer)),
      m_weights(featureWeights(m_hypotheses, costs)), m_distance(m_hypotheses, m_weights, kernel)
{
    for (const QueryKeyframe &k : query.keyframes)
        m_times.push_back(k.time);
    for (size_t a = 0; a < m_times.size(); ++a)
        for (size_t b = 0; b < m_times.size(); ++b)
            m_logInterval.push_back(std::log(std::max(1e-3, m_times[b] - m_times[a])));
}

double Matcher::distance(int i, const float *row) const
{
    return double(m_distance.distance(i, row));
}

namespace {

// log(frames) for the intervals between keyframes, looked up rather than computed: the
// timing term is evaluated for every pair of keyframes of the motions that reach the full DP.
// Filled before main, so a lookup is a plain load (no guard of a function-local static).
const std::vector<float> kLogFrames = [] {
    std::vector<float> t(4096);
    t[0] = float(std::log(0.5)); // coincident keyframes count as half a frame apart
    for (size_t k = 1; k < t.size(); ++k)
        t[k] = float(std::log(double(k)));
    return t;
}();

float logFrames(int frames)
{
    return frames < int(kLogFrames.size()) ? kLogFrames[size_t(std::max(0, frames))]
                                           : float(std::log(double(frames)));
}

// The smallest of n values: four independent minima, which the compiler turns into one
// vector minimum per four values, where a single running minimum is a chain of dependent
// scalar instructions as slow as the distances themselves.
float minimum(const float *v, int n)
{
    const float inf = std::numeric_limits<float>::infinity();
    float a = inf, b = inf, c = inf, e = inf;
    int j = 0;
    for (; j + 4 <= n; j += 4) {
        a = std::min(a, v[j]);
        b = std::min(b, v[j + 1]);
        c = std::min(c, v[j + 2]);
        e = std::min(e, v[j + 3]);
    }
    for (; j < n; ++j)
        a = std::min(a, v[j]);
    return std::min(std::min(a, b), std::min(c, e));
}

} // namespace

float Matcher::timelessRow(int i, const float *d, int n, float *prefix, float *cost) const
{
    // The matching DP without the timing term (never negative), one query keyframe at a time:
    // prefix[i0 * (n + 1) + j] is the cheapest timeless path ending on query keyframe i0 at a
    // motion keyframe before j (minus the passing costs), so each row is O(i n) rather than
    // the full DP's O(i n^2), and the inner loops over j vectorise.
    const float skipKeyframe = float(m_costs.skipKeyframe), skipQuery = float(m_costs.skipQuery);
    std::fill(cost, cost + n, float(i) * skipQuery); // start here, skipping the query before
    for (int i0 = 0; i0 < i; ++i0) {
        const float *p = prefix + size_t(i0) * (n + 1);
        const float skips = float(i - i0 - 1) * skipQuery - skipKeyframe;
        for (int j = 0; j < n; ++j)
            cost[j] = std::min(cost[j], p[j] + float(j) * skipKeyframe + skips);
    }
    float *p = prefix + size_t(i) * (n + 1);
    p[0] = std::numeric_limits<float>::infinity();
    float cheapest = p[0];
    for (int j = 0; j < n; ++j) {
        const float b = cost[j] + d[j];
        cheapest = std::min(cheapest, b);
        p[j + 1] = std::min(p[j], b - float(j) * skipKeyframe);
    }
    return cheapest;
}

void Matcher::distances(const float *rows, int rowCount, float *out, size_t stride,
                        Scratch &scratch) const
{
    m_distance.matrix(rows, rowCount, out, stride, scratch.hypotheses);
}

Match Matcher::match(const float *features, const int *frames, int n, double fps, double pruneAbove,
                     bool withPath) const
{
    thread_local Scratch scratch;
    std::vector<float> &d = scratch.distances;
    d.resize(size_t(queryLength()) * std::max(1, n));
    distances(features, n, d.data(), size_t(n), scratch);
    return matchDistances(d.data(), size_t(n), frames, n, fps, pruneAbove, withPath, scratch);
}

Match Matcher::matchDistances(const float *d, size_t stride, const int *frames, int n, double fps,
                              double pruneAbove, bool withPath, Scratch &work) const
{
    const int m = queryLength();
    Match result;
    if (withPath)
        result.keyframeOfQuery.assign(m, -1);
    if (m == 0 || n == 0) {
        result.cost = m * m_costs.skipQuery;
        return result;
    }
    const bool prune = m_costs.ordered && pruneAbove < std::numeric_limits<double>::infinity();
    // A motion is left only when its bound is above the K-th cost by more than float rounding
    // (the bounds add and subtract the passing costs in another order than the DP): one that
    // ties the K-th may still rank before it by index.
    const double limit = pruneAbove + 1e-5 * (1 + std::abs(pruneAbove));
    const float skipQuery = float(m_costs.skipQuery);
    if (prune) {
        // First the cheapest bound: each query keyframe at its nearest motion keyframe, or
        // skipped. On a synthetic million keyframes it leaves 85% of the motions.
        float nearest = 0;
        for (int i = 0; i < m; ++i) {
            nearest += std::min(skipQuery, minimum(d + size_t(i) * stride, n));
        }
        if (nearest > limit) {
            result.cost = nearest;
            result.pruned = true;
            return result;
        }
        if (m == 1 && !withPath) {
            result.cost = nearest; // one keyframe has no transitions: the bound is the cost
            return result;
        }
        // Then the cheapest timeless path over the query keyframes so far, ending anywhere, the
        // rest of them skipped or not: a lower bound of the full cost that only grows with
        // each query keyframe, so most motions are left before the full DP, many early.
        work.prefix.resize(size_t(m) * (n + 1));
        work.cost.resize(size_t(n));
        float bound = 0;
        for (int i = 0; i < m; ++i) {
            bound = std::min(bound + skipQuery, timelessRow(i, d + size_t(i) * stride, n,
                                                            work.prefix.data(), work.cost.data()));
            if (bound > limit) {
                result.cost = bound;
                result.pruned = true;
                return result;
            }
        }
    }
    if (!m_costs.ordered) {
        // Order-free: each query keyframe takes its nearest motion keyframe.
        result.keyframeOfQuery.assign(m, -1);
        for (int i = 0; i < m; ++i) {
            const float *row = d + size_t(i) * stride;
            const int j = int(std::min_element(row, row + n) - row);
            result.cost += row[j];
            result.keyframeOfQuery[i] = j;
        }
        const auto [lo, hi] =
            std::minmax_element(result.keyframeOfQuery.begin(), result.keyframeOfQuery.end());
        result.first = *lo;
        result.last = *hi;
        if (!withPath)
            result.keyframeOfQuery.clear();
        return result;
    }

    // best[i][j]: cheapest path whose latest match is query keyframe i on motion keyframe j.
    // Query keyframes before i may be skipped (vertical steps); motion keyframes between two
    // matches are passed over (horizontal steps) at a small cost plus the timing mismatch.
    // The forward pass keeps costs only, in floats, with a branch-free minimum so that the
    // compiler can vectorise the inner loop; the path is recovered afterwards for the few
    // cells on it.
    std::vector<float> &best = work.best;
    best.resize(size_t(m) * n);
    // The motion's side of the timing term, once per motion: log of the time between keyframes
    // j0 and j, stored by j so that the inner loop over j0 reads contiguous memory.
    std::vector<float> &logMotion = work.logMotion;
    logMotion.resize(size_t(n) * n);
    const float logFps = float(std::log(fps));
    for (int j = 0; j < n; ++j)
        for (int j0 = 0; j0 < j; ++j0)
            logMotion[size_t(j) * n + j0] = logFrames(frames[j] - frames[j0]) - logFps;
    const float skipKeyframe = float(m_costs.skipKeyframe), timing = float(m_costs.timing);
    auto step = [&](int i0, int i, int j) {
        return float(i - i0 - 1) * skipQuery + float(j - 1) * skipKeyframe;
    };
    for (int i = 0; i < m; ++i) {
        for (int j = 0; j < n; ++j) {
            float cost = float(i) * skipQuery; // start here, skipping the query keyframes before
            const float *lm = &logMotion[size_t(j) * n];
            for (int i0 = 0; i0 < i; ++i0) {
                const float fixed = step(i0, i, j);
                const float logSketch = float(m_logInterval[size_t(i0) * m + i]);
                const float *b = &best[size_t(i0) * n];
                for (int j0 = 0; j0 < j; ++j0) {
                    const float total = b[j0] + fixed - float(j0) * skipKeyframe +
                                        timing * std::abs(lm[j0] - logSketch);
                    cost = total < cost ? total : cost;
                }
            }
            best[size_t(i) * n + j] = cost + d[size_t(i) * stride + j];
        }
    }
    float bestCost = float(m) * skipQuery; // matching nothing at all
    int endI = -1, endJ = -1;
    for (int i = 0; i < m; ++i)
        for (int j = 0; j < n; ++j) {
            const float c = best[size_t(i) * n + j] + float(m - 1 - i) * skipQuery;
            if (c < bestCost) {
                bestCost = c;
                endI = i;
                endJ = j;
            }
        }
    result.cost = bestCost;
    if (!withPath)
        return result;
    // Walk back: the predecessor of a cell is the one whose cost plus transition gives it.
    for (int i = endI, j = endJ; i >= 0;) {
        result.keyframeOfQuery[i] = j;
        int pi = -1, pj = -1;
        float found = float(i) * skipQuery;
        for (int i0 = 0; i0 < i; ++i0)
            for (int j0 = 0; j0 < j; ++j0) {
                const float total = best[size_t(i0) * n + j0] + step(i0, i, j) -
                                    float(j0) * skipKeyframe +
                                    timing * std::abs(logMotion[size_t(j) * n + j0] -
                                                      float(m_logInterval[size_t(i0) * m + i]));
                if (total < found) {
                    found = total;
                    pi = i0;
                    pj = j0;
                }
            }
        i = pi;
        j = pj;
    }
    for (int j : result.keyframeOfQuery)
        if (j >= 0) {
            result.first = result.first < 0 ? j : std::min(result.first, j);
            result.last = std::max(result.last, j);
        }
    return result;
}

} // namespace ms
