#pragma once

#include "compose/DrawnPose.h"
#include "humanoid/StickFigure.h"

#include <vector>

namespace ms::test {

// Body-frame poses made by hand for the sketch tests (standing, walking, T-pose, punch, kick,
// squat, ...), with the Bandai Namco mean bone lengths so that they add up to a body height of
// 1 and limbs drawn straight have their middle joints where the recogniser's proportions put
// them. x is the figure's left, y up, z forward.
struct NamedPose
{
    const char *name;
    StickPose pose;
};

std::vector<NamedPose> madePoses();

// A world pose drawn exactly, as the synthesiser projects it from a camera at yaw and pitch,
// every joint a drawing has read off the strokes (KeyframeReading::drawnPose), left and right
// known or not.
DrawnPose drawnExactly(const StickPose &world, double yaw, double pitch, bool sidesKnown);

} // namespace ms::test
