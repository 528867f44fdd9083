#pragma once

#include "humanoid/StickFigure.h"

#include <Eigen/Geometry>

namespace ms {

// A pose seen from the body: origin at the pelvis, x to the body's left, y world up, z the
// body's forward (horizontal, perpendicular to the hip line, or to the shoulder line where
// the hips have no width), lengths in body heights. Position, heading and size of the
// performer drop out, so poses compare across clips, rigs and views.
StickPose toBodyFrame(const StickPose &world, double bodyHeight);

// The body's forward direction in the world (horizontal unit vector), from the hip line or,
// where the hips have no width (a sketch), the shoulder line; +z when neither tells.
Eigen::Vector3d bodyForward(const StickPose &world);

// The body's heading: the angle of bodyForward about the vertical, from +z towards +x.
double bodyHeading(const StickPose &world);

// A body-frame pose as the body stands after turning by angle (radians, as bodyHeading
// counts) about the vertical through the pelvis: two keyframes of a motion, each in its own
// body frame, are put back into one frame by turning the second by the heading between them.
StickPose turned(const StickPose &bodyPose, double angle);
// One point turned so: angle -heading takes a world direction into the body frame of a body
// with that heading.
Eigen::Vector3d turned(const Eigen::Vector3d &point, double angle);

} // namespace ms
