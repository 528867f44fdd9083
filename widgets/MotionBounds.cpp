#include "MotionBounds.h"

#include "motion/ForwardKinematics.h"

#include <algorithm>

namespace ms {

Eigen::AlignedBox3d motionBounds(const Motion &motion, int samples)
{
    Eigen::AlignedBox3d box;
    const int step = std::max(1, motion.frameCount() / std::max(1, samples));
    WorldPose pose;
    for (int f = 0; f < motion.frameCount(); f += step) {
        computeWorldPose(motion, f, pose);
        for (const Eigen::Vector3d &p : pose.positions)
            box.extend(p);
    }
    return box;
}

} // namespace ms
