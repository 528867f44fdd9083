#include "search/Matcher.h"

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <limits>

namespace ms {

Matcher::Matcher(const Query &query, const FeatureNormalizer &normalizer, const MatchCosts &costs)
    : m_costs(costs)
{
    for (const QueryKeyframe &k : query.keyframes) {
        m_times.push_back(k.time);
        std::vector<FeatureVector> normalised;
        for (const FeatureVector &h : k.hypotheses)
            normalised.push_back(normalizer.apply(h));
        m_hypotheses.push_back(std::move(normalised));
    }
    for (size_t a = 0; a < m_times.size(); ++a)
        for (size_t b = 0; b < m_times.size(); ++b)
            m_logInterval.push_back(std::log(std::max(1e-3, m_times[b] - m_times[a])));
    // Features that change across the query's keyframes are what the user is drawing: they
    // weigh more. The floor keeps single-keyframe queries (no spread at all) uniform.
    m_weights.assign(kFeatureCount, 1.0f);
    const int m = queryLength();
    if (costs.varianceWeights && m > 1) {
        double total = 0;
        for (int k = 0; k < kFeatureCount; ++k) {
            double mean = 0, square = 0;
            for (int i = 0; i < m; ++i) {
                const double v = m_hypotheses[i].empty() ? 0.0 : m_hypotheses[i].front()[k];
                mean += v / m;
                square += v * v / m;
            }
            m_weights[k] =
                float(costs.weightFloor + std::sqrt(std::max(0.0, square - mean * mean)));
            total += m_weights[k];
        }
        for (float &w : m_weights)
            w = float(w * kFeatureCount / total);
    }
}

double Matcher::distance(int i, const float *row) const
{
    // The search's inner loop. Eigen's fixed-size arrays make it SIMD (21 floats are five
    // 4-wide packets and one more), which plain loops of odd length do not get at -O2.
    using Row = Eigen::Array<float, kFeatureCount, 1>;
    const Eigen::Map<const Row> r(row);
    const Eigen::Map<const Row> w(m_weights.data());
    float best = std::numeric_limits<float>::infinity();
    for (const FeatureVector &h : m_hypotheses[i])
        best = std::min(best, (w * (Eigen::Map<const Row>(h.data()) - r).abs()).sum());
    return double(best) / kFeatureCount;
}

namespace {

// log(frames) for the intervals between keyframes, looked up rather than computed: the
// timing term is evaluated for every pair of keyframes of every motion.
double logFrames(int frames)
{
    static const std::vector<double> table = [] {
        std::vector<double> t(4096);
        t[0] = std::log(0.5); // coincident keyframes count as half a frame apart
        for (size_t k = 1; k < t.size(); ++k)
            t[k] = std::log(double(k));
        return t;
    }();
    return frames < int(table.size()) ? table[std::max(0, frames)] : std::log(double(frames));
}

// Scratch space reused across the motions one thread scores.
struct Workspace
{
    std::vector<double> distance;
    std::vector<float> best, logMotion;
};

} // namespace

double Matcher::lowerBound(const double *d, int n) const
{
    // The same DP without the timing term, which is never negative: prefix minima over the
    // motion keyframes make it O(m^2 n) instead of O(m^2 n^2).
    const int m = queryLength();
    thread_local std::vector<double> best, prefix;
    best.resize(size_t(m) * n);
    prefix.resize(size_t(m) * (n + 1));
    const double skipKeyframe = m_costs.skipKeyframe, inf = std::numeric_limits<double>::infinity();
    double result = m * m_costs.skipQuery;
    for (int i = 0; i < m; ++i) {
        double *p = &prefix[size_t(i) * (n + 1)];
        p[0] = inf; // p[j]: min over j0 < j of best[i][j0] - j0 * skipKeyframe
        for (int j = 0; j < n; ++j) {
            double cost = i * m_costs.skipQuery;
            for (int i0 = 0; i0 < i; ++i0)
                cost = std::min(cost, prefix[size_t(i0) * (n + 1) + j] + (j - 1) * skipKeyframe +
                                          (i - i0 - 1) * m_costs.skipQuery);
            const double b = cost + d[size_t(i) * n + j];
            best[size_t(i) * n + j] = b;
            p[j + 1] = std::min(p[j], b - j * skipKeyframe);
            result = std::min(result, b + (m - 1 - i) * m_costs.skipQuery);
        }
    }
    return result;
}

Match Matcher::match(const float *features, const int *frames, int n, double fps, double pruneAbove,
                     bool withPath) const
{
    const int m = queryLength();
    Match result;
    result.keyframeOfQuery.assign(m, -1);
    if (m == 0 || n == 0) {
        result.cost = m * m_costs.skipQuery;
        return result;
    }
    thread_local Workspace work;
    std::vector<double> &d = work.distance;
    d.resize(size_t(m) * n);
    for (int i = 0; i < m; ++i)
        for (int j = 0; j < n; ++j)
            d[size_t(i) * n + j] = distance(i, features + size_t(j) * kFeatureCount);

    if (m_costs.ordered && pruneAbove < std::numeric_limits<double>::infinity()) {
        const double bound = lowerBound(d.data(), n);
        if (bound >= pruneAbove) {
            result.cost = bound;
            result.pruned = true;
            return result;
        }
    }
    if (!m_costs.ordered) {
        // Order-free: each query keyframe takes its nearest motion keyframe.
        for (int i = 0; i < m; ++i) {
            const double *row = &d[size_t(i) * n];
            const int j = int(std::min_element(row, row + n) - row);
            result.cost += row[j];
            result.keyframeOfQuery[i] = j;
        }
        const auto [lo, hi] =
            std::minmax_element(result.keyframeOfQuery.begin(), result.keyframeOfQuery.end());
        result.first = *lo;
        result.last = *hi;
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
    const double logFps = std::log(fps);
    for (int j = 0; j < n; ++j)
        for (int j0 = 0; j0 < j; ++j0)
            logMotion[size_t(j) * n + j0] = float(logFrames(frames[j] - frames[j0]) - logFps);
    const float skipKeyframe = float(m_costs.skipKeyframe), timing = float(m_costs.timing);
    const float skipQuery = float(m_costs.skipQuery);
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
            best[size_t(i) * n + j] = cost + float(d[size_t(i) * n + j]);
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
