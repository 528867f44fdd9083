#pragma once

#include "Result.h"
#include "compose/MotionSequence.h"
#include "graph/ClipLoader.h"
#include "graph/GraphNode.h"

#include <vector>

namespace ms {

// What one node makes of its inputs (one per input port, all present), through the core/compose
// operations. Besides the motion it carries where clips start and transitions lie, moved along
// through cuts, speed changes and nested concatenations, so that the timeline can mark the
// output's segments and blends.
Result<ComposedMotion> evaluateNode(const GraphNode &node,
                                    const std::vector<const ComposedMotion *> &inputs,
                                    const ClipLoader &loader);

} // namespace ms
