#pragma once

#include "humanoid/HumanoidMap.h"
#include "motion/Motion.h"

#include <Eigen/Core>

#include <array>
#include <vector>

namespace ms {

// When a foot is planted: its ankle near the lowest ankle height of the motion and moving
// slowly. Heel-strike to toe-off stays under both on walks of the Bandai and CMU data. The one
// definition that the blend's foot locking and the transition measures share.
class FootContact
{
public:
    // Thresholds for a motion whose ankles get no lower than `ground`, of a body `height` long
    // (bodyHeight()), played at `fps`.
    FootContact(double ground, double height, double fps);

    // Whether an ankle stepping from `from` to `to` in one frame is planted.
    bool planted(const Eigen::Vector3d &from, const Eigen::Vector3d &to) const;

    // Per foot (left, right) and frame, whether the ankle is planted in the step into that
    // frame (at frame 0, the step out of it). Both empty for a motion with no humanoid shape
    // or fewer than two frames.
    static std::array<std::vector<bool>, 2> plantedFeet(const Motion &motion);

    // The ankle joints of a humanoid, left then right.
    static std::array<int, 2> ankles(const HumanoidMap &map);

    // In body heights and body heights per second, so they mean the same on every rig and rate.
    static constexpr double kHeight = 0.05;
    static constexpr double kSpeed = 0.5;

private:
    double m_maxHeight = 0;
    double m_maxStep = 0;
};

} // namespace ms
