#include "compose/MotionSequence.h"

#include "compose/MotionBlend.h"

#include <QCoreApplication>

namespace ms {

Result<ComposedMotion> concatenated(const std::vector<Motion> &clips,
                                    const std::vector<int> &blendFrames)
{
    using R = Result<ComposedMotion>;
    if (clips.empty())
        return R::failure(
            QCoreApplication::translate("MotionSequence", "nothing to concatenate: no clips"));
    if (blendFrames.size() + 1 != clips.size())
        return R::failure(
            QCoreApplication::translate("MotionSequence", "%1 clips need %2 transitions, not %3")
                .arg(clips.size())
                .arg(clips.size() - 1)
                .arg(blendFrames.size()));
    ComposedMotion composed;
    composed.motion = clips.front();
    composed.clipStarts.push_back(0);
    // Frames of the previous clip that the previous blend has not used.
    int unblended = clips.front().frameCount();
    for (size_t i = 1; i < clips.size(); ++i) {
        const int frames = blendFrames[i - 1];
        if (frames > unblended)
            return R::failure(
                QCoreApplication::translate(
                    "MotionSequence",
                    "the blend into clip %1 needs %2 frames but clip %3 has only %4 left after its "
                    "own blend in")
                    .arg(i + 1)
                    .arg(frames)
                    .arg(i)
                    .arg(unblended));
        const Result<Motion> joined = blended(composed.motion, clips[i], frames);
        if (!joined)
            return R::failure(QCoreApplication::translate("MotionSequence", "clip %1: %2")
                                  .arg(i + 1)
                                  .arg(joined.error()));
        const int start = composed.motion.frameCount() - frames;
        composed.transitions.push_back({start, frames});
        composed.clipStarts.push_back(start);
        const int added = joined->frameCount() - composed.motion.frameCount() + frames;
        composed.motion = *joined;
        unblended = added - frames;
    }
    return composed;
}

} // namespace ms
