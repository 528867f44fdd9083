#pragma once

#include "Result.h"
#include "humanoid/HumanoidMap.h"
#include "motion/Motion.h"

#include <Eigen/Geometry>

#include <vector>

namespace ms {

// A vertical plane a motion is mirrored across.
struct MirrorPlane
{
    Eigen::Vector3d point = Eigen::Vector3d::Zero();
    Eigen::Vector3d normal = Eigen::Vector3d::UnitX(); // unit length

    Eigen::Vector3d reflect(const Eigen::Vector3d &p) const;
    Eigen::Matrix3d linear() const;
};

// The body's own left/right symmetry plane at a frame: through the pelvis, containing world up
// and the body's forward, so a mirrored clip starts where the original does, facing the same
// way.
Result<MirrorPlane> sagittalPlane(const Motion &motion, int frame = 0);

// Every joint's counterpart on the other side of the body (itself on the centre line). The
// humanoid map names the limbs; joints it does not name (clavicles, toes, fingers, end sites)
// pair up through the hierarchy: the chains above the paired limbs up to where they meet, and
// everything below them child by child.
Result<std::vector<int>> leftRightPartners(const Skeleton &skeleton, const HumanoidMap &map);

// The left side plays the right side's motion and vice versa, reflected across the plane (by
// default the first frame's sagittal plane). Joint positions are the exact reflection of their
// partners'; joint frames are mapped through the reflection that relates the rig's left and
// right joints, so the rig's own bone offsets are kept. Mirroring twice gives the original.
Result<Motion> mirrored(const Motion &motion);
Result<Motion> mirrored(const Motion &motion, const MirrorPlane &plane);

} // namespace ms
