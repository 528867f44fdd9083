#include "BodySides.h"

#include "humanoid/HumanoidMap.h"
#include "motion/Skeleton.h"

namespace ms {

std::vector<int> bodySides(const Skeleton &skeleton, const HumanoidMap *map)
{
    std::vector<int> side(size_t(skeleton.jointCount()), 0);
    if (!map)
        return side;
    side[size_t(map->joint(StickJoint::LeftShoulder))] = 1;
    side[size_t(map->joint(StickJoint::LeftHip))] = 1;
    side[size_t(map->joint(StickJoint::RightShoulder))] = -1;
    side[size_t(map->joint(StickJoint::RightHip))] = -1;
    // Parents come before children in a Skeleton, so one pass carries the sides down.
    for (int j = 0; j < skeleton.jointCount(); ++j)
        if (side[size_t(j)] == 0 && skeleton.joint(j).parent >= 0)
            side[size_t(j)] = side[size_t(skeleton.joint(j).parent)];
    return side;
}

} // namespace ms
