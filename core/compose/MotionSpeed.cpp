#include "compose/MotionSpeed.h"

#include "motion/Resample.h"

#include <QCoreApplication>

#include <cmath>

namespace ms {

Result<Motion> speedChanged(const Motion &motion, double factor)
{
    // Beyond these a clip is a still frame or a frame-rate bomb, not a faster or slower take.
    constexpr double kSlowest = 1.0 / 64;
    constexpr double kFastest = 64;
    if (!std::isfinite(factor) || factor < kSlowest || factor > kFastest)
        return Result<Motion>::failure(
            QCoreApplication::translate("MotionSpeed", "a speed of %1x is outside %2x to %3x")
                .arg(factor)
                .arg(kSlowest)
                .arg(kFastest));
    const double frames = motion.duration() / factor * motion.fps() * motion.jointCount();
    if (frames > double(Motion::kMaxSamples))
        return Result<Motion>::failure(
            QCoreApplication::translate("MotionSpeed",
                                        "slowing \"%1\" down %2 times makes it too long")
                .arg(motion.name())
                .arg(1 / factor));
    Motion fast = motion;
    fast.setFps(motion.fps() * factor);
    return resampled(fast, motion.fps());
}

} // namespace ms
