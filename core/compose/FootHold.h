#pragma once

#include "humanoid/HumanoidMap.h"
#include "motion/Motion.h"

#include <functional>

namespace ms {

// Keeps the feet a clip plants planted once the clip has been bent towards a drawing
// (PoseWarp), over the frames first..last the bend reaches. Each planted run holds its foot
// where the bent motion has it at the run's heaviest frame (the key itself when the run holds
// one, so a drawn stance is kept). A drawing that moves a planted foot against the body moves
// the body instead: the root is shifted along the floor by the grounded feet's mean drift,
// smoothed over time so the body never jerks, and the legs bend (IK, the knee kept on the side
// it bends to) for what is left. In the air a foot moves with the body as the clip moves it,
// carrying a correction that turns smoothly from the one it left the ground with to the one it
// lands with, so the swing absorbs the difference. (Holding a foot by the leg alone, fading in
// and out beside each run, stretched the legs out of reach as the drift grew and made the
// knees snap: the fastest joint of a bent composition was 27% faster than the unbent one's,
// now 7-11%.)
class FootHold
{
public:
    // weight(f): how much the bend changes frame f of the clip.
    static void hold(Motion &bent, const Motion &clip, const HumanoidMap &map,
                     const std::function<double(int)> &weight, int first, int last);

    // The hold fades in and out over this at the ends of the bend (where the bend fades to
    // nothing; not where it runs off the clip's end).
    static constexpr double kEdgeSeconds = 0.12;
    // A foot that leaves the ground with no later hold near lets its correction go over this.
    static constexpr double kReleaseSeconds = 0.25;
    // The body's shift is smoothed by a Gaussian of this deviation.
    static constexpr double kShiftSmoothingSeconds = 0.15;
};

} // namespace ms
