#include "sketch/TrailAgreement.h"

#include "database/MotionDatabase.h"

#include <algorithm>
#include <cmath>

namespace ms {

using Eigen::Vector2d;
using Eigen::Vector3d;

namespace {

// The share of the polyline's length before the point of it nearest to p.
double shareBefore(const std::vector<Vector2d> &line, const Vector2d &p)
{
    double length = 0, best = 1e300, before = 0;
    for (size_t i = 0; i + 1 < line.size(); ++i) {
        const Vector2d a = line[i], d = line[i + 1] - line[i];
        const double segment = d.norm();
        const double t =
            segment > 0 ? std::clamp((p - a).dot(d) / (segment * segment), 0.0, 1.0) : 0.0;
        const double distance = (a + t * d - p).squaredNorm();
        if (distance < best) {
            best = distance;
            before = length + t * segment;
        }
        length += segment;
    }
    return length > 0 ? before / length : 0.0;
}

} // namespace

double TrailAgreement::distance(const std::vector<Vector2d> &a, const std::vector<Vector2d> &b)
{
    if (a.empty() || b.empty())
        return 4;
    // Symmetric dynamic time warping: each point of one shape is matched to one or more of the
    // other's in order, a diagonal step counted twice so that no path is cheaper for being
    // short. A hand's sweep drawn at its own pace, or a back-and-forth of another count, lines
    // up with the path where point-for-point comparison pairs the wrong phases.
    const size_t n = a.size(), m = b.size();
    std::vector<double> previous(m + 1, 1e300), current(m + 1, 1e300);
    previous[0] = 0;
    for (size_t i = 1; i <= n; ++i) {
        current[0] = 1e300;
        for (size_t j = 1; j <= m; ++j) {
            const double d = (a[i - 1] - b[j - 1]).squaredNorm();
            current[j] = std::min({previous[j] + d, current[j - 1] + d, previous[j - 1] + 2 * d});
        }
        std::swap(previous, current);
    }
    return previous[m] / double(n + m);
}

std::vector<Vector2d> TrailAgreement::shape(const std::vector<Vector2d> &line, double leastSpread)
{
    if (line.size() < 2)
        return {};
    std::vector<double> along{0};
    for (size_t i = 1; i < line.size(); ++i)
        along.push_back(along.back() + (line[i] - line[i - 1]).norm());
    std::vector<Vector2d> out;
    size_t segment = 0;
    for (int k = 0; k < kPoints; ++k) {
        const double s = along.back() * k / (kPoints - 1);
        while (segment + 2 < line.size() && along[segment + 1] < s)
            ++segment;
        const double span = along[segment + 1] - along[segment];
        const double t = span > 0 ? std::clamp((s - along[segment]) / span, 0.0, 1.0) : 0.0;
        out.push_back((1 - t) * line[segment] + t * line[segment + 1]);
    }
    Vector2d centre = Vector2d::Zero();
    for (const Vector2d &p : out)
        centre += p;
    centre /= double(out.size());
    double spread = 0;
    for (Vector2d &p : out) {
        p -= centre;
        spread += p.squaredNorm();
    }
    spread = std::max(std::sqrt(spread / double(out.size())), leastSpread);
    for (Vector2d &p : out)
        p /= spread;
    return out;
}

TrailAgreement::TrailAgreement(const std::vector<std::vector<Trail>> &trails,
                               const std::vector<RecognizedFigure> &figures)
{
    for (size_t k = 0; k < trails.size() && k < figures.size(); ++k) {
        const RecognizedFigure &figure = figures[k];
        for (const Trail &trail : trails[k]) {
            if (trailJointIndex(trail.joint) < 0 || trail.points.size() < 2)
                continue;
            std::vector<Vector2d> upward;
            for (const Vector2d &p : trail.points)
                upward.emplace_back(p.x(), -p.y());
            DrawnTrail drawn;
            drawn.keyframe = int(k);
            drawn.joint = trail.joint;
            // Which drawn limb of a pair is "left" is the reading's guess and may change as the
            // figure is drawn on; the trail leaves the one its start is nearer, as the canvas
            // attached it.
            const StickJoint other = mirrored(trail.joint);
            const auto from = [&](StickJoint j) {
                return figure.missing[size_t(toIndex(j))]
                           ? 1e300
                           : (figure.joints[size_t(toIndex(j))] - trail.points.front()).norm();
            };
            if (other != trail.joint && from(other) < from(trail.joint))
                drawn.joint = other;
            drawn.shape = shape(upward, kLeastSpread * std::max(1.0, figure.figureHeight));
            // A joint the figure does not draw (a partial figure's) has no place on its trail:
            // the trail is taken as where it goes.
            const size_t joint = size_t(toIndex(drawn.joint));
            drawn.before =
                figure.missing[joint] ? 0.0 : shareBefore(trail.points, figure.joints[joint]);
            m_trails.push_back(std::move(drawn));
        }
    }
}

std::vector<StickJoint> TrailAgreement::joints() const
{
    std::vector<StickJoint> out;
    for (const DrawnTrail &trail : m_trails)
        out.push_back(trail.joint);
    return out;
}

double TrailAgreement::cost(const MotionDatabase &database, const SearchResult &result,
                            const std::vector<ViewAgreement::Seen> &seen) const
{
    if (m_trails.empty())
        return 0;
    double total = 0;
    for (const DrawnTrail &trail : m_trails) {
        const auto it = std::find_if(seen.begin(), seen.end(), [&](const ViewAgreement::Seen &s) {
            return s.keyframe == trail.keyframe;
        });
        total += it == seen.end() ? kUnmatched : costOf(database, result, trail, *it);
    }
    return total / double(m_trails.size());
}

double TrailAgreement::costOf(const MotionDatabase &database, const SearchResult &result,
                              const DrawnTrail &trail, const ViewAgreement::Seen &seen) const
{
    const JointPaths &paths = database.jointPaths(result.motion);
    const int joint = trailJointIndex(readingOf(trail.joint, seen.swapArms, seen.swapLegs));
    if (paths.empty() || joint < 0 || seen.referenceRow < 0)
        return kUnmatched;
    // The scene as the matched poses stand in it: the world turned by the heading of the
    // keyframe whose body frame ViewAgreement judged in (MotionDatabase::keyframePose).
    const double heading = database.keyframeHeading(seen.referenceRow);
    const double fps = database.motion(result.motion).fps;
    const double now = seen.frame / fps;
    // How long the trail lasts is not drawn: each of kSpans, and up to where the result
    // matched the next keyframe (a trail drawn on a keyframe often leads to the next one).
    std::vector<double> spans(std::begin(kSpans), std::end(kSpans));
    for (const auto &[keyframe, frame] : result.matches)
        if (keyframe == trail.keyframe + 1 && frame > seen.frame)
            spans.push_back(std::min(kLongestSpan, (frame - seen.frame) / fps));
    double best = 4;
    for (const double span : spans) {
        std::vector<Vector2d> line;
        const double from = now - span * trail.before;
        for (const Vector3d &scene : paths.seenFrom(from, from + span, joint, 2 * kPoints, heading))
            line.emplace_back(seen.view.right.dot(scene), seen.view.up.dot(scene));
        const std::vector<Vector2d> path = shape(line, kLeastSpread);
        best = std::min(best, distance(path, trail.shape));
    }
    return best;
}

} // namespace ms
