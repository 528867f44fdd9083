#pragma once

#include "Result.h"
#include "compose/MotionSequence.h"
#include "compose/TransitionCost.h"
#include "motion/Motion.h"

#include <optional>
#include <utility>
#include <vector>

namespace ms {

// Walking on for as far as a route goes: a locomotion clip's own cycle played again and again.
// It is a motion graph over the clip's frames (Kovar, Gleicher & Pighin 2002): the clip may jump
// back from frame `to` to an earlier frame `from` whose pose and velocity match it (the body in
// its own frame, travel and turning included: TransitionCost), so that between them lies one
// whole cycle of its steps. Each repetition stands where the one before it ends, and the little
// the two poses still differ is spread over the frames about each jump as a displacement of
// the joints' turns (Lee & Shin 1999), half before and half after. A cross-fade would do worse:
// its foot lock (MotionBlend) goes on from step to step through a whole walk, and its releases
// made joints up to twice as fast as the clip's fastest on dataset 1's walks.
class WalkCycle
{
public:
    // Play the clip up to `to`, then go on from `from` (from < to).
    struct Cycle
    {
        int from = 0, to = 0;
        TransitionCost cost;
        double metres = 0; // how far one cycle travels
    };
    // The best-matching cycle of the clip that travels, lasts
    // kShortestSeconds..kLongestSeconds and costs at most kMostCost, within one of the spans of
    // frames (first, last; last -1: the clip's last frame); none when the clip stands still or has
    // no such cycle. (Frame 0 has no step into it to match.)
    using Span = std::pair<int, int>;
    static std::optional<Cycle> find(const Motion &clip,
                                     const std::vector<Span> &spans = {{0, -1}});

    // The clip with the cycle played `times` more times after its first pass: frames up to
    // cycle.to stay where they are, the rest come `times` cycles later.
    static Result<Motion> repeated(const Motion &clip, const Cycle &cycle, int times);
    // How many more cycles make the clip travel at least `metres` further.
    static int timesFor(const Cycle &cycle, double metres);

    static constexpr double kShortestSeconds = 0.5; // a run's two steps
    static constexpr double kLongestSeconds = 2.5;  // a slow walk's
    // A cycle must travel at least this far, or the clip is not going anywhere.
    static constexpr double kLeastMetres = 0.3;
    // A jump back costing more would show (TransitionCost::total(); dataset 1's walks and runs
    // have cycles of 0.01 to 0.09, its two shortest clips none under 0.16).
    static constexpr double kMostCost = 0.1;
    // The pose's jump at each cut is spread over this much either side of it.
    static constexpr double kSpreadSeconds = 0.2;
};

} // namespace ms
