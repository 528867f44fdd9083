#pragma once

#include "Result.h"
#include "motion/Motion.h"

#include <QString>

namespace ms {

// How the file declares its space. The lengths are written as the motion has them, declared as
// that many centimetres (FBX's unit scale); with zUp the scene is turned to Z up, -Y front
// (3ds Max, Blender, Unreal), else it stays Y up, +Z front (Maya, MotionBuilder, Unity).
struct FbxSpace
{
    double centimetersPerUnit = 1.0;
    bool zUp = false;
};

// Writes the skeleton and its animation as a binary FBX 7.4 file, every frame keyed. Each Skeleton
// joint becomes one LimbNode bone, end sites included, so that bone counts survive a BVH -> FBX
// round trip. Written natively because the binary FBX that Debian's assimp writes cannot be read
// back by assimp or Blender.
Status writeFbx(const Motion &motion, const QString &path, const FbxSpace &space = {});

} // namespace ms
