#include "compose/TransitionCost.h"

#include "analysis/BodyFrame.h"
#include "compose/MotionAlign.h"
#include "motion/ForwardKinematics.h"

#include <QCoreApplication>

#include <cmath>

namespace ms {

namespace {

// Turning is counted as the speed it gives a point this far from the body's axis (a hand's
// reach), so a turn and a sidestep weigh alike.
constexpr double kTurnRadius = 0.25; // body heights

} // namespace

Result<BodyState> bodyStateAt(const Motion &motion, int frame)
{
    const PlacementReader placements(motion);
    if (!placements.humanoid())
        return Result<BodyState>::failure(
            QCoreApplication::translate("TransitionCost", "%1 is not a humanoid")
                .arg(motion.name()));
    if (frame < 0 || frame >= motion.frameCount() || motion.frameCount() < 2)
        return Result<BodyState>::failure(
            QCoreApplication::translate("TransitionCost", "%1 has no frame %2 to join at")
                .arg(motion.name())
                .arg(frame));
    // The step that arrives at `frame`, or the first step when nothing arrives there.
    const int from = frame > 0 ? frame - 1 : 0, to = frame > 0 ? frame : 1;
    const HumanoidMap &map = *placements.humanoid();
    const StickPose a = map.stickPose(worldPositions(motion, from));
    const StickPose b = map.stickPose(worldPositions(motion, to));
    const double height = bodyHeight(frame == from ? a : b);
    const StickPose bodyA = toBodyFrame(a, height), bodyB = toBodyFrame(b, height);

    BodyState state;
    state.pose = frame == from ? bodyA : bodyB;
    for (int j = 0; j < kStickJointCount; ++j)
        state.velocity[j] = (bodyB[j] - bodyA[j]) * motion.fps();
    const Placement step = placements.at(motion, from).stepTo(placements.at(motion, to));
    state.travel = step.position * motion.fps() / height;
    state.turnRate = step.heading * motion.fps();
    return state;
}

TransitionCost transitionCost(const BodyState &end, const BodyState &start)
{
    TransitionCost cost;
    for (int j = 0; j < kStickJointCount; ++j) {
        cost.pose += (end.pose[j] - start.pose[j]).norm();
        cost.velocity += (end.velocity[j] - start.velocity[j]).norm();
    }
    cost.pose /= kStickJointCount;
    cost.velocity = cost.velocity / kStickJointCount + (end.travel - start.travel).norm() +
                    kTurnRadius * std::abs(end.turnRate - start.turnRate);
    return cost;
}

} // namespace ms
