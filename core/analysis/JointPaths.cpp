#include "analysis/JointPaths.h"

#include "analysis/BodyFrame.h"

#include <algorithm>
#include <cmath>

namespace ms {

int trailJointIndex(StickJoint joint)
{
    for (int i = 0; i < kTrailJointCount; ++i)
        if (kTrailJoints[i] == joint)
            return i;
    return -1;
}

JointPaths JointPaths::of(const std::vector<StickPose> &world, double fps, double height)
{
    JointPaths paths;
    if (world.empty() || !(fps > 0) || !(height > 0))
        return paths;
    const Eigen::Vector3d origin = world.front()[toIndex(StickJoint::Pelvis)];
    const double duration = double(world.size() - 1) / fps;
    const int samples = int(std::floor(duration * kRate)) + 1;
    paths.m_values.reserve(size_t(samples) * kTrailJointCount * 3);
    for (int i = 0; i < samples; ++i) {
        // Between the two frames around the sample's time: a 120 fps capture and a 30 fps one
        // give the same path.
        const double frame = std::min(double(world.size() - 1), i / kRate * fps);
        const size_t f0 = size_t(frame);
        const size_t f1 = std::min(f0 + 1, world.size() - 1);
        const double w = frame - double(f0);
        for (const StickJoint joint : kTrailJoints) {
            const Eigen::Vector3d p =
                (1 - w) * world[f0][toIndex(joint)] + w * world[f1][toIndex(joint)];
            const Eigen::Vector3d scaled = (p - origin) / height;
            for (int axis = 0; axis < 3; ++axis)
                paths.m_values.push_back(float(scaled[axis]));
        }
    }
    return paths;
}

JointPaths JointPaths::fromValues(std::vector<float> values)
{
    JointPaths paths;
    values.resize(values.size() / (kTrailJointCount * 3) * (kTrailJointCount * 3));
    paths.m_values = std::move(values);
    return paths;
}

Eigen::Vector3d JointPaths::sample(int i, int trailJoint) const
{
    const float *p = m_values.data() + (size_t(i) * kTrailJointCount + size_t(trailJoint)) * 3;
    return {p[0], p[1], p[2]};
}

Eigen::Vector3d JointPaths::at(double t, int trailJoint) const
{
    const int n = sampleCount();
    if (n == 0)
        return Eigen::Vector3d::Zero();
    const double s = std::clamp(t * kRate, 0.0, double(n - 1));
    const int i0 = int(s);
    const int i1 = std::min(i0 + 1, n - 1);
    const double w = s - i0;
    return (1 - w) * sample(i0, trailJoint) + w * sample(i1, trailJoint);
}

std::vector<Eigen::Vector3d> JointPaths::seenFrom(double t0, double t1, int trailJoint, int steps,
                                                  double heading) const
{
    std::vector<Eigen::Vector3d> path;
    const Eigen::Vector3d pelvis = at(t0, trailJointIndex(StickJoint::Pelvis));
    for (int i = 0; i <= steps; ++i)
        path.push_back(turned(at(t0 + (t1 - t0) * i / steps, trailJoint) - pelvis, -heading));
    return path;
}

} // namespace ms
