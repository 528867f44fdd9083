#include "sketch/JointPlacement.h"

#include "sketch/Ink.h"

#include <QCoreApplication>

#include <algorithm>
#include <cmath>
#include <limits>

namespace ms {

using Eigen::Vector2d;
using Branch = FigureFit::Branch;

namespace {

// Tr::tr, not a free tr(): lupdate files a call under the class it sits in unless the
// context comes from Q_DECLARE_TR_FUNCTIONS, and then its translation would never be found.
struct Tr
{
    Q_DECLARE_TR_FUNCTIONS(SketchRecognizer)
};

void set(RecognizedFigure &figure, StickJoint joint, const Vector2d &p)
{
    figure.joints[toIndex(joint)] = p;
}

Vector2d alongInk(const std::vector<Vector2d> &points, double fraction)
{
    const double target = fraction * ink::length(points);
    double walked = 0;
    for (size_t i = 1; i < points.size(); ++i) {
        const double step = (points[i] - points[i - 1]).norm();
        if (walked + step >= target && step > 0)
            return points[i - 1] + (target - walked) / step * (points[i] - points[i - 1]);
        walked += step;
    }
    return points.back();
}

} // namespace

const JointPlacement::Pair JointPlacement::kArms{
    {StickJoint::LeftElbow, StickJoint::RightElbow},
    {StickJoint::LeftWrist, StickJoint::RightWrist},
    {QT_TRANSLATE_NOOP("SketchRecognizer", "left elbow (straight arm): placed by proportion"),
     QT_TRANSLATE_NOOP("SketchRecognizer", "right elbow (straight arm): placed by proportion")}};
const JointPlacement::Pair JointPlacement::kLegs{
    {StickJoint::LeftKnee, StickJoint::RightKnee},
    {StickJoint::LeftAnkle, StickJoint::RightAnkle},
    {QT_TRANSLATE_NOOP("SketchRecognizer", "left knee (straight leg): placed by proportion"),
     QT_TRANSLATE_NOOP("SketchRecognizer", "right knee (straight leg): placed by proportion")}};

JointPlacement::JointPlacement(const StrokeGraph &graph, double scale,
                               const RecognitionWeights &weights)
    : m_graph(graph), m_scale(scale), m_weights(weights)
{
}

RecognizedFigure JointPlacement::place(const FigureFit::Candidate &reading,
                                       const std::optional<DrawnHead> &head) const
{
    RecognizedFigure figure;
    figure.headDrawn = head.has_value();
    const Vector2d neck = m_graph.nodes()[reading.neckNode].position;
    const Vector2d pelvis = m_graph.nodes()[reading.pelvisNode].position;
    for (StickJoint j : {StickJoint::Neck, StickJoint::LeftShoulder, StickJoint::RightShoulder})
        set(figure, j, neck);
    for (StickJoint j : {StickJoint::Pelvis, StickJoint::LeftHip, StickJoint::RightHip})
        set(figure, j, pelvis);
    placeHead(figure, reading, head);
    placeArms(figure, reading);
    if (reading.legs.size() == 2)
        placePair(figure, reading.legs, kLegs, m_weights.kneeAlongLeg, figure.legSidesKnown);
    else
        placeMissingLegs(figure, reading);
    figure.figureHeight = sketchFigureHeight(figure.joints);
    figure.confidence = std::exp(-reading.cost);
    figure.unexplainedInk = reading.unexplained;
    return figure;
}

void JointPlacement::placeHead(RecognizedFigure &figure, const FigureFit::Candidate &reading,
                               const std::optional<DrawnHead> &head) const
{
    const Vector2d neck = m_graph.nodes()[reading.neckNode].position;
    const Vector2d pelvis = m_graph.nodes()[reading.pelvisNode].position;
    if (head) {
        set(figure, StickJoint::Head, head->center);
    } else if (!reading.neck.edges.empty()) {
        // Along the neck line, and at least as far as a head's centre is above the neck: a
        // short line up from the shoulders is more often the trunk drawn on past them than a
        // neck that ends at the head's centre.
        const Vector2d top = m_graph.nodes()[reading.neck.end()].position;
        const double reach =
            std::max((top - neck).norm(), m_weights.headAboveNeck * (neck - pelvis).norm());
        set(figure, StickJoint::Head, neck + reach * (top - neck).normalized());
        figure.guesses << Tr::tr("head (not drawn): at the end of the neck line");
        figure.guessed[size_t(toIndex(StickJoint::Head))] = true;
    } else {
        set(figure, StickJoint::Head, neck + m_weights.headAboveNeck * (neck - pelvis));
        figure.guesses << Tr::tr("head (not drawn): above the neck");
        figure.guessed[size_t(toIndex(StickJoint::Head))] = true;
    }
}

void JointPlacement::placeArms(RecognizedFigure &figure, const FigureFit::Candidate &reading) const
{
    if (reading.arms.size() == 2) {
        placePair(figure, reading.arms, kArms, m_weights.elbowAlongArm, figure.armSidesKnown);
    } else if (reading.arms.size() == 1) {
        // One arm drawn. The left-limb pen says which; a drawing that uses the pen for other
        // limbs draws its right arm without it; else it is taken for the left, and the lifter
        // tries it on either side. The other is not searched.
        const Branch &arm = reading.arms[0];
        bool penUsed = false;
        for (const Branch &leg : reading.legs)
            penUsed = penUsed || leg.leftInk > 0.5 * leg.length;
        const bool left = arm.leftInk > 0.5 * arm.length || !penUsed;
        figure.armSidesKnown = arm.leftInk > 0.5 * arm.length || penUsed;
        const int side = left ? 0 : 1;
        bool guessed = false;
        set(figure, kArms.middle[side], middleJoint(arm, m_weights.elbowAlongArm, guessed));
        set(figure, kArms.end[side], m_graph.edges()[arm.edges.back()].inkAt(arm.end()));
        if (guessed) {
            figure.guesses << Tr::tr(kArms.guess[side]);
            figure.guessed[size_t(toIndex(kArms.middle[side]))] = true;
        }
        hangMissingArm(figure, reading, kArms.middle[1 - side], kArms.end[1 - side]);
    } else {
        hangMissingArm(figure, reading, StickJoint::LeftElbow, StickJoint::LeftWrist);
        hangMissingArm(figure, reading, StickJoint::RightElbow, StickJoint::RightWrist);
    }
}

// An arm not drawn hangs along the trunk, as the body holds it at rest.
void JointPlacement::hangMissingArm(RecognizedFigure &figure, const FigureFit::Candidate &reading,
                                    StickJoint elbow, StickJoint wrist) const
{
    const Vector2d neck = m_graph.nodes()[reading.neckNode].position;
    const Vector2d down = m_graph.nodes()[reading.pelvisNode].position - neck;
    set(figure, elbow, neck + m_weights.hangingElbow * down);
    set(figure, wrist, neck + m_weights.hangingWrist * down);
    for (StickJoint j : {elbow, wrist}) {
        figure.guessed[size_t(toIndex(j))] = true;
        figure.missing[size_t(toIndex(j))] = true;
    }
}

// Legs not drawn stand straight on along the trunk, as long as the body's proportions make
// them: the figure keeps its height, and the canvas has something to show.
void JointPlacement::placeMissingLegs(RecognizedFigure &figure,
                                      const FigureFit::Candidate &reading) const
{
    const Vector2d neck = m_graph.nodes()[reading.neckNode].position;
    const Vector2d pelvis = m_graph.nodes()[reading.pelvisNode].position;
    const Vector2d leg = m_weights.legsToTrunk * (pelvis - neck);
    for (StickJoint j : {StickJoint::LeftKnee, StickJoint::RightKnee})
        set(figure, j, pelvis + m_weights.kneeAlongLeg * leg);
    for (StickJoint j : {StickJoint::LeftAnkle, StickJoint::RightAnkle})
        set(figure, j, pelvis + leg);
    for (StickJoint j : {StickJoint::LeftKnee, StickJoint::RightKnee, StickJoint::LeftAnkle,
                         StickJoint::RightAnkle}) {
        figure.guessed[size_t(toIndex(j))] = true;
        figure.missing[size_t(toIndex(j))] = true;
    }
}

// Which drawn limb of a pair is the figure's left: the left-limb pen says so; without it the
// choice is arbitrary (the lifter tries both), made as a front view would show it.
void JointPlacement::placePair(RecognizedFigure &figure, const std::vector<Branch> &limbs,
                               const Pair &pair, double proportion, bool &sidesKnown) const
{
    int left =
        m_graph.nodes()[limbs[0].end()].position.x() >= m_graph.nodes()[limbs[1].end()].position.x()
            ? 0
            : 1;
    sidesKnown = false;
    const double l0 = limbs[0].leftInk / std::max(limbs[0].length, 1e-9);
    const double l1 = limbs[1].leftInk / std::max(limbs[1].length, 1e-9);
    if (std::max(l0, l1) > 0.5 && std::min(l0, l1) < 0.5) {
        left = l0 > l1 ? 0 : 1;
        sidesKnown = true;
    }
    for (int side = 0; side < 2; ++side) {
        const Branch &b = limbs[size_t(side == 0 ? left : 1 - left)];
        bool guessed = false;
        set(figure, pair.middle[side], middleJoint(b, proportion, guessed));
        set(figure, pair.end[side], m_graph.edges()[b.edges.back()].inkAt(b.end()));
        if (guessed) {
            figure.guesses << Tr::tr(pair.guess[side]);
            figure.guessed[size_t(toIndex(pair.middle[side]))] = true;
        }
    }
}

// The ink of a branch from its root to its end. Where the branch passes a junction, the ink's
// own points are used rather than the junction's: a hand that touches a leg moves the node a
// little, and that must not read as a bend of the leg.
std::vector<Vector2d> JointPlacement::branchInk(const Branch &b, bool drawn) const
{
    std::vector<Vector2d> points;
    for (size_t k = 0; k < b.edges.size(); ++k) {
        const StrokeGraph::Edge &e = m_graph.edges()[b.edges[k]];
        const bool forward = e.from == b.nodes[k];
        std::vector<Vector2d> p = drawn ? e.ink : e.points;
        p.front() = e.inkFrom;
        p.back() = e.inkTo;
        if (!forward)
            std::reverse(p.begin(), p.end());
        if (k == 0) // the root joint (neck or pelvis) is where the limbs meet
            p.front() = m_graph.nodes()[b.nodes[0]].position;
        const bool joins = !points.empty() && (points.back() - p.front()).norm() < 1;
        points.insert(points.end(), p.begin() + (joins ? 1 : 0), p.end());
    }
    return points;
}

// A forearm or shin seen end-on is drawn a few pixels long: the limb ends in a hook too
// small for the corner test, whose simplified line and window both pass over it. The hook's
// bend is the joint. (At the root the same test finds hooks that are only the junction's
// untidiness, and it is not made there.)
std::optional<Vector2d> JointPlacement::hookJoint(const std::vector<Vector2d> &points) const
{
    if (points.size() < 4)
        return std::nullopt;
    const std::vector<double> arc = ink::arcLengths(points);
    const double length = arc.back();
    const Vector2d tip = points.back();
    double sharpest = m_weights.hookTurn;
    std::optional<Vector2d> joint;
    for (size_t i = points.size() - 2; i >= 1; --i) {
        const double piece = length - arc[i];
        if (piece < m_weights.hookShortest * m_scale)
            continue;
        if (piece > m_weights.hookLongest * length)
            break;
        const Vector2d corner = points[i];
        // The hook itself is straight: its ink stays near the line from the corner to the tip.
        const Vector2d d = tip - corner;
        if (d.squaredNorm() < 1e-12) // curled back onto its corner: no straight hook
            continue;
        double off2 = 0;
        for (size_t k = i + 1; k + 1 < points.size(); ++k)
            off2 = std::max(off2, ink::squaredDistanceToSegment(points[k], corner, tip));
        if (std::sqrt(off2) > m_weights.hookStraightness * piece)
            continue;
        // The bone before it, over a stretch a few times the hook's length.
        size_t j = i;
        while (j > 0 && arc[i] - arc[j] < std::max(3 * piece, 0.05 * m_scale))
            --j;
        if (arc[i] - arc[j] < 2 * piece)
            continue;
        const Vector2d before = (corner - points[j]).normalized();
        const double turn = std::acos(std::clamp(before.dot(d.normalized()), -1.0, 1.0));
        if (turn > sharpest) {
            sharpest = turn;
            joint = corner;
        }
    }
    return joint;
}

Vector2d JointPlacement::middleJoint(const Branch &limb, double proportion, bool &guessed) const
{
    const std::vector<Vector2d> points = branchInk(limb);
    const double length = ink::length(points);
    guessed = false;
    // Bends are read from the ink itself, so a corner inside one stroke and two strokes
    // meeting at an angle count alike.
    const std::vector<int> corners =
        ink::simplified(points, StrokeGraph::kSimplifyDistance * m_scale);
    double sharpest = StrokeGraph::kCornerAngle;
    Vector2d joint(0, 0);
    const std::vector<double> arc = ink::arcLengths(points);
    for (size_t k = 1; k + 1 < corners.size(); ++k) {
        const int i = corners[k];
        const double walkedTo = arc[size_t(i)];
        if (walkedTo < 0.2 * length || walkedTo > 0.85 * length)
            continue;
        const Vector2d in = (points[size_t(i)] - points[size_t(corners[k - 1])]).normalized();
        const Vector2d out = (points[size_t(corners[k + 1])] - points[size_t(i)]).normalized();
        const double turn = std::acos(std::clamp(in.dot(out), -1.0, 1.0));
        if (turn > sharpest) {
            sharpest = turn;
            joint = points[size_t(i)];
        }
    }
    if (sharpest > StrokeGraph::kCornerAngle)
        return joint;
    const std::vector<Vector2d> drawn = branchInk(limb, true);
    if (const std::optional<Vector2d> hook = hookJoint(drawn))
        return *hook;
    guessed = true;
    // A limb bent too little for a corner: the two straight bones that fit the ink best,
    // weighed against where the body's proportions put the joint, so that a hand's wobble
    // on a really straight limb does not move it far.
    const double sigma = m_weights.fitWobble * m_scale;
    const std::vector<double> drawnArc = ink::arcLengths(drawn);
    const double drawnLength = drawnArc.empty() ? 0 : drawnArc.back();
    double cheapest = std::numeric_limits<double>::infinity();
    Vector2d fitted = alongInk(points, proportion);
    for (size_t i = 1; i + 1 < drawn.size(); ++i) {
        const double fraction = drawnArc[i] / std::max(drawnLength, 1e-9);
        if (fraction < 0.2 || fraction > 0.85)
            continue;
        double misfit = 0;
        for (size_t k = 1; k + 1 < drawn.size(); ++k)
            misfit += k <= i ? ink::squaredDistanceToSegment(drawn[k], drawn.front(), drawn[i])
                             : ink::squaredDistanceToSegment(drawn[k], drawn[i], drawn.back());
        const double prior = (fraction - proportion) / m_weights.fitSpread;
        const double c = misfit / (sigma * sigma * double(drawn.size())) + prior * prior;
        if (c < cheapest) {
            cheapest = c;
            fitted = drawn[i];
        }
    }
    return fitted;
}

} // namespace ms
