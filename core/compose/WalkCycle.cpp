#include "compose/WalkCycle.h"

#include "compose/MotionCut.h"
#include "compose/RouteBend.h"

#include <QCoreApplication>

#include <Eigen/Geometry>

#include <cmath>

namespace ms {

std::optional<WalkCycle::Cycle> WalkCycle::find(const Motion &clip, int after)
{
    const Result<std::vector<BodyState>> states = bodyStates(clip);
    if (!states)
        return std::nullopt;
    const std::vector<double> along = RouteBend::travelled(clip);
    const int frames = clip.frameCount();
    const int shortest = std::max(2, int(std::lround(kShortestSeconds * clip.fps())));
    const int longest = int(std::lround(kLongestSeconds * clip.fps()));
    std::optional<Cycle> best;
    for (int from = std::max(1, after); from + shortest < frames; ++from)
        for (int to = from + shortest; to <= from + longest && to < frames; ++to) {
            const double metres = along[size_t(to)] - along[size_t(from)];
            if (metres < kLeastMetres)
                continue;
            const TransitionCost cost =
                transitionCost((*states)[size_t(to)], (*states)[size_t(from)]);
            if (cost.total() <= kMostCost && (!best || cost.total() < best->cost.total()))
                best = Cycle{from, to, cost, metres};
        }
    return best;
}

int WalkCycle::timesFor(const Cycle &cycle, double metres)
{
    if (metres <= 0 || cycle.metres <= 0)
        return 0;
    return int(std::ceil(metres / cycle.metres - 1e-9));
}

Result<Motion> WalkCycle::repeated(const Motion &clip, const Cycle &cycle, int times)
{
    using R = Result<Motion>;
    const int frames = clip.frameCount();
    if (cycle.from < 0 || cycle.to <= cycle.from || cycle.to >= frames)
        return R::failure(QCoreApplication::translate(
                              "WalkCycle", "frames %1 to %2 are no cycle of a clip of %3 frames")
                              .arg(cycle.from)
                              .arg(cycle.to)
                              .arg(frames));
    if (times <= 0)
        return clip;
    // The first pass up to the jump, each repetition from `from` to the same place, and the
    // rest of the clip from `from` on, each cut straight into the next.
    const Result<Motion> first = cut(clip, 0, cycle.to - 1);
    const Result<Motion> again = cut(clip, cycle.from, cycle.to - 1);
    const Result<Motion> rest = cut(clip, cycle.from, frames - 1);
    if (!first || !again || !rest)
        return R::failure(!first ? first.error() : !again ? again.error() : rest.error());
    std::vector<Motion> pieces{*first};
    for (int i = 1; i < times; ++i)
        pieces.push_back(*again);
    pieces.push_back(*rest);
    const Result<ComposedMotion> joined =
        concatenated(pieces, std::vector<int>(pieces.size() - 1, 0));
    if (!joined)
        return R::failure(joined.error());
    Motion out = joined->motion;
    out.setName(clip.name());
    // At each jump back the pose frame `to` would have had becomes frame `from`'s: that
    // difference of each joint's turn is spread over the frames either side of the cut (half
    // before, half after, fading out), so the cut neither pops nor speeds a joint up. (The
    // root's own turn and place are the alignment's.)
    const int spread = std::max(1, int(std::lround(kSpreadSeconds * clip.fps())));
    std::vector<Eigen::Quaterniond> change(size_t(clip.jointCount()));
    for (int j = 0; j < clip.jointCount(); ++j)
        change[size_t(j)] =
            (clip.rotation(cycle.to, j) * clip.rotation(cycle.from, j).conjugate()).normalized();
    const Eigen::Quaterniond none = Eigen::Quaterniond::Identity();
    for (size_t c = 1; c < joined->clipStarts.size(); ++c) {
        const int cut = joined->clipStarts[c];
        for (int k = -spread; k < spread; ++k) {
            const int f = cut + k;
            if (f < 0 || f >= out.frameCount())
                continue;
            // 1/2 at the cut on either side, nothing `spread` frames away.
            const double share = 0.5 * (1 - (k < 0 ? -k - 1 : k) / double(spread));
            for (int j = 0; j < out.jointCount(); ++j) {
                if (clip.skeleton().joint(j).parent < 0)
                    continue;
                const Eigen::Quaterniond toward =
                    k < 0 ? none.slerp(share, change[size_t(j)].conjugate())
                          : none.slerp(share, change[size_t(j)]);
                out.rotation(f, j) = (toward * out.rotation(f, j)).normalized();
            }
        }
    }
    return out;
}

} // namespace ms
