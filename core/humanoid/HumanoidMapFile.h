#pragma once

#include "Result.h"
#include "humanoid/HumanoidMap.h"

#include <QString>

namespace ms {

class Motion;

// A humanoid map made by hand, for a rig whose names and shape say too little or say it
// wrong (UTF-8 JSON):
//   {"format": "motionsketch-humanoid-map", "version": 1,
//    "joints": {"Pelvis": "bone_03", "LeftKnee": "leg_L_02", ...}}
// with the canonical joint names of StickFigure.h. The joints it names replace what detection
// found; where detection found nothing, it names all fifteen. Written by the window's joint
// mapping dialog beside the rig (Character::mapFileFor) and read whenever the rig is.
class HumanoidMapFile
{
public:
    static Result<HumanoidMap> read(const QString &path, const Motion &rig);
    // The map as the file's joints: every stick joint named.
    static Status write(const QString &path, const HumanoidMap &map, const Skeleton &skeleton);
};

} // namespace ms
