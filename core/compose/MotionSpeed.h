#pragma once

#include "Result.h"
#include "motion/Motion.h"

namespace ms {

// The clip played `factor` times as fast (2: twice as fast, half as long) at its own frame
// rate: frames in between the source's are slerped (Resample.h). At factor 2 the new frame i
// is the source's frame 2i.
Result<Motion> speedChanged(const Motion &motion, double factor);

} // namespace ms
