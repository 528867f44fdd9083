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
    for (int f = 0; f < frames; ++f)
        sampleInto(motion, f / fps * motion.fps(), out, f);
    return out;
}

void sampleInto(const Motion &source, double frame, Motion &target, int targetFrame)
{
    const int last = source.frameCount() - 1;
    frame = std::clamp(frame, 0.0, double(last));
    const int a = std::min(static_cast<int>(std::floor(frame)), last);
    const int b = std::min(a + 1, last);
    const double t = frame - a;
    for (int j = 0; j < source.jointCount(); ++j) {
        target.translation(targetFrame, j) =
            (1.0 - t) * source.translation(a, j) + t * source.translation(b, j);
        target.rotation(targetFrame, j) = source.rotation(a, j).slerp(t, source.rotation(b, j));
    }
}

} // namespace ms
