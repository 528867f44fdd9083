#pragma once

#include "Result.h"

#include <QString>

namespace ms {

// The binary glTF (GLB) container checked before assimp reads it: assimp 5.2.5 allocates and
// clears whatever length a chunk header claims, so a 10 KB file whose JSON chunk claims 2 GB
// costs a minute and gigabytes before it fails (found by fuzz_assimp). The header, the total
// length and every chunk must fit in the file. Files that do not start with the GLB magic pass:
// they are not this container's to judge.
Status checkGlbContainer(const QString &path);

} // namespace ms
