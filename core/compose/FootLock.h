#pragma once

#include "compose/LegIk.h"
#include "humanoid/HumanoidMap.h"
#include "motion/Motion.h"

#include <Eigen/Core>

#include <array>

namespace ms {

// Locks each foot planted over a run of frames on where it stood when the run began, bending
// the leg (two-bone IK of hip, knee and ankle) to reach it. A blend's body hold moves the body
// by the held feet's mean drift, which leaves two feet planted in different stances sliding
// half their difference each, and a foot that one clip plants while the other moves it sliding
// with the weight; a pose warp turns the legs a little differently frame by frame: the lock
// keeps each planted foot still. Where the contact ends the correction fades out over a few
// frames, so the foot leaves its spot without a pop.
class FootLock
{
public:
    FootLock(const HumanoidMap &map, double fps);

    // Frame f of `out`, planted or not per foot. The first call's frame is where the lock starts:
    // a foot planted there is pinned where it stood in the frame before. Returns whether any foot
    // is still locked or fading.
    bool apply(Motion &out, int f, const std::array<bool, 2> &planted);

private:
    struct Leg
    {
        bool locked = false;
        int fading = 0;
        int fadeLength = 0;
        Eigen::Vector3d pin = Eigen::Vector3d::Zero();
        Eigen::Vector3d last = Eigen::Vector3d::Zero();
    };

    int m_fade;
    std::array<LegJoints, 2> m_legs;
    std::array<Leg, 2> m_state;
    bool m_started = false;
};

} // namespace ms
