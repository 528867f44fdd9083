#include "compose/RouteBend.h"

#include "compose/MotionAlign.h"
#include "motion/Units.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace ms {

using Eigen::Vector2d;
using Eigen::Vector3d;

namespace {

// A polyline by arc length, going on straight past both ends.
class Polyline
{
public:
    explicit Polyline(const std::vector<Vector2d> &points)
    {
        for (const Vector2d &p : points)
            if (p.allFinite() && (m_points.empty() || (p - m_points.back()).norm() > 1e-9))
                m_points.push_back(p);
        m_lengths.push_back(0);
        for (size_t i = 1; i < m_points.size(); ++i)
            m_lengths.push_back(m_lengths.back() + (m_points[i] - m_points[i - 1]).norm());
    }
    bool usable() const { return m_points.size() >= 2; }
    double length() const { return m_lengths.back(); }

    Vector2d at(double s) const
    {
        if (s <= 0)
            return m_points[0] + s * direction(0);
        if (s >= length())
            return m_points.back() + (s - length()) * direction(m_points.size() - 2);
        const size_t i = segmentAt(s);
        return m_points[i] + (s - m_lengths[i]) * direction(i);
    }
    // The route as walked: its points averaged over `radius` either side, so that a corner is
    // a curve, and the way it goes there (the chord across the same stretch).
    Vector2d rounded(double s, double radius) const
    {
        constexpr int kSamples = 9;
        Vector2d sum = Vector2d::Zero();
        for (int k = 0; k < kSamples; ++k)
            sum += at(s + radius * (2.0 * k / (kSamples - 1) - 1));
        return sum / kSamples;
    }
    Vector2d way(double s, double radius) const
    {
        const Vector2d chord = at(s + radius) - at(s - radius);
        return chord.norm() > 1e-12 ? Vector2d(chord.normalized()) : direction(segmentAt(s));
    }
    // The closest point of the route within [first, last] metres along it: how far it is, how
    // far along the route, and whether the point lies past the route's end.
    struct Closest
    {
        double distance = 1e300, along = 0;
        bool past = false;
    };
    Closest closest(const Vector2d &p, double first = -1e300, double last = 1e300) const
    {
        first = std::min(first, length());
        Closest best;
        for (size_t i = 0; i + 1 < m_points.size(); ++i) {
            const double lo = std::max(m_lengths[i], first), hi = std::min(m_lengths[i + 1], last);
            if (lo > hi)
                continue;
            const Vector2d d = m_points[i + 1] - m_points[i];
            const double t = (p - m_points[i]).dot(d) / d.squaredNorm();
            const double along = std::clamp(m_lengths[i] + t * d.norm(), lo, hi);
            const double dist = (p - at(along)).norm();
            // (Of points as close, the first along the route.)
            if (dist < best.distance - 1e-9) {
                best.distance = dist;
                best.along = along;
                best.past = i + 2 == m_points.size() && t > 1 && hi >= length();
            }
        }
        return best;
    }
    // The same for each of a path's points in turn, each looked for near where the one before
    // was found: a route that passes a place twice (a square walked round and on) is placed
    // where it is walked then.
    std::vector<Closest> followed(const std::vector<Vector2d> &path, double back,
                                  double ahead) const
    {
        std::vector<Closest> out;
        for (const Vector2d &p : path)
            out.push_back(out.empty()
                              ? closest(p)
                              : closest(p, out.back().along - back, out.back().along + ahead));
        return out;
    }

private:
    Vector2d direction(size_t segment) const
    {
        return (m_points[segment + 1] - m_points[segment]).normalized();
    }
    size_t segmentAt(double s) const
    {
        const auto it = std::upper_bound(m_lengths.begin(), m_lengths.end(), s);
        return std::min(size_t(std::max<ptrdiff_t>(0, it - m_lengths.begin() - 1)),
                        m_points.size() - 2);
    }

    std::vector<Vector2d> m_points;
    std::vector<double> m_lengths;
};

// Heading about +Y (0 facing +Z, positive turning +Z towards +X) of a floor direction (x, z).
double headingOf(const Vector2d &way)
{
    return std::atan2(way.x(), way.y());
}

double wrapped(double angle)
{
    return std::remainder(angle, 2 * std::numbers::pi);
}

} // namespace

Motion RouteBend::bent(const Motion &clip, const FloorRoute &route)
{
    return bent(clip, route, {});
}

Motion RouteBend::bent(const Motion &clip, const FloorRoute &route, std::vector<Pin> pins)
{
    const int frames = clip.frameCount();
    const double meters = lengthUnitOf(clip).meters;
    std::vector<Vector2d> inUnits;
    for (const Vector2d &p : route)
        inUnits.push_back(p / meters);
    const Polyline line(inUnits);
    if (frames == 0 || !line.usable())
        return clip;

    // The clip's path over the floor, the steps' sway smoothed out, and how far along it each
    // frame is.
    const PlacementReader reader(clip);
    const std::vector<Vector2d> path = floorPath(clip);
    std::vector<double> along(static_cast<size_t>(frames), 0.0);
    for (int f = 1; f < frames; ++f)
        along[size_t(f)] = along[size_t(f - 1)] + (path[size_t(f)] - path[size_t(f - 1)]).norm();
    const double walked = along.back();
    // Pinned frames: how far along the route each frame goes, through the pins (in frame
    // order, each on a frame of the clip and no farther back along the route than the one
    // before), at the clip's own pace before the first and after the last.
    std::erase_if(pins, [&](const Pin &p) { return p.frame < 0 || p.frame >= frames; });
    std::stable_sort(pins.begin(), pins.end(),
                     [](const Pin &a, const Pin &b) { return a.frame < b.frame; });
    std::vector<std::pair<int, double>> through; // frame, route length in units
    for (const Pin &p : pins)
        if (through.empty() ||
            (p.frame > through.back().first && p.at / meters >= through.back().second))
            through.push_back({p.frame, p.at / meters});
    if (!through.empty()) {
        std::vector<double> onRoute(along.size());
        for (int f = 0; f < frames; ++f) {
            const double s = along[size_t(f)];
            size_t i = 0;
            while (i + 1 < through.size() && through[i + 1].first <= f)
                ++i;
            const auto [f0, r0] = through[i];
            if (f <= f0 || i + 1 == through.size()) {
                onRoute[size_t(f)] = r0 + s - along[size_t(f0)];
            } else {
                const auto [f1, r1] = through[i + 1];
                const double span = along[size_t(f1)] - along[size_t(f0)];
                const double t =
                    span > 1e-9 ? (s - along[size_t(f0)]) / span : double(f - f0) / (f1 - f0);
                onRoute[size_t(f)] = r0 + t * (r1 - r0);
            }
        }
        along = std::move(onRoute);
    }

    // Which way the clip travels at each frame; where it stands still, the way it last went
    // (or, never moving, the way the body first faces).
    const double still = 1e-4 * std::max(1.0, walked);
    std::vector<double> travelling(static_cast<size_t>(frames), reader.at(clip, 0).heading);
    bool known = false;
    for (int f = 0; f < frames; ++f) {
        const Vector2d step =
            path[size_t(std::min(frames - 1, f + 1))] - path[size_t(std::max(0, f - 1))];
        if (step.norm() > still) {
            travelling[size_t(f)] = headingOf(step);
            if (!known)
                std::fill(travelling.begin(), travelling.begin() + f, travelling[size_t(f)]);
            known = true;
        } else if (f > 0) {
            travelling[size_t(f)] = travelling[size_t(f - 1)];
        }
    }

    // Each frame turned and slid so that its place on the path lands on the route, facing
    // along it; the turn unwrapped from frame to frame so that it never jumps a whole turn.
    const double corner = kCornerMetres / meters;
    Motion out = clip;
    double turn = 0;
    for (int f = 0; f < frames; ++f) {
        const double s = along[size_t(f)];
        const double wanted = wrapped(headingOf(line.way(s, corner)) - travelling[size_t(f)]);
        turn = f == 0 ? wanted : turn + wrapped(wanted - turn);
        const Eigen::Quaterniond about(Eigen::AngleAxisd(turn, Vector3d::UnitY()));
        const Vector2d to = line.rounded(s, corner);
        const Vector3d from(path[size_t(f)].x(), 0, path[size_t(f)].y());
        for (int j = 0; j < out.jointCount(); ++j) {
            if (out.skeleton().joint(j).parent >= 0)
                continue;
            out.rotation(f, j) = (about * out.rotation(f, j)).normalized();
            out.translation(f, j) =
                Vector3d(to.x(), 0, to.y()) + about * (out.translation(f, j) - from);
        }
    }

    return out;
}

std::vector<Vector2d> RouteBend::floorPath(const Motion &clip)
{
    const int frames = clip.frameCount();
    const PlacementReader reader(clip);
    std::vector<Vector2d> placed(static_cast<size_t>(frames));
    for (int f = 0; f < frames; ++f) {
        const Vector3d p = reader.at(clip, f).position;
        placed[size_t(f)] = {p.x(), p.z()};
    }
    const double sigma = std::max(1.0, kPathSmoothingSeconds * clip.fps());
    const int reach = int(std::ceil(3 * sigma));
    // (Beyond the clip's ends the path is its reflection through the end: a walk's path stays
    // on the walk's line there instead of being pulled back towards its middle.)
    auto placedAt = [&](int g) -> Vector2d {
        const int last = frames - 1;
        if (g < 0)
            return 2 * placed[0] - placed[size_t(std::min(last, -g))];
        if (g > last)
            return 2 * placed[size_t(last)] - placed[size_t(std::max(0, 2 * last - g))];
        return placed[size_t(g)];
    };
    std::vector<Vector2d> path(static_cast<size_t>(frames));
    for (int f = 0; f < frames; ++f) {
        Vector2d sum = Vector2d::Zero();
        double total = 0;
        for (int g = f - reach; g <= f + reach; ++g) {
            const double w = std::exp(-0.5 * (g - f) * (g - f) / (sigma * sigma));
            sum += w * placedAt(g);
            total += w;
        }
        path[size_t(f)] = sum / total;
    }
    return path;
}

std::vector<Vector2d> RouteBend::pelvisPath(const Motion &motion)
{
    const double meters = lengthUnitOf(motion).meters;
    const PlacementReader reader(motion);
    std::vector<Vector2d> path;
    for (int f = 0; f < motion.frameCount(); ++f) {
        const Vector3d p = reader.at(motion, f).position * meters;
        path.emplace_back(p.x(), p.z());
    }
    return path;
}

std::vector<double> RouteBend::travelled(const Motion &clip)
{
    const std::vector<Vector2d> path = floorPath(clip);
    const double meters = lengthUnitOf(clip).meters;
    std::vector<double> along(path.size(), 0.0);
    for (size_t f = 1; f < path.size(); ++f)
        along[f] = along[f - 1] + (path[f] - path[f - 1]).norm() * meters;
    return along;
}

RouteBend::Deviation RouteBend::deviation(const Motion &motion, const FloorRoute &route)
{
    const Polyline line(route);
    Deviation d;
    if (!line.usable() || motion.frameCount() == 0)
        return d;
    const std::vector<Vector2d> path = pelvisPath(motion);
    // (Frame by frame the pelvis goes a few centimetres: looked for within a metre back and
    // two ahead, it is not taken for a later pass of the route over the same place.)
    double squares = 0;
    for (const Polyline::Closest &at : line.followed(path, 1, 2)) {
        d.reached = std::max(d.reached, at.along);
        if (at.past)
            continue;
        squares += at.distance * at.distance;
        d.most = std::max(d.most, at.distance);
        ++d.frames;
    }
    d.rms = d.frames > 0 ? std::sqrt(squares / d.frames) : 0;
    return d;
}

double RouteBend::lengthOf(const FloorRoute &route)
{
    const Polyline line(route);
    return line.usable() ? line.length() : 0;
}

Vector2d RouteBend::pointAt(const FloorRoute &route, double at)
{
    const Polyline line(route);
    if (!line.usable())
        return route.empty() ? Vector2d::Zero() : route.front();
    return line.at(at);
}

double RouteBend::closestAlong(const FloorRoute &route, const Vector2d &point)
{
    const Polyline line(route);
    return line.usable() ? line.closest(point).along : 0;
}

FloorRoute RouteBend::fromNumbers(const QList<double> &xz)
{
    FloorRoute route;
    for (qsizetype i = 0; i + 1 < xz.size(); i += 2)
        route.emplace_back(xz[i], xz[i + 1]);
    return route;
}

QList<double> RouteBend::toNumbers(const FloorRoute &route)
{
    QList<double> xz;
    for (const Eigen::Vector2d &p : route)
        xz << p.x() << p.y();
    return xz;
}

double RouteBend::distanceFromPin(const Motion &motion, int frame, const FloorRoute &route,
                                  double at)
{
    const Polyline line(route);
    if (!line.usable() || frame < 0 || frame >= motion.frameCount())
        return 0;
    const Vector3d p =
        PlacementReader(motion).at(motion, frame).position * lengthUnitOf(motion).meters;
    return (Vector2d(p.x(), p.z()) - line.at(at)).norm();
}

} // namespace ms
