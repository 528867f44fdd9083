#pragma once

#include "motion/Motion.h"

namespace ms {

// Where the exported motion travels: as captured; from the origin, facing forward (+Z); or on
// the spot, the hips' horizontal path taken out (Mixamo's "In Place"), for game engines that
// move the character themselves.
enum class RootMotion { Keep, Origin, InPlace };

// The motion moved so that its first frame stands at the origin facing +Z, turns and heights
// untouched (a humanoid stands where its pelvis is and faces where its hips do).
Motion startingAtOrigin(const Motion &motion);

// The motion from the origin with the body's horizontal travel taken out of every frame: the
// pelvis stays above the origin while the motion turns, bobs and sways as it did. With
// onRootBone the travel is kept on a root joint at the floor (the root joint the rig has above
// its hips, or a new one called "root" where the hips are the root), as engines that extract
// root motion expect; the hips then move only relative to it.
Motion inPlace(const Motion &motion, bool onRootBone = false);

Motion withRootMotion(const Motion &motion, RootMotion root, bool onRootBone = false);

} // namespace ms
