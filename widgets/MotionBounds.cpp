#include "MotionBounds.h"

#include "analysis/BodyFrame.h"
#include "humanoid/HumanoidMap.h"
#include "motion/ForwardKinematics.h"
#include "motion/Motion.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace ms {

Eigen::AlignedBox3d motionBounds(const Motion &motion, int samples)
{
    Eigen::AlignedBox3d box;
    for (const Eigen::Vector3d &p : motionPoints(motion, samples, 0, std::nullopt))
        box.extend(p);
    return box;
}

std::vector<Eigen::Vector3d> motionPoints(const Motion &motion, int samples, int root,
                                          const std::optional<Eigen::Vector3d> &at)
{
    std::vector<Eigen::Vector3d> points;
    const int step = std::max(1, motion.frameCount() / std::max(1, samples));
    // Moved to `at`, only the body hanging from the root: a placement node above it (Bandai
    // Namco's joint_Root stays at the origin) would sweep the whole path back in.
    const Skeleton &skeleton = motion.skeleton();
    std::vector<bool> body(size_t(skeleton.jointCount()), !at);
    if (at && root >= 0 && root < skeleton.jointCount())
        body[size_t(root)] = true;
    for (int j = 0; j < skeleton.jointCount(); ++j) // parents come before their children
        if (skeleton.joint(j).parent >= 0 && body[size_t(skeleton.joint(j).parent)])
            body[size_t(j)] = true;
    WorldPose pose;
    for (int f = 0; f < motion.frameCount(); f += step) {
        computeWorldPose(motion, f, pose);
        Eigen::Vector3d shift = Eigen::Vector3d::Zero();
        if (at) {
            shift = *at - pose.positions[size_t(root)];
            shift.y() = 0;
        }
        for (size_t j = 0; j < pose.positions.size(); ++j)
            points.push_back(pose.positions[body[j] ? j : size_t(root)] + shift);
    }
    return points;
}

double motionHeading(const Motion &motion, const HumanoidMap &map, int frame)
{
    if (motion.frameCount() == 0)
        return 0;
    const StickPose stick =
        map.stickPose(worldPositions(motion, std::clamp(frame, 0, motion.frameCount() - 1)));
    const Eigen::Vector3d forward = bodyForward(stick);
    return std::atan2(forward.x(), forward.z()) * 180 / std::numbers::pi;
}

} // namespace ms
