#include "search/Matcher.h"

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
    double best = std::numeric_limits<double>::infinity();
    for (const FeatureVector &h : m_hypotheses[i]) {
        double d = 0;
        for (int k = 0; k < kFeatureCount; ++k)
            d += m_weights[k] * std::abs(h[k] - row[k]);
        best = std::min(best, d);
    }
    return best / kFeatureCount;
}

Match Matcher::match(const float *features, const int *frames, int n, double fps) const
{
    const int m = queryLength();
    Match result;
    result.keyframeOfQuery.assign(m, -1);
    if (m == 0 || n == 0) {
        result.cost = m * m_costs.skipQuery;
        return result;
    }
    std::vector<double> d(size_t(m) * n);
    for (int i = 0; i < m; ++i)
        for (int j = 0; j < n; ++j)
            d[size_t(i) * n + j] = distance(i, features + size_t(j) * kFeatureCount);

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
    constexpr double inf = std::numeric_limits<double>::infinity();
    std::vector<double> best(size_t(m) * n, inf);
    std::vector<int> from(size_t(m) * n, -1); // previous (i * n + j), or -1 for a start
    auto transition = [&](int i0, int j0, int i1, int j1) {
        const double sketch = std::max(1e-3, m_times[i1] - m_times[i0]);
        const double motion = std::max(0.5, double(frames[j1] - frames[j0])) / fps;
        return (i1 - i0 - 1) * m_costs.skipQuery + (j1 - j0 - 1) * m_costs.skipKeyframe +
               m_costs.timing * std::abs(std::log(motion / sketch));
    };
    for (int i = 0; i < m; ++i) {
        for (int j = 0; j < n; ++j) {
            double cost = i * m_costs.skipQuery; // start here, skipping the query keyframes before
            int previous = -1;
            for (int i0 = 0; i0 < i; ++i0)
                for (int j0 = 0; j0 < j; ++j0) {
                    const double c = best[size_t(i0) * n + j0];
                    if (c == inf)
                        continue;
                    const double total = c + transition(i0, j0, i, j);
                    if (total < cost) {
                        cost = total;
                        previous = i0 * n + j0;
                    }
                }
            best[size_t(i) * n + j] = cost + d[size_t(i) * n + j];
            from[size_t(i) * n + j] = previous;
        }
    }
    double bestCost = m * m_costs.skipQuery; // matching nothing at all
    int end = -1;
    for (int i = 0; i < m; ++i)
        for (int j = 0; j < n; ++j) {
            const double c = best[size_t(i) * n + j] + (m - 1 - i) * m_costs.skipQuery;
            if (c < bestCost) {
                bestCost = c;
                end = i * n + j;
            }
        }
    result.cost = bestCost;
    for (int cell = end; cell >= 0; cell = from[cell])
        result.keyframeOfQuery[cell / n] = cell % n;
    for (int j : result.keyframeOfQuery)
        if (j >= 0) {
            result.first = result.first < 0 ? j : std::min(result.first, j);
            result.last = std::max(result.last, j);
        }
    return result;
}

} // namespace ms
