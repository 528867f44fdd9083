#pragma once

#include "humanoid/StickFigure.h"

#include <Eigen/Core>

#include <vector>

namespace ms {

// A scaled-orthographic camera around a figure in its body frame (x left, y up, z forward),
// with SketchCamera's yaw and pitch; the picture is the figure seen along -toward.
struct DrawingView
{
    double yaw = 0, pitch = 0;
    Eigen::Vector3d right = Eigen::Vector3d::Zero(), up = Eigen::Vector3d::Zero(),
                    toward = Eigen::Vector3d::Zero();

    static DrawingView at(double yaw, double pitch);
    // yaws views evenly around the figure at each pitch.
    static std::vector<DrawingView> ring(int yaws, const std::vector<double> &pitches);
};

// A pose as a sketch draws it: shoulders at the neck, hips at the pelvis, the head at a drawn
// head's centre (kDrawnHeadDistance heights along the neck-to-head direction), for a figure
// `height` tall (1: a body-frame pose; bodyHeight() of a pose in the world).
StickPose asDrawn(const StickPose &pose, double height = 1);

} // namespace ms
