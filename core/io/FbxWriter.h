#pragma once

#include "Result.h"
#include "motion/Motion.h"

#include <QString>

namespace ms {

// Writes the skeleton and its animation as a binary FBX 7.4 file, Y up, every frame keyed.
// Coordinates are written unchanged and declared as centimetres, FBX's native unit. Each Skeleton
// joint becomes one LimbNode bone, end sites included, so that bone counts survive a BVH -> FBX
// round trip. Written natively because the binary FBX that Debian's assimp writes cannot be read
// back by assimp or Blender.
Status writeFbx(const Motion &motion, const QString &path);

} // namespace ms
