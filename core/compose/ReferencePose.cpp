#include "compose/ReferencePose.h"

#include "compose/MotionCut.h"
#include "motion/ForwardKinematics.h"

#include <QCoreApplication>

#include <cmath>

namespace ms {

namespace {

using S = StickJoint;

// Limits, in degrees: a hand-posed T-pose is seldom exact, and A-poses range from Mixamo's
// 45 degrees to VRoid's and Daz's shallower ones.
constexpr double kStraight = 25; // a limb's bones off their common line, a leg off vertical
constexpr double kTArmDrop = 20; // an arm this far below the shoulder line is still a T
constexpr double kAArmDrop = 65; // and up to this, an A

double degreesBetween(const Eigen::Vector3d &a, const Eigen::Vector3d &b)
{
    const double c = a.normalized().dot(b.normalized());
    return std::acos(std::clamp(c, -1.0, 1.0)) * 180 / M_PI;
}

} // namespace

PoseKind poseKind(const std::vector<Eigen::Vector3d> &p, const HumanoidMap &map)
{
    auto at = [&](S joint) { return p[size_t(map.joint(joint))]; };
    const Eigen::Vector3d up = at(S::Neck) - at(S::Pelvis);
    Eigen::Vector3d left = at(S::LeftHip) - at(S::RightHip);
    if (up.norm() < 1e-9 || left.norm() < 1e-9)
        return PoseKind::Other;
    left -= left.dot(up.normalized()) * up.normalized();

    for (const auto &[hip, knee, ankle] : {std::array{S::LeftHip, S::LeftKnee, S::LeftAnkle},
                                           std::array{S::RightHip, S::RightKnee, S::RightAnkle}}) {
        if (degreesBetween(at(knee) - at(hip), -up) > kStraight ||
            degreesBetween(at(ankle) - at(knee), -up) > kStraight)
            return PoseKind::Other;
    }
    double lowestArm = 0;
    for (const auto &[shoulder, elbow, wrist, side] :
         {std::tuple{S::LeftShoulder, S::LeftElbow, S::LeftWrist, 1.0},
          std::tuple{S::RightShoulder, S::RightElbow, S::RightWrist, -1.0}}) {
        const Eigen::Vector3d upper = at(elbow) - at(shoulder);
        const Eigen::Vector3d lower = at(wrist) - at(elbow);
        if (degreesBetween(upper, lower) > kStraight)
            return PoseKind::Other;
        // Out to its own side, forward or back no more than a limb may stray.
        const Eigen::Vector3d arm = upper + lower;
        const Eigen::Vector3d outward = side * left.normalized();
        const Eigen::Vector3d inPlane =
            arm - arm.dot(outward.cross(up.normalized())) * outward.cross(up.normalized());
        if (degreesBetween(arm, inPlane) > kStraight || inPlane.dot(outward) <= 0)
            return PoseKind::Other;
        const double drop =
            std::atan2(-inPlane.dot(up.normalized()), inPlane.dot(outward)) * 180 / M_PI;
        if (drop < -kTArmDrop) // raised
            return PoseKind::Other;
        lowestArm = std::max(lowestArm, drop);
    }
    if (lowestArm <= kTArmDrop)
        return PoseKind::TPose;
    return lowestArm <= kAArmDrop ? PoseKind::APose : PoseKind::Other;
}

QString ReferencePose::description() const
{
    return describe(kind, frame);
}

QString ReferencePose::describe(PoseKind kind, int frame)
{
    const QString where = frame < 0
                              ? QCoreApplication::translate("ReferencePose", "rest pose")
                              : QCoreApplication::translate("ReferencePose", "frame %1").arg(frame);
    switch (kind) {
    case PoseKind::TPose:
        return QCoreApplication::translate("ReferencePose", "T-pose (%1)").arg(where);
    case PoseKind::APose:
        return QCoreApplication::translate("ReferencePose", "A-pose (%1)").arg(where);
    case PoseKind::Other:
        break;
    }
    return where;
}

QString ReferencePose::kindToken() const
{
    switch (kind) {
    case PoseKind::TPose:
        return u"t-pose"_qs;
    case PoseKind::APose:
        return u"a-pose"_qs;
    case PoseKind::Other:
        break;
    }
    return u"other"_qs;
}

ReferencePose detectReferencePose(const Motion &rig, const HumanoidMap &map)
{
    Motion rest(rig.skeleton(), rig.fps(), 1);
    rest.setName(rig.name());
    if (rig.frameCount() == 0)
        return {rest, poseKind(worldPositions(rest, 0), map), -1};
    const PoseKind first = poseKind(worldPositions(rig, 0), map);
    if (first != PoseKind::Other)
        return {*cut(rig, 0, 0), first, 0};
    const PoseKind resting = poseKind(worldPositions(rest, 0), map);
    if (resting == PoseKind::Other)
        return {*cut(rig, 0, 0), PoseKind::Other, 0};
    return {rest, resting, -1};
}

} // namespace ms
