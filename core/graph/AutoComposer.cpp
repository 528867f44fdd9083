#include "graph/AutoComposer.h"

#include "analysis/KeyframeExtractor.h"
#include "analysis/MotionAnalysis.h"
#include "compose/MotionBlend.h"
#include "compose/MotionCut.h"
#include "compose/RouteBend.h"
#include "compose/TimeWarp.h"
#include "database/MotionDatabase.h"
#include "graph/GraphJson.h"

#include <QCoreApplication>
#include <QJsonArray>

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>

namespace ms {

namespace {

// Tr::tr, not a free tr(): lupdate files a call under the class it sits in unless the
// context comes from Q_DECLARE_TR_FUNCTIONS, and then its translation would never be found.
struct Tr
{
    Q_DECLARE_TR_FUNCTIONS(AutoComposer)
};

constexpr double kImpossible = std::numeric_limits<double>::infinity();

// A candidate as the composer weighs it: its clip cut to the widened span and the body's state
// where the clip starts and ends.
struct Candidate
{
    int index = 0;
    const SearchResult *result = nullptr;
    Motion clip;
    int first = 0, last = 0;
    BodyState start, end;
};

// The ends of frames first..last of `motion` moved outwards by up to `before` and `after`
// seconds, each to the frame where the body moves least about its root (the double support
// between steps, the hold before or after a gesture): where a whole step or gesture starts
// and ends.
std::pair<int, int> wholeAction(const Motion &motion, int first, int last, double before,
                                double after)
{
    if (before <= 0 && after <= 0)
        return {first, last};
    const Result<HumanoidMap> map = HumanoidMap::detect(motion);
    if (!map)
        return {first, last};
    const int from = std::max(0, first - int(std::lround(before * motion.fps())));
    const int to = std::min(motion.frameCount() - 1, last + int(std::lround(after * motion.fps())));
    Result<Motion> around = cut(motion, from, to);
    if (!around)
        return {first, last};
    const std::vector<double> speed = jointSpeed(bodyFramePoses(*around, *map), motion.fps(), 0.05);
    auto quietest = [&](int a, int b) { // frames of the motion, a <= b
        int best = a;
        for (int f = a; f <= b; ++f)
            if (speed[size_t(f - from)] < speed[size_t(best - from)])
                best = f;
        return best;
    };
    return {quietest(from, first), quietest(last, to)};
}

Result<Candidate> readCandidate(const MotionDatabase &database, const SearchResult &result,
                                const ClipLoader &loader, double marginSeconds,
                                std::pair<double, double> reach)
{
    using R = Result<Candidate>;
    if (result.motion < 0 || result.motion >= database.motionCount())
        return R::failure(
            Tr::tr("result for motion %1, which the database does not hold").arg(result.motion));
    const DatabaseMotion &entry = database.motion(result.motion);
    const Result<Motion> source = loader(entry.path, entry.take);
    if (!source)
        return R::failure(source.error());
    Candidate c;
    c.result = &result;
    const int margin = int(std::lround(marginSeconds * source->fps()));
    c.first = std::max(0, result.startFrame - margin);
    c.last = std::min(source->frameCount() - 1, result.endFrame + margin);
    std::tie(c.first, c.last) = wholeAction(*source, c.first, c.last, reach.first, reach.second);
    Result<Motion> clip = cut(*source, c.first, c.last);
    if (!clip)
        return R::failure(clip.error());
    c.clip = std::move(*clip);
    const Result<BodyState> start = bodyStateAt(c.clip, 0);
    const Result<BodyState> end = bodyStateAt(c.clip, c.clip.frameCount() - 1);
    if (!start || !end)
        return R::failure(start ? end.error() : start.error());
    c.start = *start;
    c.end = *end;
    return c;
}

// The candidates of one segment that could be read, or why none could.
Result<std::vector<Candidate>>
readSegment(const MotionDatabase &database, const std::vector<SearchResult> &results,
            const ClipLoader &loader, const AutoComposeOptions &options, int segment, int segments)
{
    // On the sketch's timing the time between two segments is the sketch's: a clip reaches
    // out to its whole action only where it begins or ends the composition.
    const bool timed = options.followTiming && options.keyTimes.size() == size_t(segments);
    const std::pair reach{!timed || segment == 0 ? options.wholeActionSeconds : 0.0,
                          !timed || segment == segments - 1 ? options.wholeActionSeconds : 0.0};
    std::vector<Candidate> read;
    QString firstError = Tr::tr("the search found nothing");
    for (size_t k = 0; k < results.size() && int(k) < options.top; ++k) {
        Result<Candidate> c =
            readCandidate(database, results[k], loader, options.marginSeconds, reach);
        if (!c) {
            if (read.empty())
                firstError = c.error();
            continue;
        }
        c->index = int(k);
        read.push_back(std::move(*c));
    }
    if (read.empty())
        return Result<std::vector<Candidate>>::failure(
            Tr::tr("segment %1 has no clip to use: %2").arg(segment + 1).arg(firstError));
    return read;
}

// Far above any transition cost (those are a few body heights at most), yet finite, so that
// one clip whose matched spans overlap is still used where nothing else can follow.
constexpr double kOverlapPenalty = 1e4;

double junctionCost(const Candidate &a, const Candidate &b, TransitionCost *parts)
{
    if (!skeletonMismatch(a.clip, b.clip).isEmpty())
        return kImpossible;
    *parts = transitionCost(a.end, b.start);
    // The same frames played twice are no continuation.
    const bool overlapping = a.result->motion == b.result->motion &&
                             a.result->startFrame <= b.result->endFrame &&
                             b.result->startFrame <= a.result->endFrame;
    return parts->total() + (overlapping ? kOverlapPenalty : 0.0);
}

// The skeleton of the first segment's first result that can be read, as a database clip.
Result<std::shared_ptr<const Character>>
firstClipSkeleton(const MotionDatabase &database,
                  const std::vector<std::vector<SearchResult>> &candidates,
                  const ClipLoader &loader)
{
    using R = Result<std::shared_ptr<const Character>>;
    QString firstError = Tr::tr("the search found nothing");
    for (const SearchResult &result : candidates.front()) {
        if (result.motion < 0 || result.motion >= database.motionCount())
            continue;
        const DatabaseMotion &entry = database.motion(result.motion);
        R character = Character::ofClip(loader, entry.path, entry.take);
        if (character)
            return character;
        firstError = character.error();
    }
    return R::failure(Tr::tr("segment 1 has no clip to use: %1").arg(firstError));
}

// The blend into `b`: the shortest continuous one in the bounds, else the longest allowed,
// never more than `available` frames of a (what a's own blend in left) or b's length.
JunctionChoice chooseBlend(const Motion &a, const Motion &b, int available,
                           const AutoComposeOptions &options)
{
    JunctionChoice j;
    const int shortest = int(std::lround(options.shortestBlendSeconds * a.fps()));
    const int longest = std::min(
        {int(std::lround(options.longestBlendSeconds * a.fps())), available, b.frameCount()});
    const int continuous = shortestContinuousBlend(a, b, longest, std::min(shortest, longest));
    j.continuous = continuous >= 0;
    j.blendFrames = std::clamp(j.continuous ? continuous : longest, 0, std::max(longest, 0));
    j.ownStep = std::max(largestStep(a), largestStep(b));
    if (const Result<Motion> cutHard = blended(a, b, 0))
        j.hardCutJump = measureTransition(*cutHard, a.frameCount() - 1, a.frameCount()).largestJump;
    return j;
}

// A segment's Warp: the matched frames of its clip's source (keys) and, for each, the output
// frames from the first key's at which the sketch's timing puts it; with the clip playing from
// source frame `first`.
struct WarpPlan
{
    QList<int> keys, times;
    std::vector<int> queries; // the query keyframe of each key
    int frames = 0;           // what the Warp plays
};

WarpPlan planWarp(const Candidate &c, const std::vector<double> &times, int first, bool follow,
                  int head = -1)
{
    WarpPlan plan;
    const double fps = c.clip.fps();
    std::vector<std::pair<int, int>> matches = c.result->matches;
    std::sort(matches.begin(), matches.end());
    for (const auto &[q, frame] : matches) {
        if (q < 0 || q >= int(times.size()) || frame < first || frame > c.last ||
            (!plan.keys.isEmpty() && frame <= plan.keys.back()))
            continue;
        const double from =
            plan.queries.empty() ? times[size_t(q)] : times[size_t(plan.queries[0])];
        plan.keys << frame;
        plan.times << std::max(plan.times.isEmpty() ? 0 : plan.times.back(),
                               int(std::lround((times[size_t(q)] - from) * fps)));
        plan.queries.push_back(q);
    }
    plan.frames = c.last - first + 1;
    if (follow && !plan.keys.isEmpty()) {
        // Its length as the Warp node will play it.
        std::vector<double> inClip, at(plan.times.begin(), plan.times.end());
        for (const int key : plan.keys)
            inClip.push_back(key - first);
        if (const Result<TimeMap> map = TimeMap::fromFirstKey(inClip, at, head, plan.frames))
            plan.frames = map->outputFrames();
    }
    return plan;
}

// The parameters of segment s's Warp for `plan`, its head stretched to `head` frames (or as
// captured, -1): the keys and their times, and the drawings and sketch keyframes they follow.
QVariantMap warpParameters(const WarpPlan &plan, int head, size_t s,
                           const AutoComposeOptions &options)
{
    QVariantMap warp{{u"keys"_qs, QVariant::fromValue(plan.keys)},
                     {u"times"_qs, QVariant::fromValue(plan.times)},
                     {u"timing"_qs, options.followTiming ? 1 : 0},
                     {u"head"_qs, head}};
    if (s < options.drawings.size() && options.followDrawing > 0) {
        QList<double> drawn;
        for (const int q : plan.queries)
            (size_t(q) < options.drawings[s].size() ? options.drawings[s][size_t(q)] : DrawnPose())
                .appendTo(drawn);
        warp.insert(u"drawings"_qs, QVariant::fromValue(drawn));
        warp.insert(u"follow"_qs, std::min(1.0, options.followDrawing));
    }
    if (s < options.sketchKeyframes.size()) {
        QList<int> keyframes;
        for (const int q : plan.queries)
            if (size_t(q) < options.sketchKeyframes[s].size())
                keyframes << options.sketchKeyframes[s][size_t(q)];
        if (keyframes.size() == plan.keys.size())
            warp.insert(u"keyframes"_qs, QVariant::fromValue(keyframes));
    }
    return warp;
}

} // namespace

Result<Composition> AutoComposer::compose(const MotionDatabase &database,
                                          const std::vector<std::vector<SearchResult>> &candidates,
                                          ClipLoader loader, const AutoComposeOptions &options)
{
    using R = Result<Composition>;
    if (candidates.empty())
        return R::failure(Tr::tr("nothing to compose: the sketch has no segments"));
    if (!loader)
        return R::failure(Tr::tr("no way to read the clips (no loader)"));
    // Cuts, clips and blends are chosen on the database's own skeleton, so that one sketch
    // gives the same edit on every character; only what the graph plays is put on the
    // character.
    const Result<std::shared_ptr<const Character>> ownSkeleton =
        firstClipSkeleton(database, candidates, loader);
    if (!ownSkeleton)
        return R::failure(ownSkeleton.error());
    const ClipLoader files = loader;
    loader = loaderOnto(std::move(loader), *ownSkeleton);
    const int segments = int(candidates.size());
    const size_t count = candidates.size();
    std::vector<std::vector<Candidate>> pool;
    for (int s = 0; s < segments; ++s) {
        Result<std::vector<Candidate>> read =
            readSegment(database, candidates[size_t(s)], loader, options, s, segments);
        if (!read)
            return R::failure(read.error());
        pool.push_back(std::move(*read));
    }

    // Viterbi over the segments: best[s][c] is the cheapest way to end segment s on
    // candidate c, back[s][c] the previous segment's candidate on that way.
    std::vector<std::vector<double>> best(count);
    std::vector<std::vector<int>> back(count);
    std::vector<std::vector<std::vector<TransitionCost>>> parts(count);
    for (const Candidate &c : pool[0])
        best[0].push_back(c.result->cost);
    for (size_t s = 1; s < size_t(segments); ++s) {
        parts[s].assign(pool[s - 1].size(), std::vector<TransitionCost>(pool[s].size()));
        for (size_t c = 0; c < pool[s].size(); ++c) {
            double cheapest = kImpossible;
            int from = -1;
            for (size_t p = 0; p < pool[s - 1].size(); ++p) {
                // Tested apart from the weight: with λ = 0 an impossible junction would weigh
                // 0 · ∞, which is no number at all.
                const double junction = junctionCost(pool[s - 1][p], pool[s][c], &parts[s][p][c]);
                if (junction == kImpossible)
                    continue;
                const double cost = best[s - 1][p] + options.transitionWeight * junction;
                if (cost < cheapest) {
                    cheapest = cost;
                    from = int(p);
                }
            }
            best[s].push_back(cheapest + pool[s][c].result->cost);
            back[s].push_back(from);
        }
    }
    const auto last = std::min_element(best.back().begin(), best.back().end());
    if (*last == kImpossible)
        return R::failure(Tr::tr("the segments' clips could not be put on one skeleton"));
    std::vector<int> chosen(count);
    chosen.back() = int(last - best.back().begin());
    for (size_t s = size_t(segments) - 1; s > 0; --s)
        chosen[s - 1] = back[s][size_t(chosen[s])];

    // Without a character, the composition plays on the first segment's chosen clip's skeleton,
    // as a project's does (characterOf) and the window's graph does.
    std::shared_ptr<const Character> character = options.character;
    if (!character) {
        const DatabaseMotion &first = database.motion(pool[0][size_t(chosen[0])].result->motion);
        const Result<std::shared_ptr<const Character>> chosenSkeleton =
            Character::ofClip(files, first.path, first.take);
        character = chosenSkeleton ? *chosenSkeleton : *ownSkeleton;
    }
    const ClipLoader plays = character == *ownSkeleton ? loader : loaderOnto(files, character);
    Composition out{MotionGraph(plays), 0, {}, {}, 0, 0, nullptr, character};
    QList<int> blends;
    int available = 0;
    // With the sketch's times, output frames are counted so that the first segment's first
    // keyframe plays where its clip has it; every other keyframe plays at its time from there.
    const bool warped = options.keyTimes.size() == size_t(segments);
    double origin = 0;
    int start = 0, previousFrames = 0; // where the segment's clip starts; the previous one's length
    std::vector<WarpPlan> plans;
    for (size_t s = 0; s < size_t(segments); ++s) {
        const Candidate &c = pool[s][size_t(chosen[s])];
        const DatabaseMotion &entry = database.motion(c.result->motion);
        SegmentChoice choice{c.index, *c.result, entry.path, entry.take, entry.label,
                             c.first, c.last,    0,          0,          {}};
        choice.clipNode = *out.graph.addNode(NodeKind::Clip, QPointF(0, 140.0 * double(s)),
                                             {{u"path"_qs, entry.path},
                                              {u"take"_qs, entry.take},
                                              {u"label"_qs, entry.label},
                                              {u"in"_qs, c.first},
                                              {u"out"_qs, c.last}});
        out.searchCost += c.result->cost;
        int blend = 0;
        if (s > 0) {
            const Candidate &previous = pool[s - 1][size_t(chosen[s - 1])];
            JunctionChoice j = chooseBlend(previous.clip, c.clip, available, options);
            j.cost = parts[s][size_t(chosen[s - 1])][size_t(chosen[s])];
            out.transitionCost += j.cost.total();
            blend = j.blendFrames;
            out.junctions.push_back(j);
        }
        int frames = c.clip.frameCount();
        if (warped) {
            // Between its keys a Warp plays the sketch's timing; the first key lands at its
            // time by where the clip starts (its head plays as captured, so that trimming it
            // on the timeline shortens it).
            const std::vector<double> &times = options.keyTimes[s];
            int first = c.first, stretch = -1;
            // Where the clip starts follows from the blend into it, which must fit the clip
            // as warped: placed again, once, when a sped-up clip is shorter than its blend.
            auto place = [&](int from) {
                first = c.first;
                stretch = -1;
                WarpPlan plan = planWarp(c, times, c.first, options.followTiming);
                if (plan.keys.isEmpty())
                    return plan;
                const int key = plan.keys.front();
                const double at = times[size_t(plan.queries.front())] * c.clip.fps();
                if (s == 0) {
                    origin = (key - c.first) - at;
                } else if (options.followTiming) {
                    const int head = int(std::lround(origin + at)) - from;
                    first = std::clamp(key - head, 0, std::max(0, key - blend));
                    // A clip with too little before its first key stretches what it has.
                    stretch = first == 0 && head > key ? head : -1;
                    if (first != c.first || stretch >= 0)
                        plan = planWarp(c, times, first, true, stretch);
                }
                return plan;
            };
            // Places the segment after a blend of `blend` frames: its clip's in point, its
            // Warp (made again when placed again) and how long that plays.
            const int previousStart = start;
            WarpPlan plan;
            auto build = [&]() {
                if (s > 0) {
                    blend = std::clamp(blend, 0, available);
                    start = previousStart + previousFrames - blend;
                }
                plan = place(start);
                if (s > 0 && plan.frames < blend) {
                    start += blend - plan.frames;
                    blend = plan.frames;
                    plan = place(start);
                }
                frames = plan.frames;
                choice.first = first;
                (void)out.graph.setParameter(choice.clipNode, u"in"_qs, first);
                if (choice.warpNode)
                    (void)out.graph.removeNode(choice.warpNode);
                choice.warpNode =
                    *out.graph.addNode(NodeKind::Warp, QPointF(150, 140.0 * double(s)),
                                       warpParameters(plan, stretch, s, options), choice.warpNode);
                out.graph.connect({choice.clipNode, choice.warpNode, 0});
                // How long the Warp plays depends on the poses it bends (no joint is sped up
                // past its clip's fastest): read off the node itself, which the graph keeps.
                GraphEvaluation played = out.graph.evaluate(choice.warpNode);
                if (played.ok() && played.result->motion.frameCount() != frames) {
                    frames = played.result->motion.frameCount();
                    if (s > 0 && frames < blend) {
                        start += blend - frames;
                        blend = frames;
                    }
                }
                return played;
            };
            const GraphEvaluation played = build();
            // The blend was judged on the clips as captured; what joins is the clips as they
            // play (retimed, bent), so it is judged again on those, and the segment placed
            // again when that asks for another length.
            if (s > 0 && played.ok()) {
                const GraphEvaluation before =
                    out.graph.lastEvaluation(out.segments[s - 1].warpNode);
                if (before.ok()) {
                    JunctionChoice j = chooseBlend(before.result->motion, played.result->motion,
                                                   available, options);
                    j.cost = out.junctions.back().cost;
                    const bool again = j.blendFrames != blend;
                    blend = j.blendFrames;
                    out.junctions.back() = j;
                    if (again)
                        build();
                }
            }
            if (s > 0)
                out.junctions.back().blendFrames = blend;
            previousFrames = frames;
            plans.push_back(std::move(plan));
        }
        if (s > 0)
            blends << blend;
        available = frames - blend;
        out.segments.push_back(std::move(choice));
    }
    // What plays each segment: its Warp, or its Clip.
    auto player = [&out](int s) {
        const SegmentChoice &c = out.segments[size_t(s)];
        return c.warpNode ? c.warpNode : c.clipNode;
    };

    const double middle = 70.0 * (segments - 1);
    const bool routed = !options.route.empty();
    const int output = *out.graph.addNode(NodeKind::Output, QPointF(routed ? 700 : 560, middle));
    int played = player(0);
    if (segments > 1) {
        played = *out.graph.addNode(
            NodeKind::Concatenate, QPointF(300, middle),
            {{u"inputs"_qs, segments}, {u"blends"_qs, QVariant::fromValue(blends)}});
        for (int s = 0; s < segments; ++s)
            out.graph.connect({player(s), played, s});
    }
    if (routed) {
        QList<int> pinned;
        QList<double> at;
        for (const FloorPath::Pin &pin : options.route.pins) {
            pinned << pin.keyframe;
            at << pin.at;
        }
        // (A route the node refuses, a point beyond 10 km or a pin past its end, is said.)
        const Result<int> route = out.graph.addNode(
            NodeKind::Route, QPointF(segments > 1 ? 450 : 300, middle),
            {{u"points"_qs, QVariant::fromValue(RouteBend::toNumbers(options.route.points))},
             {u"keyframes"_qs, QVariant::fromValue(pinned)},
             {u"at"_qs, QVariant::fromValue(at)}});
        if (!route)
            return R::failure(route.error());
        out.routeNode = *route;
        out.graph.connect({played, out.routeNode, 0});
        played = out.routeNode;
    }
    out.graph.connect({played, output, 0});
    const GraphEvaluation evaluated = out.graph.evaluate();
    if (!evaluated.ok())
        return R::failure(evaluated.error);
    out.motion = evaluated.result;
    // The output marks every Warp's keys in the order the segments play.
    size_t next = 0;
    for (size_t s = 0; s < plans.size(); ++s)
        for (const int q : plans[s].queries)
            if (next < out.motion->keyFrames.size())
                out.segments[s].keyFrames.emplace_back(q, out.motion->keyFrames[next++].frame);
    const std::vector<TransitionQuality> quality = transitionQuality(*out.motion);
    for (size_t j = 0; j < out.junctions.size() && j < quality.size(); ++j) {
        out.junctions[j].quality = quality[j];
        // The clips as they play (retimed, their poses bent towards the drawings), on the
        // skeleton the output has: what a blend's steps are to be measured against.
        const GraphEvaluation a = out.graph.lastEvaluation(player(int(j)));
        const GraphEvaluation b = out.graph.lastEvaluation(player(int(j) + 1));
        if (a.result && b.result)
            out.junctions[j].ownStep =
                std::max(largestStep(a.result->motion), largestStep(b.result->motion));
    }
    return out;
}

QJsonObject Composition::toJson() const
{
    QJsonArray segmentsJson, junctionsJson;
    for (const SegmentChoice &s : segments)
        segmentsJson.append(QJsonObject{{u"path"_qs, s.path},
                                        {u"take"_qs, s.take},
                                        {u"label"_qs, s.label},
                                        {u"rank"_qs, s.candidate + 1},
                                        {u"cost"_qs, s.result.cost},
                                        {u"start_frame"_qs, s.result.startFrame},
                                        {u"end_frame"_qs, s.result.endFrame},
                                        {u"clip_first"_qs, s.first},
                                        {u"clip_last"_qs, s.last},
                                        {u"node"_qs, s.clipNode}});
    for (const JunctionChoice &j : junctions)
        junctionsJson.append(
            QJsonObject{{u"blend_frames"_qs, j.blendFrames},
                        {u"continuous"_qs, j.continuous},
                        {u"pose_cost"_qs, j.cost.pose},
                        {u"velocity_cost"_qs, j.cost.velocity},
                        {u"largest_jump"_qs, j.quality.largestJump},
                        {u"jump_frame"_qs, j.quality.jumpFrame},
                        {u"own_step"_qs, j.ownStep},
                        {u"hard_cut_jump"_qs, j.hardCutJump},
                        {u"foot_sliding_per_frame"_qs, j.quality.footSlidingPerFrame}});
    QJsonObject json{{u"segments"_qs, segmentsJson},
                     {u"junctions"_qs, junctionsJson},
                     {u"search_cost"_qs, searchCost},
                     {u"transition_cost"_qs, transitionCost},
                     {u"graph"_qs, GraphJson::write(graph)}};
    if (character)
        json[u"character"_qs] = QJsonObject{{u"path"_qs, character->path()},
                                            {u"take"_qs, character->take()},
                                            {u"name"_qs, character->name()}};
    if (motion) {
        json[u"frames"_qs] = motion->motion.frameCount();
        json[u"fps"_qs] = motion->motion.fps();
        json[u"notes"_qs] = QJsonArray::fromStringList(motion->notes);
    }
    return json;
}

} // namespace ms
