#pragma once

#include "motion/Motion.h"

namespace ms {

// The same motion at another frame rate: translations interpolated linearly, rotations by
// slerp along the shorter arc. The duration is kept; the last source frame is always sampled.
Motion resampled(const Motion &motion, double fps);

// Frame `frame` of target made from the source at a fractional frame (clamped to the source's
// frames), interpolated as resampled() does. Both have the same skeleton.
void sampleInto(const Motion &source, double frame, Motion &target, int targetFrame);

} // namespace ms
