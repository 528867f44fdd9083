#include "compose/MotionBlend.h"

#include "compose/FootContact.h"
#include "compose/FootLock.h"
#include "compose/LegIk.h"
#include "compose/MotionAlign.h"
#include "compose/MotionCut.h"
#include "motion/ForwardKinematics.h"
#include "motion/Resample.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>

namespace ms {

namespace {

QString shownName(const Motion &m)
{
    return m.name().isEmpty() ? u"a clip"_qs : u"\"%1\""_qs.arg(m.name());
}

Placement mix(const Placement &a, const Placement &b, double w)
{
    return {(1 - w) * a.position + w * b.position, (1 - w) * a.heading + w * b.heading};
}

// The joints from the root down to the body root: their world transforms are the path, so a
// fade treats them in each clip's own placement rather than as local channels.
std::vector<int> pathJoints(const Skeleton &skeleton, int bodyRoot)
{
    std::vector<int> chain;
    for (int j = bodyRoot; j >= 0; j = skeleton.joint(j).parent)
        chain.push_back(j);
    std::reverse(chain.begin(), chain.end());
    return chain;
}

void appendFrames(Motion &out, const Motion &source, int first)
{
    for (int f = first; f < source.frameCount(); ++f)
        out.appendFrame(source, f);
}

// Holds feet that both clips have planted where they stand, or when neither foot is, those
// that the clip weighing more has planted (holding one clip's contacts beside a foot planted in
// both would make two held feet pull apart). A fade mixes where
// each clip has its feet relative to the body, so as the weight changes such a foot drifts by the
// change of weight times the gap between the clips' foot placements: several centimetres a frame.
// The body (the root, hence the path after the blend too) is moved back by the held feet's mean
// horizontal drift, so that one held foot stays exactly where it landed and two share what
// the change of stance needs. Heights and the pose are untouched, and nothing jumps: each
// frame is moved by one frame's drift at most and the clip after the blend carries on from it.
class FootHold
{
public:
    FootHold(const Motion &a, const Motion &b, const std::optional<HumanoidMap> &map)
        : m_plantedA(FootContact::plantedFeet(a)), m_plantedB(FootContact::plantedFeet(b))
    {
        if (map && !m_plantedA[0].empty() && !m_plantedB[0].empty())
            m_ankles = FootContact::ankles(*map);
    }

    // Where the feet are in the frame before the blend (none when the blend starts the motion).
    void startAfter(const Motion &out)
    {
        if (out.frameCount() > 0 && m_ankles)
            m_last = anklesOf(out, out.frameCount() - 1);
    }

    // Moves blended `frame` (frame fa of a fading into frame fb of b with b's weight w) over the
    // ground by the held feet's drift since the previous frame, and returns that move.
    Eigen::Vector3d hold(Motion &frame, int root, int fa, int fb, double w)
    {
        if (!m_ankles)
            return Eigen::Vector3d::Zero();
        const std::array<Eigen::Vector3d, 2> now = anklesOf(frame, 0);
        std::array<bool, 2> held;
        for (size_t side = 0; side < 2; ++side)
            held[side] = m_plantedA[side][size_t(fa)] && m_plantedB[side][size_t(fb)];
        if (!held[0] && !held[1])
            for (size_t side = 0; side < 2; ++side)
                held[side] = (w < 0.5 ? m_plantedA : m_plantedB)[side][size_t(w < 0.5 ? fa : fb)];
        Eigen::Vector3d drift = Eigen::Vector3d::Zero();
        int count = 0;
        for (size_t side = 0; side < 2 && m_last; ++side) {
            if (!held[side])
                continue;
            drift += now[side] - (*m_last)[side];
            ++count;
        }
        Eigen::Vector3d move = Eigen::Vector3d::Zero();
        if (count > 0) {
            move = -drift / count;
            move.y() = 0;
            frame.translation(0, root) += move;
        }
        m_last = {now[0] + move, now[1] + move};
        return move;
    }

    // Whether a foot (0 left, 1 right) is planted in blended frame i (frame fa of a, i of b,
    // b's weight w): by both clips, else by the clip weighing more. Past the blend (i >= frames
    // of the blend), by b.
    bool planted(size_t side, int fa, int i, double w) const
    {
        if (m_plantedA[side].empty() || m_plantedB[side].empty())
            return false;
        if (fa < 0 || w >= 1)
            return m_plantedB[side][size_t(i)];
        return w < 0.5 ? m_plantedA[side][size_t(fa)] : m_plantedB[side][size_t(i)];
    }

private:
    std::array<Eigen::Vector3d, 2> anklesOf(const Motion &motion, int f) const
    {
        const std::vector<Eigen::Vector3d> p = worldPositions(motion, f);
        return {p[size_t((*m_ankles)[0])], p[size_t((*m_ankles)[1])]};
    }

    std::array<std::vector<bool>, 2> m_plantedA, m_plantedB;
    std::optional<std::array<int, 2>> m_ankles;
    std::optional<std::array<Eigen::Vector3d, 2>> m_last;
};

} // namespace

QString skeletonMismatch(const Motion &a, const Motion &b)
{
    if (a.skeleton().signature() == b.skeleton().signature())
        return {};
    const QString why = a.jointCount() != b.jointCount()
                            ? u"%1 joints against %2"_qs.arg(a.jointCount()).arg(b.jointCount())
                            : u"other joint names or hierarchy"_qs;
    return u"%1 and %2 have different skeletons (%3): retarget one onto the other first"_qs.arg(
        shownName(a), shownName(b), why);
}

double blendWeight(int i, int frames)
{
    const double t = double(i + 1) / (frames + 1);
    return t * t * (3 - 2 * t);
}

Result<Motion> blended(const Motion &a, const Motion &source, int frames)
{
    if (const QString why = skeletonMismatch(a, source); !why.isEmpty())
        return Result<Motion>::failure(why);
    if (frames < 0)
        return Result<Motion>::failure(u"a blend cannot last %1 frames"_qs.arg(frames));
    if (a.frameCount() == 0 || source.frameCount() == 0)
        return Result<Motion>::failure(u"cannot blend %1 into %2: a clip has no frames"_qs.arg(
            shownName(a), shownName(source)));
    const Motion b = source.fps() == a.fps() ? source : resampled(source, a.fps());
    const int na = a.frameCount();
    const int nb = b.frameCount();
    if (frames > na || frames > nb)
        return Result<Motion>::failure(
            u"a %1-frame blend is longer than %2 (%3 frames) or %4 (%5 frames)"_qs.arg(frames)
                .arg(shownName(a))
                .arg(na)
                .arg(shownName(b))
                .arg(nb));

    const PlacementReader readA(a);
    const PlacementReader readB(b);
    const int start = na - frames;
    Motion out(a.skeleton(), a.fps(), 0);
    out.setName(a.name() + u" + "_qs + b.name());
    for (int f = 0; f < start; ++f)
        out.appendFrame(a, f);

    if (frames == 0) {
        const Placement end = readA.at(a, na - 1);
        const Placement pace = na > 1 ? readA.at(a, na - 2).stepTo(end) : Placement{};
        Motion moved = b;
        moveOnGround(moved, readB.at(b, 0), end.advanced(pace));
        appendFrames(out, moved, 0);
        return out;
    }

    const std::vector<int> chain = pathJoints(a.skeleton(), readA.bodyRoot());
    Placement placed = readA.at(a, start);
    Placement lastA = placed;
    Placement lastB = readB.at(b, 0);
    Motion frame(a.skeleton(), a.fps(), 1);
    WorldPose pa, pb;
    FootHold feet(a, b, readA.humanoid());
    feet.startAfter(out);
    for (int i = 0; i < frames; ++i) {
        const int fa = start + i;
        const double w = blendWeight(i, frames);
        const Placement ga = readA.at(a, fa);
        const Placement gb = readB.at(b, i);
        if (i > 0)
            placed = placed.advanced(mix(lastA.stepTo(ga), lastB.stepTo(gb), w));
        lastA = ga;
        lastB = gb;

        for (int j = 0; j < a.jointCount(); ++j) {
            frame.rotation(0, j) = a.rotation(fa, j).slerp(w, b.rotation(i, j)).normalized();
            frame.translation(0, j) = (1 - w) * a.translation(fa, j) + w * b.translation(i, j);
        }
        computeWorldPose(a, fa, pa);
        computeWorldPose(b, i, pb);
        Eigen::Quaterniond parentRotation = Eigen::Quaterniond::Identity();
        Eigen::Vector3d parentPosition = Eigen::Vector3d::Zero();
        for (const int c : chain) {
            const Eigen::Quaterniond ra = ga.facing().conjugate() * pa.rotations[c];
            const Eigen::Quaterniond rb = gb.facing().conjugate() * pb.rotations[c];
            const Eigen::Quaterniond rotation = (placed.facing() * ra.slerp(w, rb)).normalized();
            const Eigen::Vector3d position = placed.toWorld((1 - w) * ga.toLocal(pa.positions[c]) +
                                                            w * gb.toLocal(pb.positions[c]));
            const bool root = a.skeleton().joint(c).parent < 0;
            frame.rotation(0, c) = root ? rotation : parentRotation.conjugate() * rotation;
            frame.translation(0, c) =
                root ? position : parentRotation.conjugate() * (position - parentPosition);
            parentRotation = rotation;
            parentPosition = position;
        }
        placed.position += feet.hold(frame, chain.front(), fa, i, w);
        out.appendFrame(frame, 0);
    }

    if (frames < nb) {
        Motion rest = *cut(b, frames, nb - 1);
        moveOnGround(rest, lastB, placed);
        appendFrames(out, rest, 0);
    }

    if (const std::optional<HumanoidMap> &map = readA.humanoid()) {
        FootLock lock(*map, a.fps());
        for (int i = 0; start + i < out.frameCount(); ++i) {
            const bool inBlend = i < frames;
            const double w = inBlend ? blendWeight(i, frames) : 1.0;
            const std::array<bool, 2> planted = {feet.planted(0, inBlend ? start + i : -1, i, w),
                                                 feet.planted(1, inBlend ? start + i : -1, i, w)};
            if (!lock.apply(out, start + i, planted) && !inBlend)
                break;
        }
    }
    return out;
}

} // namespace ms
