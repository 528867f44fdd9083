#pragma once

#include "Result.h"
#include "motion/Motion.h"

#include <QString>

namespace ms {

// glTF 2.0 through assimp's exporter: .glb (binary) or .gltf (JSON with an embedded buffer).
// The joints become nodes driven by one animation, keyed at every frame.
class GltfExporter
{
public:
    static Status writeFile(const Motion &motion, const QString &path);
};

} // namespace ms
