#include "sketch/DrawingView.h"

#include "sketch/Sketch.h"

#include <Eigen/Geometry>

#include <cmath>
#include <numbers>

namespace ms {

using Eigen::Vector3d;

DrawingView DrawingView::at(double yaw, double pitch)
{
    DrawingView v;
    v.yaw = yaw;
    v.pitch = pitch;
    v.toward = {std::sin(yaw) * std::cos(pitch), std::sin(pitch), std::cos(yaw) * std::cos(pitch)};
    v.right = {std::cos(yaw), 0, -std::sin(yaw)};
    v.up = v.toward.cross(v.right);
    return v;
}

std::vector<DrawingView> DrawingView::ring(int yaws, const std::vector<double> &pitches)
{
    std::vector<DrawingView> out;
    for (double pitch : pitches)
        for (int k = 0; k < yaws; ++k)
            out.push_back(at(k * 2 * std::numbers::pi / yaws, pitch));
    return out;
}

StickPose asDrawn(const StickPose &pose, double height)
{
    auto at = [](StickJoint j) { return toIndex(j); };
    StickPose d = pose;
    d[at(StickJoint::LeftShoulder)] = d[at(StickJoint::RightShoulder)] = pose[at(StickJoint::Neck)];
    d[at(StickJoint::LeftHip)] = d[at(StickJoint::RightHip)] = pose[at(StickJoint::Pelvis)];
    const Vector3d up = pose[at(StickJoint::Head)] - pose[at(StickJoint::Neck)];
    d[at(StickJoint::Head)] = pose[at(StickJoint::Neck)] +
                              (up.norm() > 1e-9 ? Vector3d(up.normalized()) : Vector3d::UnitY()) *
                                  kDrawnHeadDistance * height;
    return d;
}

} // namespace ms
