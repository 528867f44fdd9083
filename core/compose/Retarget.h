#pragma once

#include "Result.h"
#include "humanoid/HumanoidMap.h"
#include "motion/Motion.h"

namespace ms {

// The source clip played by another humanoid rig. `target` gives the rig and, in its first
// frame, its reference pose (ReferencePose.h): the pose its joints keep where the canonical
// figure says nothing (clavicles, spine curve, fingers, toes, twist along the bones). Per frame,
// the pelvis takes the source's body orientation, each canonical bone (spine, neck, upper and
// lower limbs) the source's world direction, hands and feet the source's world orientation (with
// the offset between the rigs' hands that the two reference poses show once their forearms are
// aligned, so a T-posed rig and an arms-down clip agree), and the path is scaled by the ratio of
// leg lengths so the steps fit the new legs, heights measured from the floor the first frames
// stand on. Then each arm bends so that its hand reaches where the source's hand is about the
// chest, scaled by arm length (clamped to what the arm reaches), so hands that meet still meet.
// The source's first frame is its reference. Either rig not being a humanoid is an error saying
// which. targetMap, when given, is the target's map (a hand-made one) instead of the one detected.
Result<Motion> retargeted(const Motion &source, const Motion &target,
                          const HumanoidMap *targetMap = nullptr);

} // namespace ms
