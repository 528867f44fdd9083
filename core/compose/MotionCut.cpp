#include "compose/MotionCut.h"

#include <QCoreApplication>

namespace ms {

Result<Motion> cut(const Motion &motion, int first, int last)
{
    const QString name = motion.name().isEmpty()
                             ? QCoreApplication::translate("MotionCut", "the motion")
                             : motion.name();
    if (motion.frameCount() == 0)
        return Result<Motion>::failure(
            QCoreApplication::translate("MotionCut", "cannot cut %1: it has no frames").arg(name));
    if (first < 0 || last >= motion.frameCount() || first > last)
        return Result<Motion>::failure(
            QCoreApplication::translate("MotionCut",
                                        "cannot cut frames %1 to %2 of %3: it has frames 0 to %4")
                .arg(first)
                .arg(last)
                .arg(name)
                .arg(motion.frameCount() - 1));
    Motion out(motion.skeleton(), motion.fps(), 0);
    out.setName(motion.name());
    for (int f = first; f <= last; ++f)
        out.appendFrame(motion, f);
    return out;
}

} // namespace ms
