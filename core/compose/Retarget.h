#pragma once

#include "Result.h"
#include "humanoid/HumanoidMap.h"
#include "motion/Motion.h"

namespace ms {

// The source clip played by another humanoid rig. `target` gives the rig and, in its first
// frame, the pose its joints keep where the canonical figure says nothing (clavicles, spine
// curve, fingers, toes, twist along the bones); rest poses are no use for this since some rigs
// store them folded (Bandai). Per frame, the pelvis takes the source's body orientation, each
// canonical bone (spine, neck, upper and lower limbs) the source's world direction, hands and
// feet the source's change of orientation since its first frame, and the path is scaled by the
// ratio of leg lengths so the steps fit the new legs, heights measured from the floor the first
// frames stand on. Both first frames are taken to be comparable poses (standing, as clips start).
// Either rig not being a humanoid is an error saying which. targetMap, when given, is the
// target's map (a hand-made one) instead of the one detected.
Result<Motion> retargeted(const Motion &source, const Motion &target,
                          const HumanoidMap *targetMap = nullptr);

} // namespace ms
