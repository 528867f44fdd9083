#include "analysis/BodyFrame.h"

#include <cmath>

namespace ms {

Eigen::Vector3d bodyForward(const StickPose &p)
{
    const Eigen::Vector3d up = Eigen::Vector3d::UnitY();
    auto horizontal = [&](Eigen::Vector3d v) {
        v -= up.dot(v) * up;
        return v;
    };
    const double height = bodyHeight(p);
    Eigen::Vector3d left =
        horizontal(p[toIndex(StickJoint::LeftHip)] - p[toIndex(StickJoint::RightHip)]);
    if (left.norm() < 1e-3 * height)
        left = horizontal(p[toIndex(StickJoint::LeftShoulder)] -
                          p[toIndex(StickJoint::RightShoulder)]);
    if (left.norm() < 1e-3 * height)
        return Eigen::Vector3d::UnitZ();
    // left = up x forward, so forward = left x up.
    return left.normalized().cross(up);
}

double bodyHeading(const StickPose &world)
{
    const Eigen::Vector3d forward = bodyForward(world);
    return std::atan2(forward.x(), forward.z());
}

StickPose turned(const StickPose &bodyPose, double angle)
{
    const Eigen::Matrix3d turn =
        Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitY()).toRotationMatrix();
    StickPose out;
    for (int j = 0; j < kStickJointCount; ++j)
        out[j] = turn * bodyPose[j];
    return out;
}

Eigen::Vector3d turned(const Eigen::Vector3d &point, double angle)
{
    return Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitY()) * point;
}

StickPose toBodyFrame(const StickPose &world, double height)
{
    const Eigen::Vector3d forward = bodyForward(world);
    const Eigen::Vector3d up = Eigen::Vector3d::UnitY();
    const Eigen::Vector3d left = up.cross(forward);
    Eigen::Matrix3d toBody;
    toBody.row(0) = left;
    toBody.row(1) = up;
    toBody.row(2) = forward;
    const Eigen::Vector3d origin = world[toIndex(StickJoint::Pelvis)];
    const double scale = height > 0 ? 1.0 / height : 1.0;
    StickPose body;
    for (int j = 0; j < kStickJointCount; ++j)
        body[j] = scale * (toBody * (world[j] - origin));
    return body;
}

} // namespace ms
