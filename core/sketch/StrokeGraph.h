#pragma once

#include "sketch/Sketch.h"

#include <Eigen/Core>

#include <vector>

namespace ms {

// Pen strokes turned into a graph of lines and the places where they meet: line ends,
// corners (elbows and knees drawn bent), crossings (both arms as one line across the trunk)
// and ends that stop at or near another line (gaps, overshoots, a limb in two strokes). The
// recogniser then fits the stick figure to this graph, so stroke order, stroke direction
// and how the limbs were split over strokes no longer matter.
class StrokeGraph
{
public:
    struct Node
    {
        Eigen::Vector2d position{0, 0};
        std::vector<int> edges;
        double turn = 0; // radians the ink turns here when it passes through (a corner)
    };
    struct Edge
    {
        int from = -1, to = -1;
        std::vector<Eigen::Vector2d> points; // from -> to, ends moved onto the nodes
        // The drawn points from inkFrom to inkTo, not simplified: a slight bend that
        // simplifying takes out still shows in them.
        std::vector<Eigen::Vector2d> ink;
        // Where this edge's own ink stops at each end: a hand that stops near the hip sits
        // here, not at the junction its stroke was joined to.
        Eigen::Vector2d inkFrom{0, 0}, inkTo{0, 0};
        Eigen::Vector2d inkAt(int node) const { return node == from ? inkFrom : inkTo; }
        double length = 0;
        Pen pen = Pen::Body;
        int other(int node) const { return node == from ? to : from; }
    };

    // lines: the smoothed strokes to connect (heads and ticks already taken out);
    // scale: the figure's size in pixels, which sets every tolerance.
    // loose: which of the joins of a line end to nearby ink (numbered as endJoinCount counts
    // them) to leave out. A hand that stops on a thigh is joined to it like a gap at a joint;
    // the recogniser reads the drawing with and without such joins and keeps the better figure.
    StrokeGraph(const std::vector<std::vector<Eigen::Vector2d>> &lines,
                const std::vector<Pen> &pens, double scale, const std::vector<int> &loose = {});

    const std::vector<Node> &nodes() const { return m_nodes; }
    const std::vector<Edge> &edges() const { return m_edges; }
    int degree(int node) const { return int(m_nodes[node].edges.size()); }
    // How many joins of a line end to other ink the graph made (or would have made).
    int endJoinCount() const { return m_endJoins; }
    double totalLength() const;
    // Direction of an edge leaving node (unit), measured over its first stretch of ink.
    Eigen::Vector2d direction(int edge, int node) const;

    // Tolerances in fractions of the figure size.
    static constexpr double kJoinDistance = 0.06;      // gap a drawer leaves at a joint
    static constexpr double kOvershootStub = 0.035;    // a shorter dead end past a joint is a slip
    static constexpr double kTouchDistance = 0.045;    // a line ending on the side of another
    static constexpr double kSimplifyDistance = 0.022; // wobble below this is not a corner
    static constexpr double kCornerAngle = 0.35;       // radians; a straighter bend is a wobble
    static constexpr double kFoldAngle = 2.0;          // radians; a sharper one folds the line back
    static constexpr double kFoldTouch = 0.02;         // a fold this near a line touches it
    // A fold with this much line on either side (of the figure size) is the apex of two limbs
    // drawn as one stroke (legs as an inverted V), not a folded elbow.
    static constexpr double kFoldLimb = 0.25;

private:
    std::vector<Node> m_nodes;
    std::vector<Edge> m_edges;
    int m_endJoins = 0;
};

} // namespace ms
