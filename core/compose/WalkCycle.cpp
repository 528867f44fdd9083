#include "compose/WalkCycle.h"

#include "compose/MotionAlign.h"
#include "compose/MotionCut.h"
#include "compose/RouteBend.h"

#include <QCoreApplication>

#include <Eigen/Geometry>

#include <cmath>

namespace ms {

std::optional<WalkCycle::Cycle> WalkCycle::find(const Motion &clip, const std::vector<Span> &spans)
{
    const Result<std::vector<BodyState>> states = bodyStates(clip);
    if (!states)
        return std::nullopt;
    const std::vector<double> along = RouteBend::travelled(clip);
    const int shortest = std::max(2, int(std::lround(kShortestSeconds * clip.fps())));
    const int longest = int(std::lround(kLongestSeconds * clip.fps()));
    std::optional<Cycle> best;
    for (const auto &[first, last] : spans) {
        const int frames = last < 0 ? clip.frameCount() : std::min(last + 1, clip.frameCount());
        for (int from = std::max(1, first); from + shortest < frames; ++from)
            for (int to = from + shortest; to <= from + longest && to < frames; ++to) {
                const double metres = along[size_t(to)] - along[size_t(from)];
                if (metres < kLeastMetres)
                    continue;
                const TransitionCost cost =
                    transitionCost((*states)[size_t(to)], (*states)[size_t(from)]);
                if (cost.total() <= kMostCost && (!best || cost.total() < best->cost.total()))
                    best = Cycle{from, to, cost, metres};
            }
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
    if (cycle.from < 0 || cycle.to <= cycle.from || cycle.to < 2 || cycle.to >= frames)
        return R::failure(QCoreApplication::translate(
                              "WalkCycle", "frames %1 to %2 are no cycle of a clip of %3 frames")
                              .arg(cycle.from)
                              .arg(cycle.to)
                              .arg(frames));
    if (times <= 0)
        return clip;
    // The first pass up to the jump, each repetition from `from` to the same place, and the
    // rest of the clip from `from` on, each cut straight into the next: its first frame one
    // step of the last one's pace on from where that stands. (Appended in place: a route of
    // minutes repeats the cycle hundreds of times.)
    const Result<Motion> again = cut(clip, cycle.from, cycle.to - 1);
    const Result<Motion> rest = cut(clip, cycle.from, frames - 1);
    const Result<Motion> firstPass = cut(clip, 0, cycle.to - 1);
    if (!firstPass || !again || !rest)
        return R::failure(!firstPass ? firstPass.error() : !again ? again.error() : rest.error());
    Motion out = *firstPass;
    const PlacementReader reader(clip);
    std::vector<int> cuts;
    for (int i = 0; i < times; ++i) {
        const Motion &piece = i + 1 < times ? *again : *rest;
        const int end = out.frameCount() - 1;
        const Placement last = reader.at(out, end);
        const Placement next = last.advanced(reader.at(out, end - 1).stepTo(last));
        const Motion placed = aligned(piece, 0, next);
        cuts.push_back(out.frameCount());
        for (int f = 0; f < placed.frameCount(); ++f)
            out.appendFrame(placed, f);
    }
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
    for (const int cut : cuts) {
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
