#pragma once

#include "Result.h"
#include "motion/Motion.h"

#include <QStringList>

#include <vector>

namespace ms {

// Where two clips meet in a composed motion: the blended frames [start, start + length), or,
// for a hard cut (length 0), the cut between frames start - 1 and start.
struct Transition
{
    int start = 0;
    int length = 0;
};

// Where a sketched keyframe's pose plays: the output frame, and which keyframe of the sketch
// it is (from 0; -1 when the Warp that placed it was not told).
struct PlacedKeyframe
{
    int frame = 0;
    int keyframe = -1;
    bool operator==(const PlacedKeyframe &) const = default;
};

// A sequence of clips played as one motion, with what the timeline needs to mark it.
struct ComposedMotion
{
    Motion motion;
    std::vector<int> clipStarts;         // the output frame where each clip's first frame plays
    std::vector<Transition> transitions; // between clip i and clip i + 1
    // Where each sketched keyframe's pose plays (Warp nodes place them), in the order the graph
    // plays them.
    std::vector<PlacedKeyframe> keyFrames;
    // The frame of the source file that frame 0 plays, while the motion is one clip's frames as
    // they are (a Clip, cut or mirrored); -1 once retimed or joined.
    int sourceFrame = -1;
    // The largest turn of a joint a Warp made to follow the drawn poses, in degrees.
    double poseChange = 0;
    // The frames a Route added by walking on along the motion's own cycle to the route's end,
    // from output frame start (length 0: none).
    Transition walkedOn;
    // What the composition could not do as asked (a keyframe the speed bound kept off its time).
    QStringList notes;
};

// The clips one after another, each aligned to where the previous one ends, joined by blends
// of blendFrames[i] frames between clip i and clip i + 1 (0: a hard cut). Clips must share one
// skeleton (retarget first); a blend may not reach into the previous one's frames.
Result<ComposedMotion> concatenated(const std::vector<Motion> &clips,
                                    const std::vector<int> &blendFrames);

} // namespace ms
