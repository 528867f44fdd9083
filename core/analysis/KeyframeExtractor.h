#pragma once

#include "humanoid/StickFigure.h"

#include <vector>

namespace ms {

// How keyframes are picked (DESIGN.md, "Keyframes"). The defaults were chosen with
// benchmarks/bench_retrieval (leave-one-out on the Bandai Namco data; keyframes per clip,
// all-class P@10, mAP): spacing 0.25-1.0 s, sigma 0.05 s: 10.1, 0.667, 0.471; 0.15-1.0 s:
// 11.7, 0.666, 0.471; 0.25-0.75 s: 11.0, 0.663, 0.467; 0.35-1.5 s: 8.4, 0.652, 0.459;
// sigma 0.1 s: 10.1, 0.662, 0.468. Retrieval is flat around the defaults, and fewer
// keyframes search faster.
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
