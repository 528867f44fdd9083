#include "graph/OutputSegments.h"

#include <algorithm>
#include <cmath>

namespace ms {

namespace {

constexpr int kNoLimit = 1 << 30;

TrimTarget target(int node, const QString &parameter, int value, int sign, int minimum, int maximum,
                  int index = -1)
{
    TrimTarget t;
    t.node = node;
    t.parameter = parameter;
    t.index = index;
    t.value = value;
    t.sign = sign;
    t.minimum = minimum;
    t.maximum = std::max(minimum, maximum);
    return t;
}

// Marks shifted to where a part plays in a longer output.
void append(OutputSegments &into, const OutputSegments &part, int offset)
{
    for (OutputSegment s : part.segments) {
        s.start += offset;
        s.end += offset;
        into.segments.push_back(std::move(s));
    }
    for (OutputBlend b : part.blends) {
        b.start += offset;
        into.blends.push_back(std::move(b));
    }
}

// A Cut of frames [first, last] of `input`: what falls outside goes, and a clip the cut
// reaches into is trimmed by the cut from then on.
OutputSegments cutSegments(const OutputSegments &input, int id, int first, int last)
{
    OutputSegments out;
    out.frames = last - first + 1;
    for (OutputSegment s : input.segments) {
        if (s.end <= first || s.start > last)
            continue;
        if (s.start < first)
            s.in = target(id, u"first"_qs, first, 1, 0, last - 1);
        if (s.end > last + 1)
            s.out = target(id, u"last"_qs, last, 1, first + 1, input.frames - 1);
        s.start = std::max(s.start, first) - first;
        s.end = std::min(s.end, last + 1) - first;
        out.segments.push_back(std::move(s));
    }
    for (OutputBlend b : input.blends) {
        const int end = std::min(b.start + b.length, last + 1);
        if (b.start <= first || b.start > last)
            continue;
        b.start -= first;
        b.length = end - first - b.start;
        out.blends.push_back(std::move(b));
    }
    return out;
}

// Speed: output frame f shows input frame f * factor, so a drag of d output frames is one
// of d * factor frames for every node upstream.
OutputSegments speedSegments(OutputSegments input, int frames, double factor)
{
    auto map = [factor](int f) { return int(std::lround(f / factor)); };
    input.frames = frames;
    for (OutputSegment &s : input.segments) {
        s.start = std::min(map(s.start), frames);
        s.end = std::min(map(s.end), frames);
        s.in.scale *= factor;
        s.out.scale *= factor;
    }
    for (OutputBlend &b : input.blends) {
        const int end = std::min(map(b.start + b.length), frames);
        b.start = map(b.start);
        b.length = std::max(0, end - b.start);
        b.frames.scale *= factor;
    }
    return input;
}

// One node's segments from its inputs' (inputs: one per port, as fed).
std::optional<OutputSegments> segmentsOf(const MotionGraph &graph, const GraphNode *node,
                                         std::vector<OutputSegments> inputs)
{
    const int id = node->id;
    const GraphEvaluation evaluation = graph.lastEvaluation(id);
    if (!evaluation.ok())
        return std::nullopt;
    const int frames = evaluation.result->motion.frameCount();
    OutputSegments out;
    out.frames = frames;
    switch (node->kind) {
    case NodeKind::Clip: {
        const int in = node->intParameter(u"in"_qs), last = in + frames - 1;
        out.segments.push_back({0, frames, id, target(id, u"in"_qs, in, 1, 0, last - 1),
                                target(id, u"out"_qs, last, 1, in + 1, kNoLimit)});
        return out;
    }
    case NodeKind::Cut: {
        const int first = node->intParameter(u"first"_qs);
        return cutSegments(inputs[0], id, first, first + frames - 1);
    }
    case NodeKind::Speed:
        return speedSegments(std::move(inputs[0]), frames, node->doubleParameter(u"factor"_qs));
    case NodeKind::Warp: {
        // Drawn as the clip stretched evenly: a drag of its edges is scaled by the overall
        // speed, which is the speed at its ends only where the warp keeps the clip's own.
        const double factor = double(std::max(1, inputs[0].frames)) / std::max(1, frames);
        OutputSegments warped = speedSegments(std::move(inputs[0]), frames, factor);
        for (OutputSegment &s : warped.segments)
            s.warpNode = id;
        return warped;
    }
    case NodeKind::Route: {
        // Walked on: what plays after the repeated cycle comes that much later, and the clip
        // that walks plays for as much longer.
        const Transition on = evaluation.result->walkedOn;
        for (OutputSegment &s : inputs[0].segments) {
            if (s.start >= on.start)
                s.start += on.length;
            if (s.end > on.start)
                s.end += on.length;
        }
        for (OutputBlend &b : inputs[0].blends)
            if (b.start >= on.start)
                b.start += on.length;
        inputs[0].frames = frames;
        return inputs[0];
    }
    case NodeKind::Mirror:
    case NodeKind::Output:
        inputs[0].frames = frames;
        return inputs[0];
    case NodeKind::Blend: {
        const int length = node->intParameter(u"frames"_qs);
        const int start = inputs[0].frames - length;
        append(out, inputs[0], 0);
        append(out, inputs[1], start);
        out.blends.push_back({start, length,
                              target(id, u"frames"_qs, length, -1, 0,
                                     std::min(inputs[0].frames, inputs[1].frames))});
        break;
    }
    case NodeKind::Concatenate: {
        const QList<int> blends = node->intListParameter(u"blends"_qs);
        int start = 0, unblended = 0;
        for (size_t i = 0; i < inputs.size(); ++i) {
            if (i > 0) {
                const int length = blends.value(qsizetype(i) - 1);
                start -= length;
                out.blends.push_back({start, length,
                                      target(id, u"blends"_qs, length, -1, 0,
                                             std::min(unblended, inputs[i].frames), int(i) - 1)});
                unblended = inputs[i].frames - length;
            } else {
                unblended = inputs[i].frames;
            }
            append(out, inputs[i], start);
            start += inputs[i].frames;
        }
        break;
    }
    }
    std::stable_sort(
        out.segments.begin(), out.segments.end(),
        [](const OutputSegment &a, const OutputSegment &b) { return a.start < b.start; });
    std::stable_sort(out.blends.begin(), out.blends.end(),
                     [](const OutputBlend &a, const OutputBlend &b) { return a.start < b.start; });
    return out;
}

// Every node the root reads from, each after its inputs: no recursion (a chain thousands of
// nodes long is a legal graph) and each node's evaluation looked up once.
std::optional<OutputSegments> walk(const MotionGraph &graph, int root)
{
    if (!graph.lastEvaluation(root).ok())
        return std::nullopt;
    const QHash<int, const GraphNode *> nodes = graph.nodesById();
    const QHash<std::pair<int, int>, int> feeders = graph.feeders();
    QHash<int, std::optional<OutputSegments>> made;
    for (const int id : graph.upstreamOrder(root)) {
        const GraphNode *node = nodes.value(id);
        std::vector<OutputSegments> inputs;
        bool fed = node != nullptr;
        for (int port = 0; fed && port < node->inputCount(); ++port) {
            const auto feeder = feeders.constFind({id, port});
            const auto input = feeder == feeders.cend() ? made.cend() : made.constFind(*feeder);
            fed = input != made.cend() && input->has_value();
            if (fed)
                inputs.push_back(**input);
        }
        made.insert(id, fed ? segmentsOf(graph, node, std::move(inputs)) : std::nullopt);
    }
    return made.value(root);
}

} // namespace

std::optional<OutputSegments> outputSegments(const MotionGraph &graph, int id)
{
    return walk(graph, id);
}

std::optional<OutputSegments> outputSegments(const MotionGraph &graph)
{
    const std::optional<int> output = graph.outputNode();
    return output ? walk(graph, *output) : std::nullopt;
}

int trimmedValue(const TrimTarget &target, double frames)
{
    const int change = int(std::lround(target.sign * frames * target.scale));
    return std::clamp(target.value + change, target.minimum, target.maximum);
}

} // namespace ms
