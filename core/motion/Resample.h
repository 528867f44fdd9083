#pragma once

#include "motion/Motion.h"

namespace ms {

// The same motion at another frame rate: translations interpolated linearly, rotations by
// slerp along the shorter arc. The duration is kept; the last source frame is always sampled.
Motion resampled(const Motion &motion, double fps);

} // namespace ms
