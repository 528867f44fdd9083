#include "sketch/Ink.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace ms {

using Eigen::Vector2d;

namespace ink {

double length(const std::vector<Vector2d> &points)
{
    double total = 0;
    for (size_t i = 1; i < points.size(); ++i)
        total += (points[i] - points[i - 1]).norm();
    return total;
}

std::vector<double> arcLengths(const std::vector<Vector2d> &points)
{
    std::vector<double> arc;
    if (points.empty())
        return arc;
    arc.push_back(0);
    for (size_t i = 1; i < points.size(); ++i)
        arc.push_back(arc.back() + (points[i] - points[i - 1]).norm());
    return arc;
}

double squaredDistanceToSegment(const Vector2d &p, const Vector2d &a, const Vector2d &b)
{
    const Vector2d d = b - a;
    const double t = std::clamp((p - a).dot(d) / std::max(d.squaredNorm(), 1e-12), 0.0, 1.0);
    return (p - (a + t * d)).squaredNorm();
}

std::vector<Vector2d> resampled(const std::vector<Vector2d> &points, double spacing)
{
    if (points.size() < 2 || !(spacing > 0))
        return points;
    // Ink so long (or so far out) that evenly spaced points would not fit in memory is not
    // a drawing; its ends are all that is kept.
    if (!std::isfinite(length(points)) || length(points) / spacing > 1e6)
        return {points.front(), points.back()};
    std::vector<Vector2d> even{points.front()};
    double carried = 0; // ink since the last emitted point
    for (size_t i = 1; i < points.size(); ++i) {
        Vector2d a = points[i - 1];
        const Vector2d b = points[i];
        double step = (b - a).norm();
        while (carried + step >= spacing) {
            const double t = (spacing - carried) / step;
            a = a + t * (b - a);
            even.push_back(a);
            step = (b - a).norm();
            carried = 0;
        }
        carried += step;
    }
    if ((even.back() - points.back()).norm() > 0.25 * spacing)
        even.push_back(points.back());
    // A short moving average takes out the tremor; the ends stay where the pen went down
    // and came up, since those are where joints are.
    std::vector<Vector2d> smooth = even;
    const int radius = 2;
    for (int i = 1; i + 1 < int(even.size()); ++i) {
        const int r = std::min({radius, i, int(even.size()) - 1 - i});
        Vector2d sum = Vector2d::Zero();
        for (int k = -r; k <= r; ++k)
            sum += even[i + k];
        smooth[i] = sum / (2 * r + 1);
    }
    return smooth;
}

std::vector<int> simplified(const std::vector<Vector2d> &points, double tolerance)
{
    const int n = int(points.size());
    if (n <= 2) {
        std::vector<int> all(n);
        std::iota(all.begin(), all.end(), 0);
        return all;
    }
    std::vector<char> keep(n, 0);
    keep[0] = keep[n - 1] = 1;
    std::vector<std::pair<int, int>> stack{{0, n - 1}};
    while (!stack.empty()) {
        const auto [a, b] = stack.back();
        stack.pop_back();
        const Vector2d ab = points[b] - points[a];
        const double abLength = ab.norm();
        double worst = 0;
        int at = -1;
        for (int i = a + 1; i < b; ++i) {
            const Vector2d ap = points[i] - points[a];
            const double d = abLength > 1e-9
                                 ? std::abs(ab.x() * ap.y() - ab.y() * ap.x()) / abLength
                                 : ap.norm();
            if (d > worst) {
                worst = d;
                at = i;
            }
        }
        if (at >= 0 && worst > tolerance) {
            keep[at] = 1;
            stack.push_back({a, at});
            stack.push_back({at, b});
        }
    }
    std::vector<int> kept;
    for (int i = 0; i < n; ++i)
        if (keep[i])
            kept.push_back(i);
    return kept;
}

} // namespace ink

} // namespace ms
