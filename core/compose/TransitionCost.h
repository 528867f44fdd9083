#pragma once

#include "Result.h"
#include "humanoid/StickFigure.h"
#include "motion/Motion.h"

#include <Eigen/Core>

#include <vector>

namespace ms {

// How a body is moving at one frame, as the body sees it (BodyFrame.h): lengths in body
// heights, so that clips of different rigs and performers compare.
struct BodyState
{
    StickPose pose;         // body-frame joint positions
    StickPose velocity;     // their change, body heights per second
    Eigen::Vector3d travel; // the body's ground velocity in its own frame (x left, z ahead)
    double turnRate = 0;    // radians per second about world up
};

// The state at a frame, its velocities from that frame's step out of the previous one (or,
// at frame 0, into the next). A motion without a humanoid shape has none.
Result<BodyState> bodyStateAt(const Motion &motion, int frame);
// The same for every frame, the motion's joints placed once per frame.
Result<std::vector<BodyState>> bodyStates(const Motion &motion);

// What a junction from a body in state `end` to one in state `start` costs: the mean
// distance between their joints (body heights) and the mean difference of their velocities
// (body heights per second, travel and turning included), each alone so that a report can
// show them; total() weighs velocity by the time a mismatch has to show.
struct TransitionCost
{
    double pose = 0;
    double velocity = 0;
    // A velocity mismatch counted as the pose mismatch it makes in this many seconds: a
    // short blend's worth.
    static constexpr double kVelocitySeconds = 0.1;
    double total() const { return pose + kVelocitySeconds * velocity; }
};

TransitionCost transitionCost(const BodyState &end, const BodyState &start);

} // namespace ms
