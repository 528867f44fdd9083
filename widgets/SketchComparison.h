#pragma once

#include "sketch/Sketch.h"

#include <QString>

#include <optional>
#include <vector>

namespace ms {

// One storyboard keyframe set against the pose the search matched it with: what the 3D
// viewport's side-by-side mode shows. The reading's view (PoseLifter's LiftedPose yaw/pitch)
// is the camera the matched pose is seen from, so that drawing and pose can be compared.
struct SketchComparison
{
    std::vector<Stroke> strokes;
    // The figure as recognised or placed by the user (canvas pixels, y down); recognised
    // from the strokes when absent.
    std::optional<SketchJoints> joints;
    double yaw = 0, pitch = 0; // radians, SketchCamera's convention (0: the body's front)
    int frame = 0;             // the matched frame of the shown motion
    QString caption;           // "keyframe 2" or the like
};

} // namespace ms
