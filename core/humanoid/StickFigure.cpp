#include "humanoid/StickFigure.h"

namespace ms {

QString stickJointName(StickJoint joint)
{
    static const char16_t *const names[kStickJointCount] = {
        u"Head",      u"Neck",       u"Pelvis",    u"LeftShoulder", u"RightShoulder",
        u"LeftElbow", u"RightElbow", u"LeftWrist", u"RightWrist",   u"LeftHip",
        u"RightHip",  u"LeftKnee",   u"RightKnee", u"LeftAnkle",    u"RightAnkle"};
    return QString::fromUtf16(names[toIndex(joint)]);
}

StickJoint mirrored(StickJoint joint)
{
    const int i = toIndex(joint);
    if (i < toIndex(StickJoint::LeftShoulder))
        return joint;
    // Left and right alternate from LeftShoulder on.
    return static_cast<StickJoint>((i - 3) % 2 == 0 ? i + 1 : i - 1);
}

StickPose mirrorImage(const StickPose &pose)
{
    StickPose mirror;
    for (int j = 0; j < kStickJointCount; ++j) {
        Eigen::Vector3d p = pose[toIndex(mirrored(static_cast<StickJoint>(j)))];
        p.x() = -p.x();
        mirror[j] = p;
    }
    return mirror;
}

double bodyHeight(const StickPose &p)
{
    auto length = [&](StickJoint a, StickJoint b) {
        return (p[toIndex(a)] - p[toIndex(b)]).norm();
    };
    const double leftLeg = length(StickJoint::LeftHip, StickJoint::LeftKnee) +
                           length(StickJoint::LeftKnee, StickJoint::LeftAnkle);
    const double rightLeg = length(StickJoint::RightHip, StickJoint::RightKnee) +
                            length(StickJoint::RightKnee, StickJoint::RightAnkle);
    return 0.5 * (leftLeg + rightLeg) + length(StickJoint::Pelvis, StickJoint::Neck) +
           length(StickJoint::Neck, StickJoint::Head);
}

} // namespace ms
