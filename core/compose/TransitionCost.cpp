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

namespace {

// The state at a frame from the stick poses of the step that arrives there (from -> to; at
// frame 0 the first step).
BodyState stateOf(const Motion &motion, const PlacementReader &placements, int frame, int from,
                  int to, const StickPose &a, const StickPose &b)
{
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

QString notHumanoid(const Motion &motion)
{
    return QCoreApplication::translate("TransitionCost", "%1 is not a humanoid").arg(motion.name());
}

} // namespace

Result<BodyState> bodyStateAt(const Motion &motion, int frame)
{
    const PlacementReader placements(motion);
    if (!placements.humanoid())
        return Result<BodyState>::failure(notHumanoid(motion));
    if (frame < 0 || frame >= motion.frameCount() || motion.frameCount() < 2)
        return Result<BodyState>::failure(
            QCoreApplication::translate("TransitionCost", "%1 has no frame %2 to join at")
                .arg(motion.name())
                .arg(frame));
    // The step that arrives at `frame`, or the first step when nothing arrives there.
    const int from = frame > 0 ? frame - 1 : 0, to = frame > 0 ? frame : 1;
    const HumanoidMap &map = *placements.humanoid();
    return stateOf(motion, placements, frame, from, to, map.stickPose(worldPositions(motion, from)),
                   map.stickPose(worldPositions(motion, to)));
}

Result<std::vector<BodyState>> bodyStates(const Motion &motion)
{
    using R = Result<std::vector<BodyState>>;
    const PlacementReader placements(motion);
    if (!placements.humanoid())
        return R::failure(notHumanoid(motion));
    const int frames = motion.frameCount();
    if (frames < 2)
        return R::failure(QCoreApplication::translate("TransitionCost", "%1 has fewer than two "
                                                                        "frames")
                              .arg(motion.name()));
    std::vector<StickPose> sticks;
    sticks.reserve(size_t(frames));
    for (int f = 0; f < frames; ++f)
        sticks.push_back(placements.humanoid()->stickPose(worldPositions(motion, f)));
    std::vector<BodyState> states;
    states.reserve(size_t(frames));
    for (int f = 0; f < frames; ++f) {
        const int from = f > 0 ? f - 1 : 0, to = f > 0 ? f : 1;
        states.push_back(
            stateOf(motion, placements, f, from, to, sticks[size_t(from)], sticks[size_t(to)]));
    }
    return states;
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
