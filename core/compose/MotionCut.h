#pragma once

#include "Result.h"
#include "motion/Motion.h"

namespace ms {

// The frames first..last (both kept) of a motion, as a clip of its own: the matched span of a
// search result, or a Clip node's in/out range. A range outside the motion is refused with a
// message that names the motion's real extent, so the node that asked for it can show why.
Result<Motion> cut(const Motion &motion, int first, int last);

} // namespace ms
