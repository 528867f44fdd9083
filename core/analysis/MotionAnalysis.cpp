#include "analysis/MotionAnalysis.h"

#include "analysis/BodyFrame.h"
#include "humanoid/HumanoidMap.h"
#include "motion/ForwardKinematics.h"

#include <algorithm>

namespace ms {

std::vector<StickPose> bodyFramePoses(const Motion &motion, const HumanoidMap &map,
                                      std::vector<float> *headings, JointPaths *paths)
{
    std::vector<StickPose> world;
    world.reserve(motion.frameCount());
    WorldPose pose;
    for (int f = 0; f < motion.frameCount(); ++f) {
        computeWorldPose(motion, f, pose);
        world.push_back(map.stickPose(pose.positions));
    }
    // One body height for the clip: the median over frames, since the trunk's pelvis-to-neck
    // length shrinks in a bow and a single frame may be such a pose.
    std::vector<double> heights;
    for (const StickPose &p : world)
        heights.push_back(bodyHeight(p));
    double height = 0;
    if (!heights.empty()) {
        std::nth_element(heights.begin(), heights.begin() + heights.size() / 2, heights.end());
        height = heights[heights.size() / 2];
    }
    if (paths)
        *paths = JointPaths::of(world, motion.fps(), height);
    std::vector<StickPose> body;
    body.reserve(world.size());
    for (const StickPose &p : world) {
        body.push_back(toBodyFrame(p, height));
        if (headings)
            headings->push_back(float(bodyHeading(p)));
    }
    return body;
}

Result<MotionSummary> analyzeMotion(const Motion &motion, const KeyframeParameters &parameters)
{
    const Result<HumanoidMap> map = HumanoidMap::detect(motion);
    if (!map)
        return Result<MotionSummary>::failure(map.error());
    MotionSummary summary;
    summary.name = motion.name();
    summary.frames = motion.frameCount();
    summary.fps = motion.fps();
    summary.skeletonSignature = motion.skeleton().signature();
    summary.humanoidMap = map->jointNames(motion.skeleton());
    std::vector<float> headings;
    const std::vector<StickPose> poses = bodyFramePoses(motion, *map, &headings, &summary.paths);
    summary.keyframes = extractKeyframes(poses, motion.fps(), parameters);
    for (int k : summary.keyframes) {
        summary.features.push_back(poseFeatures(poses[k]));
        summary.poses.push_back(poses[k]);
        summary.headings.push_back(headings[size_t(k)]);
    }
    return summary;
}

} // namespace ms
