#pragma once

#include "Result.h"
#include "motion/Motion.h"

#include <QString>

#include <vector>

namespace ms {

// Reads FBX, glTF/GLB, Collada, BVH and whatever else assimp knows. Each animation in the file
// becomes one Motion whose skeleton is the node hierarchy its channels drive; meshes are
// ignored. A file with a rig but no animation gives one frame in the rest pose, so that
// `info` can still describe it.
class AssimpImporter
{
public:
    static Result<std::vector<Motion>> readFile(const QString &path);
};

} // namespace ms
