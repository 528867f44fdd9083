#pragma once

#include "Result.h"
#include "compose/DrawingFit.h"
#include "compose/DrawnPose.h"
#include "humanoid/HumanoidMap.h"
#include "motion/Motion.h"

#include <QStringList>

#include <numbers>
#include <vector>

namespace ms {

// A clip bent towards the poses a storyboard draws (issue 22; Witkin & Popović 1995, "Motion
// Warping"). At each keyframe the joints are turned, on the clip's own skeleton and bone
// lengths, until they show where the drawing has them from the one view that explains the
// drawings best (DrawingFit), each bone keeping the depth side the clip gives it (a drawing
// says nothing about depth). The rotations this takes are offsets in each joint's parent
// frame, spread over the frames about the keys by a smooth curve through them that fades to
// nothing within each key's reach (kReachSeconds, longer for a large change on a slow clip, so
// that the fade never moves a joint faster than half the clip's own fastest), so the motion
// keeps its own detail and a frame far from every key is the clip's. The root is lowered or raised
// with the supporting leg, knees never bend backwards between the keys, and feet the clip has
// planted are kept where they land (FootHold).
class PoseWarp
{
public:
    struct Warped
    {
        Motion motion;
        double largestChange = 0; // degrees: the largest turn of a joint at a keyframe
        DrawingFit fit;           // the clip's poses at the keys against the drawings, before
    };

    // keys: strictly increasing frames of `clip`; drawings: one per key (those with nothing
    // drawn are not followed). follow: 0 the clip as captured .. 1 the drawn pose.
    static Result<Warped> warped(const Motion &clip, const HumanoidMap &map,
                                 const std::vector<int> &keys,
                                 const std::vector<DrawnPose> &drawings, double follow);
    // The same with a follow of its own for each key (how a Warp gives way where following a
    // drawing fully would move a joint faster than the clip ever does).
    static Result<Warped> warped(const Motion &clip, const HumanoidMap &map,
                                 const std::vector<int> &keys,
                                 const std::vector<DrawnPose> &drawings,
                                 const std::vector<double> &follows);

    // How far about a key its change reaches at least, and at most; keys closer than their
    // reaches carry the change from one to the next rather than fade out in between.
    static constexpr double kReachSeconds = 0.5;
    static constexpr double kLongestReachSeconds = 2.0;
    // A key is bent as seen from its own best view when that leaves less than this share of
    // what the segment's one view leaves (a storyboard that cuts to another camera).
    static constexpr double kOwnViewGain = 0.5;
    // The share of the clip's own fastest joint speed that a fade may add.
    static constexpr double kFadeSpeedShare = 0.5;

    // A limb drawn too straight for its middle joint to be read turns about the line from its
    // root to its end until its bend shows as the drawing has it, but no further than this
    // (radians): about as far as a hip or shoulder turns the limb in and out, so that a knee
    // does not end up pointing sideways.
    static constexpr double kMostSwivel = 60 * std::numbers::pi / 180;

    // Below this bend (radians) a knee the warp straightens eases towards straight rather than
    // bending backwards.
    static constexpr double kLeastBend = 3 * std::numbers::pi / 180;

    // Each key's weight at frame f: a C1 curve through 1 at the key and 0 at the other keys,
    // falling to 0 reaches[i] frames before key i and after it, unless the next key is within
    // both keys' reaches. Linear in the keys' values, so every joint's offsets share it.
    static std::vector<double> keyWeights(const std::vector<int> &keys,
                                          const std::vector<double> &reaches, double f);
};

} // namespace ms
