#include "graph/NodeEvaluator.h"

#include "compose/MotionBlend.h"
#include "compose/MotionCut.h"
#include "compose/MotionMirror.h"
#include "compose/MotionSpeed.h"

#include <QCoreApplication>

#include <algorithm>
#include <cmath>

namespace ms {

namespace {

using R = Result<ComposedMotion>;

// Tr::tr, not a free tr(): lupdate files a call under the class it sits in unless the
// context comes from Q_DECLARE_TR_FUNCTIONS, and then its translation would never be found.
struct Tr
{
    Q_DECLARE_TR_FUNCTIONS(MotionGraph)
};

ComposedMotion single(Motion motion)
{
    return {std::move(motion), {0}, {}};
}

// The marks of `part` where it plays from output frame `offset` on, into `into`; clip i + 1
// of `part` is shifted with it (its first clip is the one the caller already marked).
void addMarks(ComposedMotion &into, const ComposedMotion &part, int offset)
{
    for (size_t i = 1; i < part.clipStarts.size(); ++i)
        into.clipStarts.push_back(part.clipStarts[i] + offset);
    for (const Transition &t : part.transitions)
        into.transitions.push_back({t.start + offset, t.length});
}

// Marks mapped through frame f -> map(f), dropping what falls outside [0, frames).
template <typename Map>
void remapMarks(ComposedMotion &composed, const ComposedMotion &source, Map map)
{
    const int frames = composed.motion.frameCount();
    composed.clipStarts = {0};
    for (size_t i = 1; i < source.clipStarts.size(); ++i)
        if (const int f = map(source.clipStarts[i]); f > 0 && f < frames)
            composed.clipStarts.push_back(f);
    for (const Transition &t : source.transitions) {
        const int start = map(t.start), end = map(t.start + t.length);
        if (start > 0 && start < frames)
            composed.transitions.push_back({start, std::min(end, frames) - start});
    }
}

int lastFrame(int requested, const Motion &motion)
{
    return requested < 0 ? motion.frameCount() - 1 : requested;
}

R cutNode(const ComposedMotion &input, int first, int last)
{
    last = lastFrame(last, input.motion);
    Result<Motion> part = cut(input.motion, first, last);
    if (!part)
        return R::failure(part.error());
    ComposedMotion out = single(std::move(*part));
    remapMarks(out, input, [first](int f) { return f - first; });
    return out;
}

R clipNode(const GraphNode &node, const ClipLoader &loader)
{
    const QString path = node.stringParameter(u"path"_qs);
    if (path.isEmpty())
        return R::failure(Tr::tr("no clip chosen"));
    if (!loader)
        return R::failure(Tr::tr("clips cannot be read here (no loader)"));
    Result<Motion> motion = loader(path, node.intParameter(u"take"_qs));
    if (!motion)
        return R::failure(motion.error());
    return cutNode(single(std::move(*motion)), node.intParameter(u"in"_qs),
                   node.intParameter(u"out"_qs));
}

R blendNode(const ComposedMotion &a, const ComposedMotion &b, int frames)
{
    if (frames > a.motion.frameCount() || frames > b.motion.frameCount())
        return R::failure(
            Tr::tr("a blend of %1 frames is longer than its inputs (%2 and %3 frames)")
                .arg(frames)
                .arg(a.motion.frameCount())
                .arg(b.motion.frameCount()));
    Result<Motion> joined = blended(a.motion, b.motion, frames);
    if (!joined)
        return R::failure(joined.error());
    ComposedMotion out = a;
    out.motion = std::move(*joined);
    const int start = a.motion.frameCount() - frames;
    out.transitions.push_back({start, frames});
    out.clipStarts.push_back(start);
    // b's own marks only line up when it kept its frame rate.
    if (b.motion.fps() == a.motion.fps())
        addMarks(out, b, start);
    return out;
}

R concatenateNode(const GraphNode &node, const std::vector<const ComposedMotion *> &inputs)
{
    const QList<int> blends = node.intListParameter(u"blends"_qs);
    if (blends.size() + 1 != qsizetype(inputs.size()))
        return R::failure(Tr::tr("%1 inputs need %2 blend lengths, not %3")
                              .arg(inputs.size())
                              .arg(inputs.size() - 1)
                              .arg(blends.size()));
    std::vector<Motion> clips;
    for (const ComposedMotion *input : inputs)
        clips.push_back(input->motion);
    Result<ComposedMotion> joined =
        concatenated(clips, std::vector<int>(blends.begin(), blends.end()));
    if (!joined)
        return joined;
    ComposedMotion out = std::move(*joined);
    for (size_t i = 0; i < inputs.size(); ++i)
        if (inputs[i]->motion.fps() == out.motion.fps())
            addMarks(out, *inputs[i], out.clipStarts[i]);
    std::sort(out.clipStarts.begin(), out.clipStarts.end());
    std::sort(out.transitions.begin(), out.transitions.end(),
              [](const Transition &x, const Transition &y) { return x.start < y.start; });
    return out;
}

R speedNode(const ComposedMotion &input, double factor)
{
    Result<Motion> fast = speedChanged(input.motion, factor);
    if (!fast)
        return R::failure(fast.error());
    ComposedMotion out = single(std::move(*fast));
    remapMarks(out, input, [factor](int f) { return int(std::lround(f / factor)); });
    return out;
}

} // namespace

Result<ComposedMotion> evaluateNode(const GraphNode &node,
                                    const std::vector<const ComposedMotion *> &inputs,
                                    const ClipLoader &loader)
{
    switch (node.kind) {
    case NodeKind::Clip:
        return clipNode(node, loader);
    case NodeKind::Cut:
        return cutNode(*inputs[0], node.intParameter(u"first"_qs), node.intParameter(u"last"_qs));
    case NodeKind::Blend:
        return blendNode(*inputs[0], *inputs[1], node.intParameter(u"frames"_qs));
    case NodeKind::Concatenate:
        return concatenateNode(node, inputs);
    case NodeKind::Mirror: {
        Result<Motion> flipped = mirrored(inputs[0]->motion);
        if (!flipped)
            return R::failure(flipped.error());
        return ComposedMotion{std::move(*flipped), inputs[0]->clipStarts, inputs[0]->transitions};
    }
    case NodeKind::Speed:
        return speedNode(*inputs[0], node.doubleParameter(u"factor"_qs));
    case NodeKind::Output:
        return *inputs[0];
    }
    return R::failure(Tr::tr("unknown node kind"));
}

} // namespace ms
