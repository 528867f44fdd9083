#pragma once

#include <Eigen/Core>
#include <QString>

#include <array>

namespace ms {

// The joints where sketches and database motions meet (DESIGN.md, "Canonical stick figure").
enum class StickJoint : int {
    Head,
    Neck,
    Pelvis,
    LeftShoulder,
    RightShoulder,
    LeftElbow,
    RightElbow,
    LeftWrist,
    RightWrist,
    LeftHip,
    RightHip,
    LeftKnee,
    RightKnee,
    LeftAnkle,
    RightAnkle,
};
inline constexpr int kStickJointCount = 15;

using StickPose = std::array<Eigen::Vector3d, kStickJointCount>;

inline int toIndex(StickJoint joint)
{
    return static_cast<int>(joint);
}
QString stickJointName(StickJoint joint);
// The joint on the other side of the body (Head, Neck and Pelvis map to themselves).
StickJoint mirrored(StickJoint joint);
// A body-frame pose (x to the body's left) with left and right swapped, as in a mirror.
StickPose mirrorImage(const StickPose &pose);

// The stick figure's size, independent of its pose: leg, trunk and neck lengths added up.
// Everything that compares poses across rigs divides lengths by this.
double bodyHeight(const StickPose &pose);

} // namespace ms
