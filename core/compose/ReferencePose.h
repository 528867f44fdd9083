#pragma once

#include "humanoid/HumanoidMap.h"
#include "motion/Motion.h"

#include <QString>

namespace ms {

// What a rig's pose is, for choosing the pose its rotations are transferred relative to.
enum class PoseKind {
    TPose, // arms out sideways, legs straight down
    APose, // arms out and down (about 20 to 65 degrees below the shoulder line), legs down
    Other, // anything else: a captured frame, a folded rest pose (Bandai's)
};

PoseKind poseKind(const std::vector<Eigen::Vector3d> &worldPositions, const HumanoidMap &map);

// The pose of a rig that retargeting takes as its reference: where the canonical figure says
// nothing (clavicles, spine curve, fingers, toes), the rig keeps it. A rig file's first frame is
// often its bind pose, but an animated rig may start mid-action while its rest pose is the T-
// pose, and some rest poses are folded: so the first of its first frame and its rest pose that is
// a T- or A-pose, else its first frame.
struct ReferencePose
{
    Motion pose; // one frame
    PoseKind kind = PoseKind::Other;
    int frame = 0; // of the rig; -1 for its rest pose

    // "T-pose (rest pose)", "A-pose (frame 0)", "frame 12": for messages and `info`.
    QString description() const;
    static QString describe(PoseKind kind, int frame);
    // The kind as JSON says it, in every language: "t-pose", "a-pose" or "other".
    QString kindToken() const;
};

ReferencePose detectReferencePose(const Motion &rig, const HumanoidMap &map);

} // namespace ms
