#pragma once

#include "humanoid/HumanoidMap.h"
#include "motion/Motion.h"

#include <Eigen/Core>

#include <array>
#include <functional>
#include <vector>

namespace ms {

// Keeps the feet a clip plants planted once the clip has been bent towards a drawing
// (PoseWarp), over the frames first..last the bend reaches. A planted run holds its foot where
// the bent motion has it at the run's keys, gliding from one key's place to the next (two drawn
// stances of one planted foot differ), or at its heaviest frame when it holds no key. A drawing
// that moves a planted foot against the body moves the body instead: the root is shifted along
// the floor by the grounded feet's mean drift, smoothed over time so the body never jerks, and
// the legs bend (IK, the smallest change of the leg as bent) for what is left. In the air a foot
// moves with the body as the clip moves it, carrying a correction that turns smoothly from the
// one it left the ground with to the one it lands with, so the swing absorbs the difference.
// About each key the legs are left as the drawing bent them, the hold turning to them slowly
// enough for the clip's speed: the keys are what the animator drew. (Holding a foot by the
// leg alone, fading in and out beside each run, stretched the legs out of reach as the drift
// grew and made the knees snap: the fastest joint of a bent composition was 27% faster than the
// unbent one's, now 7-11%.)
class FootHold
{
public:
    // weight(f): how much the bend changes frame f of the clip.
    static void hold(Motion &bent, const Motion &clip, const HumanoidMap &map,
                     const std::vector<int> &keys, const std::function<double(int)> &weight,
                     int first, int last);
    // The same given what the caller already knows of the clip: the way each knee bends
    // (kneeBendsOf) and its fastest step (largestStep).
    static void hold(Motion &bent, const Motion &clip, const HumanoidMap &map,
                     const std::vector<int> &keys, const std::function<double(int)> &weight,
                     int first, int last, const std::array<Eigen::Vector3d, 2> &kneeBends,
                     double peak);

    // The hold fades in and out over this at the ends of the bend (where the bend fades to
    // nothing; not where it runs off the clip's end).
    static constexpr double kEdgeSeconds = 0.12;
    // A foot that leaves the ground with no later hold near lets its correction go over this.
    static constexpr double kReleaseSeconds = 0.25;
    // The share of the clip's fastest joint speed at which a foot may go to or from its hold
    // at the warp's ends.
    static constexpr double kFadeSpeedShare = 0.5;
    // A hold moves a foot this far from where the bend has it (in leg lengths) as it is asked,
    // further ever less, and never beyond the most.
    static constexpr double kFreeCorrection = 0.2;
    static constexpr double kMostCorrection = 0.4;
    // A leg whose foot comes within this share of its length of the hip is folded: the hold
    // lets go of it, fully at this, not at all at three times this, and over this time at least.
    static constexpr double kFolded = 0.15;
    static constexpr double kFoldSmoothingSeconds = 0.1;
    // The body's shift is smoothed by a Gaussian of this deviation.
    static constexpr double kShiftSmoothingSeconds = 0.15;
};

} // namespace ms
