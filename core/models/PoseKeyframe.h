#pragma once

#include "Result.h"
#include "models/FrameReference.h"
#include "sketch/Sketch.h"

#include <QSizeF>

namespace ms {

class MotionDatabase;

// Query by example: a clip's pose turned into a storyboard keyframe. The pose is seen from
// the side that shows it best (as Motion Belts draw it), drawn as clean strokes (left limbs
// with the left-limb pen) and its joints placed where the projection puts them, so the search
// reads exactly that pose and the animator can edit it like any drawing.
class PoseKeyframe
{
public:
    // The yaw (radians, SketchCamera's convention) from which a body-frame pose shows most of
    // itself: the view in which its limbs spread the most.
    static double bestView(const StickPose &bodyPose);

    // The keyframe of a body-frame pose on a canvas of the given size (time left at 0).
    static SketchKeyframe fromPose(const StickPose &bodyPose, const QSizeF &canvas);

    // The body-frame pose of a referenced frame: the database's own pose when the frame is one
    // of the clip's keyframes there, else read from the motion file.
    static Result<StickPose> poseOf(const FrameReference &reference,
                                    const MotionDatabase *database = nullptr);
};

} // namespace ms
