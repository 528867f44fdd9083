#include "motion/Resample.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ms {

Motion resampled(const Motion &motion, double fps)
{
    if (fps <= 0)
        throw std::invalid_argument("resampled: frame rate must be positive");
    if (motion.frameCount() <= 1) {
        Motion copy = motion;
        copy.setFps(fps);
        return copy;
    }
    const double duration = motion.duration();
    const int frames = static_cast<int>(std::floor(duration * fps + 1e-6)) + 1;
    Motion out(motion.skeleton(), fps, frames);
    out.setName(motion.name());
    const int last = motion.frameCount() - 1;
    for (int f = 0; f < frames; ++f) {
        const double source = std::min(f / fps * motion.fps(), double(last));
        const int a = std::min(static_cast<int>(std::floor(source)), last);
        const int b = std::min(a + 1, last);
        const double t = source - a;
        for (int j = 0; j < motion.jointCount(); ++j) {
            out.translation(f, j) =
                (1.0 - t) * motion.translation(a, j) + t * motion.translation(b, j);
            out.rotation(f, j) = motion.rotation(a, j).slerp(t, motion.rotation(b, j));
        }
    }
    return out;
}

} // namespace ms
