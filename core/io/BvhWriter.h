#pragma once

#include "Result.h"
#include "motion/Motion.h"

#include <QString>

namespace ms {

// Writes BVH, which assimp cannot export. Rotation channels are Zrotation Xrotation Yrotation
// (what MotionBuilder and the CMU conversions write); position channels go on the root and on
// every joint whose translation is animated, so nothing a source file moved is lost.
class BvhWriter
{
public:
    static QByteArray write(const Motion &motion);
    // Atomic: an existing file is replaced only once the new one is complete.
    static Status writeFile(const Motion &motion, const QString &path);
};

} // namespace ms
