#pragma once

#include "search/SearchResult.h"
#include "sketch/Sketch.h"
#include "sketch/SketchRecognizer.h"
#include "sketch/ViewAgreement.h"

#include <Eigen/Core>

#include <vector>

namespace ms {

class MotionDatabase;

// How well a result's motion follows the trails drawn on its keyframes (issue 25): a stroke
// that leaves a hand, a foot or the pelvis says how that joint moves around that moment, seen
// as the drawing is. Each trail is compared with the joint's path over the matched moment,
// turned into the scene as one camera saw it and projected with the view ViewAgreement found
// for that keyframe (and under its left/right reading), both centred, scaled to unit size and
// resampled along their length, then lined up in order as elastically as fits best: a shape
// compared in its direction of travel, wherever it is drawn, however large and at whatever
// pace along it. Poses alone cannot tell a walk turning left from one turning right,
// nor a wave from a hand raised.
class TrailAgreement
{
public:
    // trails[i]: query keyframe i's trails; figures[i]: its reading (where the trail's joint
    // is drawn, and how tall the figure is).
    TrailAgreement(const std::vector<std::vector<Trail>> &trails,
                   const std::vector<RecognizedFigure> &figures);

    bool empty() const { return m_trails.empty(); }
    // The joint each trail is compared by, in the order drawn: its own, or the other of its
    // pair when the trail starts nearer that (the reading's left and right may have swapped
    // since the trail was drawn).
    std::vector<StickJoint> joints() const;

    // Mean over the drawn trails of distance() (0..4, 0 the same shape, 4 the same line
    // travelled the other way) between each trail and its joint's path, the best of kSpans
    // for how long the trail lasts. A trail on a keyframe the result left unmatched
    // counts as kUnmatched.
    double cost(const MotionDatabase &database, const SearchResult &result,
                const std::vector<ViewAgreement::Seen> &seen) const;

    // How long a trail may last, in seconds: a drawing says where a joint goes, not how fast.
    static constexpr double kSpans[] = {0.5, 1.0, 2.0};
    static constexpr double kLongestSpan = 4.0;
    static constexpr int kPoints = 16;        // along each shape compared
    static constexpr double kUnmatched = 1.0; // what a joint that stands still costs
    // A path shorter than this (in body heights, its spread about its centre) is a joint
    // standing still, not a tiny trail: it is not blown up to the drawing's size.
    static constexpr double kLeastSpread = 0.05;
    // Against search costs of about 0.3-0.6. bench_trails' P@10 in the default hand (pose only
    // from the same views 0.863): 0.868 at 0.1, 0.869 at 0.2, where a trail drawn the wrong way
    // round costs more (0.841 and 0.797); point for point instead of elastic, 0.864 at 0.1.
    // The second hand was not looked at.
    static constexpr double kWeight = 0.2;

    // A polyline resampled to kPoints points evenly along its length, centred on their mean and
    // divided by their spread (root mean square distance from the centre) or by leastSpread,
    // whichever is larger. Empty for fewer than two points.
    static std::vector<Eigen::Vector2d> shape(const std::vector<Eigen::Vector2d> &line,
                                              double leastSpread);
    // How far apart two shapes are (0..4): the mean squared distance of their points, lined up
    // in order along both as elastically as fits best.
    static double distance(const std::vector<Eigen::Vector2d> &a,
                           const std::vector<Eigen::Vector2d> &b);

private:
    struct DrawnTrail
    {
        int keyframe = 0;
        StickJoint joint = StickJoint::RightWrist; // as the drawing labels it
        std::vector<Eigen::Vector2d> shape;        // y up
        double before = 0; // the share of the trail's length before the drawn joint
    };
    double costOf(const MotionDatabase &database, const SearchResult &result,
                  const DrawnTrail &trail, const ViewAgreement::Seen &seen) const;
    std::vector<DrawnTrail> m_trails;
};

} // namespace ms
