#pragma once

#include "Result.h"

#include <QJsonObject>
#include <QString>

namespace ms {

// What a file must pass before assimp 5.2.5 reads it, for the failures of that version that
// cost far more than a message (found by fuzz_assimp):
//  - content that is not what its name says: when the importer for the suffix declines,
//    assimp tries every importer it has on the bytes, and some of them read past their
//    buffers (a 48-byte ".glb" overran in one); so a .glb must start with the GLB magic, a
//    .gltf be a JSON object, an .fbx say FBX and a .dae say COLLADA near its start;
//  - a binary glTF (GLB) whose chunk claims more bytes than the file has: assimp allocates and
//    clears the claimed length (a 10 KB file claiming 2 GB took a minute and gigabytes);
//  - a skin without inverseBindMatrices (optional in glTF 2.0, identity then): assimp
//    dereferences the missing accessor and the process dies.
//  - structure nested thousands of levels deep (Collada elements, FBX blocks, a glTF chain of
//    children): assimp recurses once a level and overflows the stack (NestingDepth).
// The GLB header, total length and every chunk must fit in the file; the JSON (a .gltf file
// or a GLB's JSON chunk) must parse and have no such skin. Returns that JSON, for what assimp
// does not pass on (how each animation channel interpolates); empty for other formats.
Result<QJsonObject> precheckForAssimp(const QString &path);

} // namespace ms
