#include "compose/TransitionQuality.h"

#include "compose/FootContact.h"
#include "compose/MotionAlign.h"
#include "compose/MotionBlend.h"
#include "humanoid/HumanoidMap.h"
#include "motion/ForwardKinematics.h"
#include "motion/Resample.h"

#include <algorithm>
#include <limits>

namespace ms {

namespace {

// The joints that are the body: the body root and everything below it. A rig's helper above the
// pelvis (Bandai's "joint_Root" at the world origin) is not seen and need not follow the body
// when a clip is moved, so its leaps are no jumps.
std::vector<int> bodyJoints(const Motion &motion)
{
    const int root = PlacementReader(motion).bodyRoot();
    std::vector<bool> inBody(motion.jointCount(), false);
    std::vector<int> joints;
    for (int j = 0; j < motion.jointCount(); ++j) {
        const int parent = motion.skeleton().joint(j).parent;
        inBody[j] = j == root || (parent >= 0 && inBody[parent]);
        if (inBody[j])
            joints.push_back(j);
    }
    return joints;
}

} // namespace

std::vector<double> largestSteps(const Motion &motion)
{
    const std::vector<int> body = bodyJoints(motion);
    std::vector<double> steps(size_t(std::max(0, motion.frameCount() - 1)), 0.0);
    std::vector<Eigen::Vector3d> previous;
    for (int f = 0; f < motion.frameCount(); ++f) {
        std::vector<Eigen::Vector3d> now = worldPositions(motion, f);
        if (f > 0)
            for (const int j : body)
                steps[size_t(f - 1)] =
                    std::max(steps[size_t(f - 1)], (now[j] - previous[j]).norm());
        previous = std::move(now);
    }
    return steps;
}

double largestStep(const Motion &motion)
{
    const std::vector<double> steps = largestSteps(motion);
    return steps.empty() ? 0.0 : *std::max_element(steps.begin(), steps.end());
}

TransitionQuality measureTransition(const Motion &motion, int first, int last)
{
    TransitionQuality q;
    q.first = std::max(first, 0);
    q.last = std::min(last, motion.frameCount() - 1);
    if (q.last <= q.first)
        return q;

    std::vector<std::vector<Eigen::Vector3d>> positions;
    for (int f = 0; f < motion.frameCount(); ++f)
        positions.push_back(worldPositions(motion, f));
    const std::vector<int> body = bodyJoints(motion);
    for (int f = q.first + 1; f <= q.last; ++f) {
        for (const int j : body) {
            const double step = (positions[f][j] - positions[f - 1][j]).norm();
            if (step > q.largestJump) {
                q.largestJump = step;
                q.jumpFrame = f;
            }
        }
    }

    const Result<HumanoidMap> map = HumanoidMap::detect(motion);
    if (!map)
        return q;
    const std::array<int, 2> feet = FootContact::ankles(*map);
    double ground = std::numeric_limits<double>::max();
    for (const auto &p : positions)
        for (const int foot : feet)
            ground = std::min(ground, p[foot].y());
    const FootContact contact(ground, bodyHeight(map->stickPose(positions[q.first])), motion.fps());
    for (int f = q.first + 1; f <= q.last; ++f) {
        for (const int foot : feet) {
            const Eigen::Vector3d &a = positions[f - 1][foot];
            const Eigen::Vector3d &b = positions[f][foot];
            if (!contact.planted(a, b))
                continue;
            ++q.contactSteps;
            q.footSliding += Eigen::Vector2d(b.x() - a.x(), b.z() - a.z()).norm();
        }
    }
    q.footSlidingPerFrame = q.footSliding / (q.last - q.first);
    return q;
}

std::vector<TransitionQuality> transitionQuality(const ComposedMotion &composed)
{
    std::vector<TransitionQuality> result;
    for (const Transition &t : composed.transitions)
        result.push_back(measureTransition(composed.motion, t.start - 1, t.start + t.length));
    return result;
}

int shortestContinuousBlend(const Motion &a, const Motion &source, int longest, int shortest)
{
    const Motion b = source.fps() == a.fps() ? source : resampled(source, a.fps());
    const double own = std::max(largestStep(a), largestStep(b));
    longest = std::min({longest, a.frameCount(), b.frameCount()});
    for (int frames = std::max(shortest, 1); frames <= longest; ++frames) {
        const Result<Motion> joined = blended(a, b, frames);
        if (!joined)
            return -1;
        const int start = a.frameCount() - frames;
        if (measureTransition(*joined, start - 1, start + frames).largestJump <= own)
            return frames;
    }
    return -1;
}

} // namespace ms
