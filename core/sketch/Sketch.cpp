#include "sketch/Sketch.h"

namespace ms {

std::vector<std::vector<int>> Sketch::effectiveSegments() const
{
    if (!segments.empty())
        return segments;
    std::vector<int> all(keyframes.size());
    for (size_t i = 0; i < all.size(); ++i)
        all[i] = int(i);
    return {all};
}

double sketchFigureHeight(const SketchJoints &j)
{
    auto length = [&](StickJoint a, StickJoint b) {
        return (j[toIndex(a)] - j[toIndex(b)]).norm();
    };
    const double legs = 0.5 * (length(StickJoint::Pelvis, StickJoint::LeftKnee) +
                               length(StickJoint::LeftKnee, StickJoint::LeftAnkle) +
                               length(StickJoint::Pelvis, StickJoint::RightKnee) +
                               length(StickJoint::RightKnee, StickJoint::RightAnkle));
    return legs + length(StickJoint::Neck, StickJoint::Pelvis) +
           length(StickJoint::Neck, StickJoint::Head);
}

StickJoint readingOf(StickJoint joint, bool swapArms, bool swapLegs)
{
    switch (joint) {
    case StickJoint::LeftElbow:
    case StickJoint::RightElbow:
    case StickJoint::LeftWrist:
    case StickJoint::RightWrist:
        return swapArms ? mirrored(joint) : joint;
    case StickJoint::LeftKnee:
    case StickJoint::RightKnee:
    case StickJoint::LeftAnkle:
    case StickJoint::RightAnkle:
        return swapLegs ? mirrored(joint) : joint;
    default:
        return joint;
    }
}

int Sketch::pointCount() const
{
    int count = 0;
    for (const SketchKeyframe &keyframe : keyframes)
        for (const Stroke &stroke : keyframe.strokes)
            count += int(stroke.points.size());
    return count;
}

} // namespace ms
