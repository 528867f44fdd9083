#include "motion/ForwardKinematics.h"

namespace ms {

void computeWorldPose(const Motion &motion, int frame, WorldPose &pose)
{
    const Skeleton &skeleton = motion.skeleton();
    const int n = skeleton.jointCount();
    pose.positions.resize(n);
    pose.rotations.resize(n);
    for (int j = 0; j < n; ++j) {
        const int parent = skeleton.joint(j).parent;
        const Eigen::Vector3d &t = motion.translation(frame, j);
        const Eigen::Quaterniond &r = motion.rotation(frame, j);
        if (parent < 0) {
            pose.positions[j] = t;
            pose.rotations[j] = r;
        } else {
            pose.positions[j] = pose.positions[parent] + pose.rotations[parent] * t;
            pose.rotations[j] = pose.rotations[parent] * r;
        }
    }
}

std::vector<Eigen::Vector3d> worldPositions(const Motion &motion, int frame)
{
    WorldPose pose;
    computeWorldPose(motion, frame, pose);
    return std::move(pose.positions);
}

} // namespace ms
