#include "graph/NodeEvaluator.h"

#include "compose/MotionBlend.h"
#include "compose/MotionCut.h"
#include "compose/MotionMirror.h"
#include "compose/MotionSpeed.h"
#include "compose/PoseWarp.h"
#include "compose/RouteBend.h"
#include "compose/TimeWarp.h"
#include "compose/TransitionQuality.h"
#include "compose/WalkCycle.h"

#include <QCoreApplication>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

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
    ComposedMotion composed;
    composed.motion = std::move(motion);
    composed.clipStarts = {0};
    return composed;
}

// The marks of `part` where it plays from output frame `offset` on, into `into`; clip i + 1
// of `part` is shifted with it (its first clip is the one the caller already marked).
void addMarks(ComposedMotion &into, const ComposedMotion &part, int offset)
{
    for (size_t i = 1; i < part.clipStarts.size(); ++i)
        into.clipStarts.push_back(part.clipStarts[i] + offset);
    for (const Transition &t : part.transitions)
        into.transitions.push_back({t.start + offset, t.length});
    for (const PlacedKeyframe &key : part.keyFrames)
        into.keyFrames.push_back({key.frame + offset, key.keyframe});
}

// Marks mapped through frame f -> map(f), dropping what falls outside [0, frames).
template <typename Map>
void remapMarks(ComposedMotion &composed, const ComposedMotion &source, Map map)
{
    const int frames = composed.motion.frameCount();
    composed.clipStarts = {0};
    composed.transitions.clear();
    for (size_t i = 1; i < source.clipStarts.size(); ++i)
        if (const int f = map(source.clipStarts[i]); f > 0 && f < frames)
            composed.clipStarts.push_back(f);
    for (const Transition &t : source.transitions) {
        const int start = map(t.start), end = map(t.start + t.length);
        if (start > 0 && start < frames)
            composed.transitions.push_back({start, std::min(end, frames) - start});
    }
    composed.keyFrames.clear();
    for (const PlacedKeyframe &key : source.keyFrames)
        if (const int f = map(key.frame); f >= 0 && f < frames)
            composed.keyFrames.push_back({f, key.keyframe});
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
    out.notes = input.notes;
    out.sourceFrame = input.sourceFrame >= 0 ? input.sourceFrame + first : -1;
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
    ComposedMotion whole = single(std::move(*motion));
    whole.sourceFrame = 0;
    return cutNode(whole, node.intParameter(u"in"_qs), node.intParameter(u"out"_qs));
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
    out.sourceFrame = -1;
    out.notes << b.notes;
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
    for (size_t i = 0; i < inputs.size(); ++i) {
        if (inputs[i]->motion.fps() == out.motion.fps())
            addMarks(out, *inputs[i], out.clipStarts[i]);
        out.notes << inputs[i]->notes;
    }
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
    out.notes = input.notes;
    return out;
}

// Where following the drawings fully would move a joint faster than its clip ever does, the
// two keys about that move follow theirs less, round by round: to between these shares a
// round, for so many rounds at most.
constexpr double kMostGivenWay = 0.5, kLeastGivenWay = 0.95;
constexpr int kGiveWayRounds = 16;
// (What the Warp makes of its clip barely bent, and how much faster than that giving way
// leaves a joint: bent less and less, it comes near that only slowly.)
constexpr double kBarely = 1e-6;
constexpr double kBarelyMargin = 0.05;
// A round that slows the fastest step by less than this share ends the giving way.
constexpr double kLeastGain = 0.005;

// Plays the sketched keyframes' poses at their times: keys are frames of the source clip, so
// trimming the clip under the Warp keeps them on the same poses.
R warpNode(const GraphNode &node, const ComposedMotion &input)
{
    if (input.sourceFrame < 0)
        return R::failure(Tr::tr("a Warp retimes one clip as captured: put it right after a Clip "
                                 "(or a Cut or Mirror of one)"));
    const QList<int> keys = node.intListParameter(u"keys"_qs);
    const QList<int> times = node.intListParameter(u"times"_qs);
    if (keys.size() != times.size())
        return R::failure(
            Tr::tr("%1 keys need as many times, not %2").arg(keys.size()).arg(times.size()));
    const QList<double> numbers = node.doubleListParameter(u"drawings"_qs);
    if (!numbers.isEmpty() && numbers.size() != keys.size() * DrawnPose::kNumbers)
        return R::failure(Tr::tr("%1 keys need %2 numbers of drawings, not %3")
                              .arg(keys.size())
                              .arg(keys.size() * DrawnPose::kNumbers)
                              .arg(numbers.size()));
    // The sketch's keyframe each key is, 1 up, for the notes (else the key's own place).
    const QList<int> sketched = node.intListParameter(u"keyframes"_qs);
    std::vector<double> inClip, at;
    std::vector<int> keyNumbers, keyframes; // 1 up for notes; the sketch's, from 0, or -1
    std::vector<DrawnPose> drawings;
    QStringList notes = input.notes;
    const int frames = input.motion.frameCount();
    for (qsizetype i = 0; i < keys.size(); ++i) {
        const int frame = keys[i] - input.sourceFrame;
        const int number = sketched.size() == keys.size() ? sketched[i] + 1 : int(i) + 1;
        if (frame < 0 || frame >= frames) {
            notes << Tr::tr("keyframe %1 (frame %2 of the clip) is trimmed away")
                         .arg(number)
                         .arg(keys[i]);
            continue;
        }
        if (!inClip.empty() && frame <= inClip.back())
            return R::failure(Tr::tr("key %1 does not come after key %2").arg(i + 1).arg(i));
        inClip.push_back(frame);
        at.push_back(times[i]);
        keyNumbers.push_back(number);
        keyframes.push_back(sketched.size() == keys.size() ? sketched[i] : -1);
        if (numbers.isEmpty())
            continue;
        const std::optional<DrawnPose> drawing = DrawnPose::read(numbers, i * DrawnPose::kNumbers);
        if (!drawing)
            return R::failure(Tr::tr("the drawing of key %1 is not a drawn pose").arg(i + 1));
        drawings.push_back(*drawing);
    }
    ComposedMotion out = input;
    out.notes = notes;
    const double follow = std::clamp(node.doubleParameter(u"follow"_qs), 0.0, 1.0);
    const bool timed = node.intParameter(u"timing"_qs) != 0 && !inClip.empty();
    const double peak = largestStep(input.motion);
    std::optional<HumanoidMap> body;
    if (follow > 0 && !drawings.empty()) {
        Result<HumanoidMap> map = HumanoidMap::detect(input.motion);
        if (map)
            body = std::move(*map);
        else
            out.notes << Tr::tr("the drawn poses are not followed: %1").arg(map.error());
    }
    const std::vector<int> poseKeys(inClip.begin(), inClip.end());
    // Bent, then retimed so that no joint moves faster than the fastest it does in the clip as
    // it came in: the bent poses' own moves count, so a large change the drawings ask for
    // between close keys takes the time it needs rather than snapping.
    struct Played
    {
        Motion motion;
        std::optional<TimeMap> timing;
        double change = 0;
    };
    auto play = [&](const std::vector<double> &follows) -> Result<Played> {
        Played p;
        Motion bent = input.motion;
        if (body) {
            Result<PoseWarp::Warped> warped =
                PoseWarp::warped(input.motion, *body, poseKeys, drawings, follows);
            if (!warped)
                return Result<Played>::failure(warped.error());
            bent = std::move(warped->motion);
            p.change = warped->largestChange;
        }
        if (!timed) {
            p.motion = std::move(bent);
            return p;
        }
        Result<TimeMap> map = TimeMap::belowPeak(inClip, at, node.intParameter(u"head"_qs), bent,
                                                 peak, &p.motion, keyNumbers);
        if (!map)
            return Result<Played>::failure(map.error());
        if (double(map->outputFrames()) * input.motion.jointCount() > double(Motion::kMaxSamples))
            return Result<Played>::failure(Tr::tr("retimed, the clip would be too long"));
        p.timing = std::move(*map);
        return p;
    };
    std::vector<double> follows(poseKeys.size(), follow);
    Result<Played> played = play(follows);
    if (!played)
        return R::failure(played.error());
    // Where even the slowest timing cannot keep a joint below that, the two keys about its
    // fastest move follow their drawings less, round by round, and a note says so: down to the
    // clip's fastest, or to near what the Warp makes of it barely bent (holding planted feet
    // can itself move a clip that hardly moves faster than it does), whichever is faster.
    std::optional<double> floor, ceiling;
    double before = std::numeric_limits<double>::infinity();
    for (int round = 0; body && timed && round < kGiveWayRounds; ++round) {
        const std::vector<double> steps = largestSteps(played->motion);
        const auto fastest = std::max_element(steps.begin(), steps.end());
        // (Stopped too where following less no longer slows it: not the drawings' doing.)
        if (fastest == steps.end() || *fastest <= peak * (1 + TimeMap::kOverPeak) ||
            *fastest > before * (1 - kLeastGain))
            break;
        before = *fastest;
        if (!floor) {
            const Result<Played> barely = play(std::vector<double>(follows.size(), kBarely));
            if (!barely)
                return R::failure(barely.error());
            floor = largestStep(barely->motion);
            ceiling = std::max(peak, (1 + kBarelyMargin) * *floor);
        }
        if (*fastest <= *ceiling * (1 + TimeMap::kOverPeak))
            break;
        // The keys on either side of the fastest step, in the clip's frames.
        const double x = played->timing->input(double(fastest - steps.begin()) + 0.5);
        const size_t after =
            size_t(std::upper_bound(inClip.begin(), inClip.end(), x) - inClip.begin());
        // Each by as much as takes the bend's share of that step down to what is allowed, as
        // though that share grew with the follow: a joint just too fast costs the drawing
        // little. At most by half a round, and at least by a twentieth.
        const double less =
            std::clamp(std::min((*ceiling - *floor) / std::max(*fastest - *floor, 1e-12),
                                std::pow(*ceiling / *fastest, 2)),
                       kMostGivenWay, kLeastGivenWay);
        for (size_t key = after > 0 ? after - 1 : 0; key <= after && key < follows.size(); ++key)
            if (drawings[key].drawn())
                follows[key] *= less;
        played = play(follows);
        if (!played)
            return R::failure(played.error());
    }
    out.poseChange = played->change;
    for (size_t i = 0; i < follows.size(); ++i)
        if (follows[i] < follow * (1 - 1e-9))
            out.notes << Tr::tr("keyframe %1 follows its drawing %2%: closer, a joint would move "
                                "faster than it ever does in its clip")
                             .arg(keyNumbers[i])
                             .arg(std::lround(100 * follows[i]));
    out.motion = std::move(played->motion);
    if (!played->timing) {
        // As captured: the poses play where the clip has them.
        for (size_t i = 0; i < inClip.size(); ++i)
            out.keyFrames.push_back({int(inClip[i]), keyframes[i]});
        return out;
    }
    const std::optional<TimeMap> &map = played->timing;
    remapMarks(out, input, [&](int f) { return int(std::lround(map->output(f))); });
    out.keyFrames.clear();
    const std::vector<double> &placed = map->keyTimes();
    for (size_t i = 0; i < placed.size() && i < keyframes.size(); ++i)
        out.keyFrames.push_back(
            {std::min(int(std::lround(placed[i])), out.motion.frameCount() - 1), keyframes[i]});
    out.notes += map->notes();
    out.sourceFrame = -1;
    return out;
}

// A route is taken as walked to its end when the motion gets this close to it.
constexpr double kNearEnoughMetres = 0.25;
// Walking on stops at this much motion, however long the route.
constexpr double kLongestWalkSeconds = 600;

// The motion going on along its own walk or run cycle (WalkCycle): until the first pinned
// keyframe after the cycle comes as near its pin as whole cycles bring it, or, with none, until
// the motion travels the route's `length`. The marks after the cycle come as many frames later.
R walkedOn(const ComposedMotion &input, double length, const std::vector<RouteBend::Pin> &pins)
{
    const Motion &motion = input.motion;
    if (motion.frameCount() < 2)
        return input;
    const std::vector<double> along = RouteBend::travelled(motion);
    if (pins.empty() && length - along.back() <= kNearEnoughMetres)
        return input;
    // The cycle is one clip's own: between the blends that join the clips, never across one.
    std::vector<WalkCycle::Span> clips;
    int first = 0;
    for (const Transition &blend : input.transitions) {
        clips.push_back({first, blend.start - 1});
        first = blend.start + blend.length;
    }
    clips.push_back({first, -1});
    const std::optional<WalkCycle::Cycle> cycle = WalkCycle::find(motion, clips);
    const auto pin =
        cycle ? std::find_if(pins.begin(), pins.end(),
                             [&](const RouteBend::Pin &p) { return p.frame >= cycle->to; })
              : pins.end();
    const double stillToWalk =
        pin != pins.end() ? pin->at - along[size_t(pin->frame)] : length - along.back();
    if (stillToWalk <= kNearEnoughMetres)
        return input;
    ComposedMotion out = input;
    if (!cycle) {
        out.notes << Tr::tr("the motion has no walk or run that could go on: it covers %1 m of the "
                            "route's %2 m")
                         .arg(along.back(), 0, 'f', 1)
                         .arg(length, 0, 'f', 1);
        return out;
    }
    const int period = cycle->to - cycle->from;
    const double most =
        std::max(0.0, (kLongestWalkSeconds * motion.fps() - motion.frameCount()) / period);
    // To a pin as near as whole cycles go (the stretch to it then least); to the end, past it.
    const double wanted = pin != pins.end() ? std::round(stillToWalk / cycle->metres)
                                            : std::ceil(stillToWalk / cycle->metres - 1e-9);
    const int times = int(std::min(wanted, std::floor(most)));
    if (times <= 0 && wanted <= most)
        return input;
    Result<Motion> on = WalkCycle::repeated(motion, *cycle, std::max(0, times));
    if (!on)
        return R::failure(on.error());
    const int added = std::max(0, times) * period;
    out.motion = std::move(*on);
    remapMarks(out, input, [&](int f) { return f >= cycle->to ? f + added : f; });
    out.walkedOn = {cycle->to, added};
    if (times > 0)
        out.notes << Tr::tr("the walk goes on %n more cycle(s) (%1 s) to reach the route's end: "
                            "what follows it plays that much later",
                            "", times)
                         .arg(added / motion.fps(), 0, 'f', 1);
    if (wanted > most)
        out.notes << Tr::tr("the route is longer than %1 minutes of walking: it is walked only "
                            "that far")
                         .arg(kLongestWalkSeconds / 60);
    return out;
}

// Where the pinned keyframes play in `motion` and where along the route they are to stand, by
// frame; a keyframe not played is said.
std::vector<RouteBend::Pin> pinsOf(const ComposedMotion &motion, const QList<int> &pinned,
                                   const QList<double> &at, double length, QStringList *notes)
{
    std::vector<RouteBend::Pin> pins;
    for (qsizetype i = 0; i < pinned.size(); ++i) {
        const auto placed =
            std::find_if(motion.keyFrames.begin(), motion.keyFrames.end(),
                         [k = pinned[i]](const PlacedKeyframe &key) { return key.keyframe == k; });
        if (placed != motion.keyFrames.end())
            pins.push_back({placed->frame, at[i] * length});
        else if (notes)
            *notes << Tr::tr("keyframe %1 is pinned to the route, but its pose does not play "
                             "in the motion")
                          .arg(pinned[i] + 1);
    }
    std::sort(pins.begin(), pins.end(),
              [](const RouteBend::Pin &a, const RouteBend::Pin &b) { return a.frame < b.frame; });
    return pins;
}

// Bends the motion's travel onto the route from its start, its pinned keyframes at their
// points, walking on first where the motion would not get there. Only the root moves (turned
// and slid over the floor), so every mark stays on its frame.
R routeNode(const GraphNode &node, const ComposedMotion &input)
{
    const QList<double> numbers = node.doubleListParameter(u"points"_qs);
    if (numbers.isEmpty())
        return R::failure(Tr::tr("the route has no points: draw it on the floor plan"));
    if (numbers.size() % 2 != 0)
        return R::failure(Tr::tr("a route's points are x and z each, so an even count of numbers, "
                                 "not %1")
                              .arg(numbers.size()));
    const QList<int> pinned = node.intListParameter(u"keyframes"_qs);
    const QList<double> at = node.doubleListParameter(u"at"_qs);
    if (pinned.size() != at.size())
        return R::failure(Tr::tr("%1 pinned keyframes need as many places along the route, not %2")
                              .arg(pinned.size())
                              .arg(at.size()));
    const FloorRoute route = RouteBend::fromNumbers(numbers);
    const double length = RouteBend::lengthOf(route);
    // (What an earlier Route walked on is by now frames like any other.)
    ComposedMotion out = input;
    out.walkedOn = {};
    if (node.intParameter(u"walk"_qs) != 0) {
        const Result<ComposedMotion> on =
            walkedOn(out, length, pinsOf(out, pinned, at, length, nullptr));
        if (!on)
            return on;
        out = *on;
    }
    std::vector<RouteBend::Pin> pins = pinsOf(out, pinned, at, length, &out.notes);
    // (RouteBend leaves out a pin that would walk the motion back.)
    if (std::adjacent_find(pins.begin(), pins.end(),
                           [](const auto &a, const auto &b) { return b.at < a.at; }) != pins.end())
        out.notes << Tr::tr("the keyframes pinned to the route play in another order than their "
                            "pins lie along it: a later one goes where the walk takes it");
    // With pins the motion still starts where the route does: it is stretched to the first.
    if (!pins.empty() && pins.front().frame > 0)
        pins.insert(pins.begin(), RouteBend::Pin{0, 0});
    out.motion = RouteBend::bent(out.motion, route, std::move(pins));
    out.sourceFrame = -1;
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
        ComposedMotion out = *inputs[0];
        out.motion = std::move(*flipped);
        return out;
    }
    case NodeKind::Warp:
        return warpNode(node, *inputs[0]);
    case NodeKind::Speed:
        return speedNode(*inputs[0], node.doubleParameter(u"factor"_qs));
    case NodeKind::Route:
        return routeNode(node, *inputs[0]);
    case NodeKind::Output:
        return *inputs[0];
    }
    return R::failure(Tr::tr("unknown node kind"));
}

} // namespace ms
