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

} // namespace sketchformat

} // namespace ms
