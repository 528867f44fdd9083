#include "sketch/StrokeGraph.h"

#include "sketch/Ink.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace ms {

using Eigen::Vector2d;

namespace {

struct Line
{
    std::vector<Vector2d> points; // simplified
    std::vector<double> arc;      // arc length at each point
    std::vector<Vector2d> drawn;  // before simplifying
    std::vector<double> drawnArc; // where each drawn point falls on the simplified line
    Pen pen = Pen::Body;
    double length() const { return arc.empty() ? 0 : arc.back(); }

    Vector2d at(double s) const
    {
        if (s <= 0)
            return points.front();
        if (s >= length())
            return points.back();
        const size_t i = size_t(std::upper_bound(arc.begin(), arc.end(), s) - arc.begin());
        const double t = (s - arc[i - 1]) / std::max(1e-12, arc[i] - arc[i - 1]);
        return points[i - 1] + t * (points[i] - points[i - 1]);
    }

    // Arc position and distance of the point of the line nearest to q.
    std::pair<double, double> nearest(const Vector2d &q) const
    {
        double bestS = 0, best = (q - points.front()).norm();
        for (size_t i = 1; i < points.size(); ++i) {
            const Vector2d d = points[i] - points[i - 1];
            const double len2 = d.squaredNorm();
            const double t = len2 > 0 ? std::clamp((q - points[i - 1]).dot(d) / len2, 0.0, 1.0) : 0;
            const double dist = (q - (points[i - 1] + t * d)).norm();
            if (dist < best) {
                best = dist;
                bestS = arc[i - 1] + t * (arc[i] - arc[i - 1]);
            }
        }
        return {bestS, best};
    }
};

struct Cut
{
    int line = 0;
    double arc = 0;
    Vector2d position{0, 0};
    bool end = false;      // where the pen went down or came up
    double turn = 0;       // corner angle, 0 for crossings and ends
    bool crossing = false; // two lines cross here
};

class Cuts
{
public:
    int add(const std::vector<Line> &lines, int line, double arc, bool end, double reuseWithin,
            double turn = 0)
    {
        for (int id : m_byLine[line])
            if (std::abs(m_cuts[id].arc - arc) <= reuseWithin) {
                m_cuts[id].turn = std::max(m_cuts[id].turn, turn);
                return id;
            }
        m_cuts.push_back({line, arc, lines[line].at(arc), end, turn});
        m_parent.push_back(int(m_parent.size()));
        m_byLine[line].push_back(int(m_cuts.size()) - 1);
        return int(m_cuts.size()) - 1;
    }
    void join(int a, int b) { m_parent[root(a)] = root(b); }
    void markCrossing(int id) { m_cuts[id].crossing = true; }
    int root(int a)
    {
        while (m_parent[a] != a)
            a = m_parent[a] = m_parent[m_parent[a]];
        return a;
    }
    void resize(size_t lines) { m_byLine.resize(lines); }
    const std::vector<int> &onLine(int line) const { return m_byLine[line]; }
    const Cut &operator[](int id) const { return m_cuts[id]; }
    int size() const { return int(m_cuts.size()); }

private:
    std::vector<Cut> m_cuts;
    std::vector<int> m_parent;
    std::vector<std::vector<int>> m_byLine;
};

bool segmentsCross(const Vector2d &a, const Vector2d &b, const Vector2d &c, const Vector2d &d,
                   double &t, double &u)
{
    const Vector2d r = b - a, s = d - c;
    const double denominator = r.x() * s.y() - r.y() * s.x();
    if (std::abs(denominator) < 1e-12)
        return false;
    const Vector2d ac = c - a;
    t = (ac.x() * s.y() - ac.y() * s.x()) / denominator;
    u = (ac.x() * r.y() - ac.y() * r.x()) / denominator;
    return t >= 0 && t <= 1 && u >= 0 && u <= 1;
}

} // namespace

StrokeGraph::StrokeGraph(const std::vector<std::vector<Vector2d>> &input,
                         const std::vector<Pen> &pens, double scale, const std::vector<int> &loose)
{
    const double join = kJoinDistance * scale;
    std::vector<Line> lines;
    for (size_t k = 0; k < input.size(); ++k) {
        if (input[k].size() < 2)
            continue;
        Line line;
        const std::vector<int> kept = ink::simplified(input[k], kSimplifyDistance * scale);
        for (int i : kept)
            line.points.push_back(input[k][i]);
        line.arc = ink::arcLengths(line.points);
        // Each drawn point at the place along the simplified line it was simplified into.
        line.drawn = input[k];
        line.drawnArc.assign(input[k].size(), 0);
        for (size_t s = 1; s < kept.size(); ++s) {
            double walked = 0, span = 0;
            for (int i = kept[s - 1] + 1; i <= kept[s]; ++i)
                span += (input[k][i] - input[k][i - 1]).norm();
            for (int i = kept[s - 1]; i <= kept[s]; ++i) {
                if (i > kept[s - 1])
                    walked += (input[k][i] - input[k][i - 1]).norm();
                line.drawnArc[size_t(i)] = line.arc[s - 1] + (span > 0 ? walked / span : 0) *
                                                                 (line.arc[s] - line.arc[s - 1]);
            }
        }
        line.pen = k < pens.size() ? pens[k] : Pen::Body;
        if (line.length() > 0)
            lines.push_back(std::move(line));
    }

    Cuts cuts;
    cuts.resize(lines.size());
    std::vector<int> ends, folds;
    // Per line, where it folds with a whole limb on either side: the apex of both legs drawn
    // as one inverted V, two line ends in one place (a folded elbow has a forearm on one side).
    std::vector<std::vector<double>> apexes(lines.size());
    const double limb = kFoldLimb * scale;
    for (int l = 0; l < int(lines.size()); ++l) {
        const Line &line = lines[l];
        ends.push_back(cuts.add(lines, l, 0, true, 0));
        ends.push_back(cuts.add(lines, l, line.length(), true, 0));
        for (size_t i = 1; i + 1 < line.points.size(); ++i) {
            const Vector2d in = (line.points[i] - line.points[i - 1]).normalized();
            const Vector2d out = (line.points[i + 1] - line.points[i]).normalized();
            const double turn = std::acos(std::clamp(in.dot(out), -1.0, 1.0));
            if (turn > kCornerAngle) {
                const int corner = cuts.add(lines, l, line.arc[i], false, 0, turn);
                // A line that folds back on itself (both arms drawn as one line up to the
                // shoulders and out again) has two limb ends at the fold: it meets the ink
                // it touches there as a line end would, if it really touches it.
                if (turn > kFoldAngle) {
                    folds.push_back(corner);
                    if (line.arc[i] > limb && line.arc[i] < line.length() - limb)
                        apexes[size_t(l)].push_back(line.arc[i]);
                }
            }
        }
    }

    // Crossings: both arms drawn as one line over the trunk, a neck line through the arms.
    struct Crossing
    {
        int line, other;
        double arc; // on line
    };
    std::vector<Crossing> crossings;
    for (int l = 0; l < int(lines.size()); ++l)
        for (int m = l; m < int(lines.size()); ++m)
            for (size_t i = 1; i < lines[l].points.size(); ++i)
                for (size_t j = (l == m ? i + 2 : 1); j < lines[m].points.size(); ++j) {
                    double t = 0, u = 0;
                    if (!segmentsCross(lines[l].points[i - 1], lines[l].points[i],
                                       lines[m].points[j - 1], lines[m].points[j], t, u))
                        continue;
                    const double s1 =
                        lines[l].arc[i - 1] + t * (lines[l].arc[i] - lines[l].arc[i - 1]);
                    const double s2 =
                        lines[m].arc[j - 1] + u * (lines[m].arc[j] - lines[m].arc[j - 1]);
                    const int a = cuts.add(lines, l, s1, false, 0.5 * join);
                    const int b = cuts.add(lines, m, s2, false, 0.5 * join);
                    cuts.markCrossing(a);
                    cuts.markCrossing(b);
                    cuts.join(a, b);
                    crossings.push_back({l, m, s1});
                    crossings.push_back({m, l, s2});
                }

    // Ends that stop near other ink: a gap or an overshoot at a joint, or a limb that starts
    // on the trunk. An end joins every line it nearly touches, since three or four lines
    // meet at a neck or a pelvis and the nearest alone may be another loose end.
    ends.insert(ends.end(), folds.begin(), folds.end());
    for (int id : ends) {
        const Cut end = cuts[id];
        for (int m = 0; m < int(lines.size()); ++m) {
            if (m == end.line)
                continue;
            const auto [arc, distance] = lines[m].nearest(end.position);
            // The folds are the only cuts here that are not where the pen went down or up.
            if (distance >= (end.end ? join : kFoldTouch * scale))
                continue;
            // Ends meet ends across a wider gap than an end meets the side of a line: a hand
            // next to the hip is not a limb starting there.
            // An inverted V's apex counts as two line ends.
            const std::vector<double> &apex = apexes[size_t(m)];
            const bool nearEnd = arc < join || arc > lines[m].length() - join ||
                                 std::any_of(apex.begin(), apex.end(),
                                             [&](double at) { return std::abs(at - arc) < join; });
            if (!nearEnd && distance > kTouchDistance * scale)
                continue;
            // An end that has just crossed that line is past it already (an overshoot, or a
            // fist in front of the chest): the crossing is the joint, not a second one here.
            const bool crossedJustBefore =
                std::any_of(crossings.begin(), crossings.end(), [&](const Crossing &c) {
                    return c.line == end.line && c.other == m && std::abs(c.arc - end.arc) < join;
                });
            if (crossedJustBefore)
                continue;
            const int joinIndex = m_endJoins++;
            if (std::find(loose.begin(), loose.end(), joinIndex) != loose.end())
                continue;
            // Snap to a line end or corner that is close, rather than splitting next to it.
            int snap = -1;
            double snapDistance = join;
            for (int other : cuts.onLine(m)) {
                const double d = (cuts[other].position - end.position).norm();
                if (d < snapDistance && std::abs(cuts[other].arc - arc) < join) {
                    snapDistance = d;
                    snap = other;
                }
            }
            if (snap < 0)
                snap = cuts.add(lines, m, arc, false, 0.25 * join);
            cuts.join(id, snap);
        }
    }

    // One node per group of cuts. It sits where the ink itself says the joint is: where
    // lines cross or a stroke bends; else at the cut nearest all the others (their medoid),
    // so that a hand that stops near the hip does not drag the pelvis towards it.
    std::vector<int> nodeOfRoot(size_t(cuts.size()), -1);
    std::vector<int> nodeOfCut(size_t(cuts.size()));
    std::vector<std::vector<int>> members;
    for (int id = 0; id < cuts.size(); ++id) {
        const int r = cuts.root(id);
        if (nodeOfRoot[r] < 0) {
            nodeOfRoot[r] = int(m_nodes.size());
            m_nodes.emplace_back();
            members.emplace_back();
        }
        const int n = nodeOfCut[id] = nodeOfRoot[r];
        members[size_t(n)].push_back(id);
        m_nodes[n].turn = std::max(m_nodes[n].turn, cuts[id].turn);
    }
    for (size_t n = 0; n < m_nodes.size(); ++n) {
        Vector2d exact = Vector2d::Zero();
        int exactCount = 0;
        for (int id : members[n])
            if (cuts[id].crossing || cuts[id].turn > 0) {
                exact += cuts[id].position;
                ++exactCount;
            }
        if (exactCount) {
            m_nodes[n].position = exact / exactCount;
            continue;
        }
        // An end that stops on the side of a line (a hand at the hip, beside the leg) meets
        // it where that line runs: averaged with the hand, the node would kink the leg, and
        // a kinked leg no longer reads as one line through the junction.
        Vector2d side = Vector2d::Zero();
        int sideCount = 0;
        for (int id : members[n])
            if (!cuts[id].end) {
                side += cuts[id].position;
                ++sideCount;
            }
        if (sideCount) {
            m_nodes[n].position = side / sideCount;
            continue;
        }
        double best = std::numeric_limits<double>::infinity();
        Vector2d medoid(0, 0);
        for (int id : members[n]) {
            double sum = 0;
            for (int other : members[n])
                sum += (cuts[id].position - cuts[other].position).norm();
            if (sum < best) {
                best = sum;
                medoid = cuts[id].position;
            }
        }
        // The cuts that agree with the medoid, averaged: the two sides of a gap.
        Vector2d sum = Vector2d::Zero();
        int count = 0;
        for (int id : members[n])
            if ((cuts[id].position - medoid).norm() <= 0.5 * join) {
                sum += cuts[id].position;
                ++count;
            }
        m_nodes[n].position = sum / std::max(1, count);
    }

    for (int l = 0; l < int(lines.size()); ++l) {
        std::vector<int> onLine = cuts.onLine(l);
        std::sort(onLine.begin(), onLine.end(),
                  [&](int a, int b) { return cuts[a].arc < cuts[b].arc; });
        for (size_t k = 1; k < onLine.size(); ++k) {
            const Cut &a = cuts[onLine[k - 1]], &b = cuts[onLine[k]];
            Edge edge;
            edge.from = nodeOfCut[onLine[k - 1]];
            edge.to = nodeOfCut[onLine[k]];
            edge.pen = lines[l].pen;
            edge.inkFrom = a.position;
            edge.inkTo = b.position;
            edge.points.push_back(m_nodes[edge.from].position);
            for (size_t i = 0; i < lines[l].points.size(); ++i)
                if (lines[l].arc[i] > a.arc && lines[l].arc[i] < b.arc)
                    edge.points.push_back(lines[l].points[i]);
            edge.points.push_back(m_nodes[edge.to].position);
            edge.ink.push_back(a.position);
            for (size_t i = 0; i < lines[l].drawn.size(); ++i)
                if (lines[l].drawnArc[i] > a.arc && lines[l].drawnArc[i] < b.arc)
                    edge.ink.push_back(lines[l].drawn[i]);
            edge.ink.push_back(b.position);
            edge.length = ink::length(edge.points);
            // A stub between two cuts of one node is an overshoot past the joint.
            if (edge.from == edge.to && edge.length < 0.25 * scale)
                continue;
            if (edge.length < 1e-9)
                continue;
            m_edges.push_back(std::move(edge));
        }
    }

    // Overshoot stubs: short dead ends off a junction that carries the real lines.
    auto rebuild = [this] {
        for (Node &node : m_nodes)
            node.edges.clear();
        for (int e = 0; e < int(m_edges.size()); ++e) {
            m_nodes[m_edges[e].from].edges.push_back(e);
            if (m_edges[e].to != m_edges[e].from)
                m_nodes[m_edges[e].to].edges.push_back(e);
        }
    };
    rebuild();
    for (bool removed = true; removed;) {
        removed = false;
        for (int e = 0; e < int(m_edges.size()); ++e) {
            const Edge &edge = m_edges[e];
            const int leaf = degree(edge.from) == 1 ? edge.from
                             : degree(edge.to) == 1 ? edge.to
                                                    : -1;
            if (leaf < 0 || edge.length > kOvershootStub * scale || degree(edge.other(leaf)) < 3)
                continue;
            m_edges.erase(m_edges.begin() + e);
            rebuild();
            removed = true;
            break;
        }
    }
}

double StrokeGraph::totalLength() const
{
    double total = 0;
    for (const Edge &edge : m_edges)
        total += edge.length;
    return total;
}

Vector2d StrokeGraph::direction(int e, int node) const
{
    const Edge &edge = m_edges[e];
    const bool forward = edge.from == node;
    const Vector2d start = forward ? edge.points.front() : edge.points.back();
    // Far enough along to be past a joint's untidy start, near enough to be this bone.
    const double reach = 0.5 * edge.length;
    double walked = 0;
    Vector2d previous = start;
    for (size_t k = 1; k < edge.points.size(); ++k) {
        const Vector2d p = forward ? edge.points[k] : edge.points[edge.points.size() - 1 - k];
        walked += (p - previous).norm();
        previous = p;
        if (walked >= reach)
            break;
    }
    const Vector2d d = previous - start;
    return d.norm() > 1e-9 ? Vector2d(d.normalized()) : Vector2d(0, 1);
}

} // namespace ms
