#pragma once

#include "Result.h"
#include "analysis/JointPaths.h"
#include "analysis/KeyframeExtractor.h"
#include "analysis/PoseFeatures.h"
#include "motion/Motion.h"

#include <QStringList>

#include <vector>

namespace ms {

// What the database keeps of one motion: its keyframes and their raw (unnormalised) pose
// features, plus what identifies the rig.
struct MotionSummary
{
    QString name;
    int frames = 0;
    double fps = 0;
    QString skeletonSignature;
    QStringList humanoidMap; // skeleton joint names in StickJoint order
    std::vector<int> keyframes;
    std::vector<FeatureVector> features; // one per keyframe
    // The body-frame pose at each keyframe: the examples a sketch is lifted against.
    std::vector<StickPose> poses;
    // The body's heading in the scene at each keyframe (radians about the vertical, from +z
    // towards +x): what the body frame takes out, and what a storyboard drawn from one camera
    // still shows, as a figure turning from drawing to drawing.
    std::vector<float> headings;
    // Where the hands, feet and pelvis go between the keyframes: what a drawn trail is
    // compared with.
    JointPaths paths;
};

// Maps the motion onto the stick figure, extracts its keyframes and their features. Fails
// with the humanoid map's reason for skeletons that are not bodies.
Result<MotionSummary> analyzeMotion(const Motion &motion,
                                    const KeyframeParameters &parameters = {});

// Body-frame stick poses of every frame of a mapped motion; with headings, each frame's
// heading (as MotionSummary::headings has it) is appended there; with paths, the trail joints'
// paths through the scene are kept there.
std::vector<StickPose> bodyFramePoses(const Motion &motion, const class HumanoidMap &map,
                                      std::vector<float> *headings = nullptr,
                                      JointPaths *paths = nullptr);

} // namespace ms
