#pragma once

#include "Result.h"
#include "motion/Motion.h"

#include <QString>

namespace ms {

// Why two motions cannot be joined frame by frame (their joints differ), or empty when they
// share one skeleton: the same joint names in the same hierarchy.
QString skeletonMismatch(const Motion &a, const Motion &b);

// A cross-fade of `frames` frames from a into b: b is aligned to stand and face where a is when
// the fade starts, the last `frames` frames of a overlap the first `frames` of b, and the result
// has a.frameCount() + b.frameCount() - frames frames. Joint rotations are slerped with a
// smoothstep weight; the body's path is not faded as positions (which would drag the body back
// and forth between two paths) but as frame-to-frame steps on the ground, so the body keeps
// going at a speed between the two clips' and b's remaining frames carry on from where the fade
// left it. A foot that both clips have planted (else one the clip weighing more has planted) is
// held where it stands through the fade (the body moves back by its drift), and each foot planted
// over a run of frames is locked where the run began by bending its leg (two-bone IK, LegIk.h),
// until the contact ends, past the blend too while b keeps it planted, and then let go over a few
// frames: blends neither slide the feet nor jump. With frames == 0 it is a hard cut: b starts one
// step of a's last pace after a ends. b is resampled to a's frame rate when the two differ.
Result<Motion> blended(const Motion &a, const Motion &b, int frames);

// The weight of b at the i-th of `frames` blended frames: never 0 or 1 inside the fade, so no
// blended frame repeats a frame of either clip.
double blendWeight(int i, int frames);

} // namespace ms
