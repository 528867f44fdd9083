#pragma once

#include "humanoid/StickFigure.h"

#include <QString>

namespace ms {

// What the sketch file's reader and writer agree on (DESIGN.md, "Sketch file").
namespace sketchformat {

// The version written, and the newest read.
inline constexpr int kVersion = 1;
inline const QString kFormatTag = u"motionsketch-sketch"_qs;

// Joints a file may leave out, and where they then sit: a sketch has no shoulder or hip
// width (DESIGN.md, "Canonical stick figure").
inline StickJoint derivedFrom(StickJoint joint)
{
    switch (joint) {
    case StickJoint::LeftShoulder:
    case StickJoint::RightShoulder:
        return StickJoint::Neck;
    case StickJoint::LeftHip:
    case StickJoint::RightHip:
        return StickJoint::Pelvis;
    default:
        return joint;
    }
}

// A keyframe's "any" list: the limbs it leaves to the search (AnyLimbs).
inline constexpr const char *kAnyLeftArm = "left_arm";
inline constexpr const char *kAnyRightArm = "right_arm";
inline constexpr const char *kAnyLegs = "legs";

} // namespace sketchformat

} // namespace ms
