#pragma once

#include "humanoid/StickFigure.h"

#include <vector>

namespace ms {

// How keyframes are picked (DESIGN.md, "Keyframes"). The defaults were chosen on the Bandai
// Namco data; see benchmarks/bench_index for the figures they give.
struct KeyframeParameters
{
    double smoothingSeconds = 0.05; // Gaussian sigma of the joint-speed curve
    double minSpacing = 0.25;       // seconds: no two keyframes closer than this
    double maxSpacing = 1.0;        // seconds: steady motions still get a keyframe this often
    bool extremePoses = true;       // also keep the poses farthest from the clip's mean pose
};

// Keyframes of a clip from its body-frame poses (toBodyFrame, one per frame): the frames
// where the motion "says something" — minima of smoothed joint speed (holds, turning points
// of a gesture) and extreme poses — plus the first and last frame. Sorted, no duplicates.
std::vector<int> extractKeyframes(const std::vector<StickPose> &bodyPoses, double fps,
                                  const KeyframeParameters &parameters = {});

// The smoothed joint speed per frame, in body heights per second (for views and tests).
std::vector<double> jointSpeed(const std::vector<StickPose> &bodyPoses, double fps,
                               double smoothingSeconds);

} // namespace ms
