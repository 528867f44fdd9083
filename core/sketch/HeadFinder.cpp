#include "sketch/HeadFinder.h"

#include "sketch/Ink.h"
#include "sketch/StrokeGraph.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace ms {

using Eigen::Vector2d;

namespace {

// A least-squares circle through the points (Kasa's fit): the centre of a loop drawn
// open or closed, where the bounding box of a partial loop would be off.
std::optional<DrawnHead> fitCircle(const std::vector<Vector2d> &points)
{
    Eigen::MatrixXd a(points.size(), 3);
    Eigen::VectorXd b(points.size());
    for (size_t i = 0; i < points.size(); ++i) {
        a(Eigen::Index(i), 0) = points[i].x();
        a(Eigen::Index(i), 1) = points[i].y();
        a(Eigen::Index(i), 2) = 1;
        b(Eigen::Index(i)) = points[i].squaredNorm();
    }
    const Eigen::Vector3d x = a.colPivHouseholderQr().solve(b);
    const Vector2d center(0.5 * x(0), 0.5 * x(1));
    const double r2 = x(2) + center.squaredNorm();
    if (!std::isfinite(r2) || r2 <= 0)
        return std::nullopt;
    return DrawnHead{center, std::sqrt(r2)};
}

} // namespace

HeadFinder::HeadFinder(const std::vector<std::vector<Vector2d>> &lines, double scale)
    : m_lines(lines), m_scale(scale)
{
    for (const std::vector<Vector2d> &line : lines)
        m_lengths.push_back(ink::length(line));
}

std::vector<HeadChoice> HeadFinder::candidates(size_t count) const
{
    std::vector<HeadChoice> heads;
    for (int k = 0; k < int(m_lines.size()); ++k) {
        DrawnHead h;
        if (const double like = likeness(m_lines[size_t(k)], m_scale, h); like > 0)
            heads.push_back({k, h, like});
    }
    std::sort(heads.begin(), heads.end(),
              [](const HeadChoice &x, const HeadChoice &y) { return x.likeness > y.likeness; });
    if (heads.size() > count)
        heads.resize(count);
    return heads;
}

bool HeadFinder::onlyAHead() const
{
    DrawnHead lone;
    return m_lines.size() == 1 && likeness(m_lines[0], 4 * m_scale, lone) > 0;
}

int HeadFinder::noseTick(const HeadChoice &choice, int &facing) const
{
    facing = 0;
    if (!choice.head)
        return -1;
    const DrawnHead &head = *choice.head;
    for (int k = 0; k < int(m_lines.size()); ++k) {
        const std::vector<Vector2d> &t = m_lines[size_t(k)];
        const double length = m_lengths[size_t(k)];
        if (k == choice.ink || length > 0.15 * m_scale || length > 1.5 * head.radius)
            continue;
        const Vector2d a = t.front(), b = t.back();
        if ((b - a).norm() < 0.8 * length)
            continue;
        const double ra = (a - head.center).norm(), rb = (b - head.center).norm();
        const Vector2d inner = ra < rb ? a : b, outer = ra < rb ? b : a;
        const double rIn = std::min(ra, rb), rOut = std::max(ra, rb);
        if (rIn > 1.35 * head.radius || rIn < 0.5 * head.radius || rOut < 1.15 * head.radius)
            continue;
        const Vector2d out = (outer - inner).normalized();
        if (std::abs(out.x()) < 0.5)
            continue;
        // A nose touches only the head: a short piece of a line that goes on (a neck or
        // an arm drawn in two strokes) has other ink at one of its ends.
        const double reach = StrokeGraph::kJoinDistance * m_scale;
        bool touches = false;
        for (int other = 0; other < int(m_lines.size()) && !touches; ++other) {
            if (other == k || other == choice.ink)
                continue;
            for (const Vector2d &p : m_lines[size_t(other)])
                if ((p - a).norm() < reach || (p - b).norm() < reach) {
                    touches = true;
                    break;
                }
        }
        if (touches)
            continue;
        facing = out.x() > 0 ? 1 : -1;
        return k;
    }
    return -1;
}

// Closed or nearly closed loops (winding close to a full turn) and scribbles (much more ink
// than the area it covers) that are small against the whole figure.
double HeadFinder::likeness(const std::vector<Vector2d> &points, double scale, DrawnHead &head)
{
    const double length = ink::length(points);
    Eigen::AlignedBox2d box;
    for (const Vector2d &p : points)
        box.extend(p);
    const double extent = box.diagonal().norm();
    if (points.size() < 5 || extent > 0.45 * scale || extent < 0.03 * scale)
        return 0;
    const std::vector<Vector2d> coarse = ink::resampled(points, 0.02 * scale);
    double winding = 0;
    for (size_t i = 2; i < coarse.size(); ++i) {
        const Vector2d a = coarse[i - 1] - coarse[i - 2], b = coarse[i] - coarse[i - 1];
        winding += std::atan2(a.x() * b.y() - a.y() * b.x(), a.dot(b));
    }
    const double loop = std::abs(winding) / (2 * std::numbers::pi); // 1 for a closed circle
    const double density = length / extent; // 2.2 for a circle, 1 for a line
    // An open loop of 280 degrees measures under 0.7 on the coarse points (its ends fall
    // between them), and it is still a head; a limb curled back on itself turns half as much.
    if (loop > 0.6) {
        if (std::optional<DrawnHead> circle = fitCircle(coarse);
            circle && circle->radius < 0.4 * scale &&
            (circle->center - box.center()).norm() < 0.5 * extent) {
            head = *circle;
            return std::min(loop, 1.2);
        }
    }
    if (density > 2.6) {
        head = {box.center(), 0.5 * std::max(box.sizes().x(), box.sizes().y())};
        return std::min(density / 3.0, 1.2);
    }
    return 0;
}

} // namespace ms
