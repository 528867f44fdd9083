#pragma once

#include "analysis/PoseFeatures.h"
#include "sketch/SketchRecognizer.h"

#include <vector>

namespace ms {

class MotionDatabase;

// One 3D reading of a drawn figure.
struct LiftedPose
{
    StickPose pose{};          // the drawing lifted: body frame (x left, y up, z forward), height 1
    StickPose example{};       // the database pose it was read against, in the same frame
    FeatureVector features{};  // of the example: what the search uses
    double residual = 0;       // how far the drawing is from the example pose seen this way, 0..1
    double yaw = 0, pitch = 0; // the view the drawing is read as (SketchCamera's convention)
};

// 2D stick joints -> ranked 3D pose hypotheses (DESIGN.md, "Sketch understanding").
// Each bone's depth is ambiguous in a drawing; what settles it is the database: the drawing is
// compared, under a scaled-orthographic camera from every view around the figure, with example
// poses from the database (and their mirror images). The closest examples give the view, the
// depth order of each bone and the bone lengths; the drawing's own 2D joints are then lifted
// with those (LiftedPose::pose), so what the user drew can be shown in 3D.
class PoseLifter
{
public:
    // Examples: up to maxExamples keyframe poses spread over the database, plus mirrors.
    explicit PoseLifter(const MotionDatabase &database, int maxExamples = 4096);
    // Examples given directly (tests); motions[i] names the motion example i comes from.
    PoseLifter(std::vector<StickPose> examples, std::vector<int> motions);

    // Up to maxHypotheses readings, most likely first, mutually distinct. Examples from
    // excludeMotion are not used (leave-one-out evaluation).
    std::vector<LiftedPose> lift(const RecognizedFigure &figure, int maxHypotheses = 4,
                                 int excludeMotion = -1) const;

    // The drawing read flat, as if the figure stood in the picture plane facing the viewer:
    // features of each left/right reading. The baseline that lifting has to beat.
    static std::vector<FeatureVector> flatFeatures(const RecognizedFigure &figure);

    // The drawing under each left/right reading (which drawn limb of a pair is the left one,
    // when the drawing does not say): pelvis at the origin, y up, in the order of kSketchJoints.
    // The joints of limbs a partial figure leaves out are zero: they add nothing to a fit.
    using SideDrawing = std::array<Eigen::Vector2d, kSketchJointCount>;
    static std::vector<SideDrawing> sideDrawings(const RecognizedFigure &figure);
    // For each of those readings, those joints (indices into kSketchJoints): a fit takes their
    // share out of the projection's norm too. None for a whole figure.
    static std::vector<std::vector<int>> sideHiddenJoints(const RecognizedFigure &figure);
    // For each of those readings, whether it swaps the drawn arms and the drawn legs.
    static std::vector<std::pair<bool, bool>> sideSwaps(const RecognizedFigure &figure);

    int exampleCount() const { return int(m_examples.size()); }

private:
    // For each left/right reading, the drawn joint that takes each joint's place.
    static std::vector<std::array<int, kStickJointCount>>
    sideReadings(const RecognizedFigure &figure);
    void addExample(const StickPose &pose, int motion);

    std::vector<StickPose> m_examples; // as drawn (asDrawn), body frame, body height 1
    std::vector<double> m_headLengths; // the rig's neck-to-head length of each example
    std::vector<int> m_motions;
};

} // namespace ms
