#include "compose/MotionBlend.h"

#include "compose/MotionAlign.h"
#include "compose/MotionCut.h"
#include "motion/ForwardKinematics.h"
#include "motion/Resample.h"

#include <algorithm>
#include <cmath>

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
        out.appendFrame(frame, 0);
    }

    if (frames < nb) {
        Motion rest = *cut(b, frames, nb - 1);
        moveOnGround(rest, lastB, placed);
        appendFrames(out, rest, 0);
    }
    return out;
}

} // namespace ms
