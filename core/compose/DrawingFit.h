#pragma once

#include "compose/DrawnPose.h"
#include "humanoid/StickFigure.h"

#include <Eigen/Core>

#include <vector>

namespace ms {

// The camera from which a clip's poses look most like a storyboard's drawings of them: one
// orthographic view of the scene for all of them (a storyboard is drawn from one place; the
// body turns in front of it as the clip turns), each drawing scaled and moved onto its pose's
// picture as well as it goes, and each drawing read the way round its pose fits best where it
// does not say which limb is the left one. This is how a Warp knows where on its clip each
// drawn joint lies, and how the benchmark measures how far a delivered pose is from a drawing.
class DrawingFit
{
public:
    struct Key
    {
        DrawnPose drawing; // in the left/right reading that fits
        double scale = 0;  // drawing units (figure heights) per world unit
        // Mean distance of the weighted joints of the picture to the drawing's, in figure
        // heights, the drawing moved so that their weighted centroids meet.
        double error = 0;
    };

    // poses: world stick poses (HumanoidMap::stickPose), one per drawing. Drawings with no
    // weighted joint get a Key of error 0 and no say in the view.
    static DrawingFit best(const std::vector<StickPose> &poses,
                           const std::vector<DrawnPose> &drawings);
    // The same for each pose on its own: a camera per keyframe.
    static std::vector<DrawingFit> each(const std::vector<StickPose> &poses,
                                        const std::vector<DrawnPose> &drawings);

    Eigen::Vector2d project(const Eigen::Vector3d &p) const { return {p.dot(right), p.dot(up)}; }

    Eigen::Vector3d right = Eigen::Vector3d::UnitX(), up = Eigen::Vector3d::UnitY();
    Eigen::Vector3d toward = Eigen::Vector3d::UnitZ(); // from the figure to the camera
    double yaw = 0, pitch = 0;
    std::vector<Key> keys;
};

} // namespace ms
