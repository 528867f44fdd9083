// Composition quality on real clips (issue 7's table): pairs of Bandai Namco clips of different
// classes composed as the app's Generate and `motionsketch-cli compose` compose them
// (AutoComposer over real search results), and per transition the largest joint jump and the
// foot sliding with the chosen blend, as a hard cut, and in the source clips themselves.
//
// Each pair's two segments are queried by example (three keyframes of a clip of the class, at
// 20/50/80% of its keyframes, that clip excluded) within the clip's dataset and class, so the
// composer chooses among real, differently matched candidates of the intended classes.

#include "BenchData.h"
#include "compose/Character.h"
#include "compose/MotionCut.h"
#include "compose/MotionSequence.h"
#include "compose/Retarget.h"
#include "compose/TransitionQuality.h"
#include "graph/AutoComposer.h"
#include "graph/ClipLoader.h"
#include "humanoid/HumanoidMap.h"
#include "motion/ForwardKinematics.h"
#include "search/Query.h"
#include "search/SearchEngine.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QTemporaryDir>

#include <algorithm>

#include <cmath>
#include <cstdio>
#include <limits>

using namespace ms;

namespace {

// Bandai Namco BVH offsets and positions are centimetres (the Hips sit about 90 above the
// floor, a thigh is about 40 long); checked on the data by centimetresPerUnit() below.
constexpr double kCentimetersPerUnit = 1.0;

// A transition to compose: a clip of class `from` followed by one of class `into`.
struct PairSpec
{
    int dataset;
    const char *from;
    const char *into;
};

// Fourteen pairs of different classes, seven per dataset: locomotion into actions, and back.
constexpr PairSpec kPairs[] = {
    {1, "walk", "punch"},
    {1, "run", "kick"},
    {1, "dash", "slash"},
    {1, "walk", "bow"},
    {1, "walk-back", "byebye"},
    {1, "run", "call"},
    {1, "dash", "guide"},
    {2, "walk", "wave-right-hand"},
    {2, "run", "raise-up-both-hands"},
    {2, "walk-turn-left", "wave-both-hands"},
    {2, "walk", "raise-up-left-hand"},
    {2, "walk-turn-right", "wave-left-hand"},
    {2, "run", "walk"},
    {2, "raise-up-right-hand", "run"},
};

int datasetOf(const DatabaseMotion &m)
{
    return m.path.contains(u"dataset-1_"_qs) ? 1 : 2;
}

// The clip a class is queried with: its first "normal" clip by path (the neutral style), else
// its first clip; -1 when the dataset has no such class.
int exampleClip(const MotionDatabase &db, int dataset, const QString &label)
{
    int chosen = -1;
    auto better = [&](int i) {
        if (chosen < 0)
            return true;
        const bool normal = db.motion(i).path.contains(u"_normal_"_qs);
        const bool chosenNormal = db.motion(chosen).path.contains(u"_normal_"_qs);
        return normal != chosenNormal ? normal : db.motion(i).path < db.motion(chosen).path;
    };
    for (int i = 0; i < db.motionCount(); ++i)
        if (datasetOf(db.motion(i)) == dataset && db.motion(i).label == label && better(i))
            chosen = i;
    return chosen;
}

// The candidates of one segment: the class's clips ranked against three keyframes of the
// example. The example is left out unless it is the class's only clip (dataset 1's kick).
std::vector<SearchResult> candidates(const MotionDatabase &db, ClipCache &files, int example,
                                     int top)
{
    const DatabaseMotion &source = db.motion(example);
    const Result<Motion> motion = files.load(source.path, source.take);
    const int n = int(source.keyframes.size());
    if (!motion || n == 0)
        return {};
    const Result<Query> query = Query::fromMotion(
        *motion, {source.keyframes[size_t(n * 20 / 100)], source.keyframes[size_t(n * 50 / 100)],
                  source.keyframes[size_t(std::min(n - 1, n * 80 / 100))]});
    if (!query)
        return {};
    int classSize = 0;
    for (int i = 0; i < db.motionCount(); ++i)
        classSize +=
            datasetOf(db.motion(i)) == datasetOf(source) && db.motion(i).label == source.label;
    SearchOptions options;
    options.top = top;
    if (classSize > 1)
        options.exclude = {source.path};
    options.accept = [&](const DatabaseMotion &m) {
        return datasetOf(m) == datasetOf(source) && m.label == source.label;
    };
    return SearchEngine::search(db, *query, options);
}

// Foot sliding per planted foot and frame: the horizontal travel of ankles that
// measureTransition counts as planted, over the steps they were planted in. NaN with no
// planted step (nothing to slide).
double slidingPerPlantedStep(const TransitionQuality &q)
{
    return q.contactSteps > 0 ? q.footSliding / q.contactSteps
                              : std::numeric_limits<double>::quiet_NaN();
}

// Sums two measurements' sliding, as if one stretch: the two source clips around a junction.
TransitionQuality combined(TransitionQuality a, const TransitionQuality &b)
{
    a.footSliding += b.footSliding;
    a.contactSteps += b.contactSteps;
    return a;
}

// How the two source clips slide by themselves over the frames a blend of `frames` overlaps
// (the last of `from`, the first of `into`): the noise floor of the sliding measure, which
// counts a foot rolling from heel to toe as a little sliding too.
TransitionQuality sourceSliding(const Motion &from, const Motion &into, int frames)
{
    const int steps = std::max(frames, 1);
    const int last = from.frameCount() - 1;
    return combined(measureTransition(from, last - steps, last), measureTransition(into, 0, steps));
}

// A clip's leg, trunk and neck length in centimetres: about 130 for an adult when the unit
// above is right, so a wrong guess shows in the table's header.
double bodyCentimeters(const Motion &clip)
{
    const Result<HumanoidMap> map = HumanoidMap::detect(clip);
    return map ? bodyHeight(map->stickPose(worldPositions(clip, 0))) * kCentimetersPerUnit : 0;
}

QString shortName(const QString &path)
{
    return path.section(u'/', -1).section(u'_', 1).section(u'.', 0, 0);
}

QString cell(double value, int decimals = 2)
{
    return std::isnan(value) ? u"-"_qs : QString::number(value, 'f', decimals);
}

// One composed pair's row, or the reason it could not be composed.
struct Row
{
    QString from, into;
    int blendFrames = 0;
    double jump = 0, ownStep = 0, cutJump = 0;
    double slideBlend = 0, slideCut = 0, slideSources = 0;
    bool continuous = false;
    QString error;
};

Row composePair(const MotionDatabase &db, ClipCache &files, const PairSpec &pair)
{
    Row row;
    const int from = exampleClip(db, pair.dataset, QString::fromLatin1(pair.from));
    const int into = exampleClip(db, pair.dataset, QString::fromLatin1(pair.into));
    if (from < 0 || into < 0) {
        row.error = u"no clip of the class in the dataset"_qs;
        return row;
    }
    const AutoComposeOptions options; // the app's and the CLI's defaults
    const Result<Composition> c = AutoComposer::compose(
        db, {candidates(db, files, from, options.top), candidates(db, files, into, options.top)},
        files.loader(), options);
    if (!c) {
        row.error = c.error();
        return row;
    }
    std::vector<Motion> clips;
    for (const SegmentChoice &s : c->segments)
        clips.push_back(*cut(*files.load(s.path, s.take), s.first, s.last));
    const JunctionChoice &j = c->junctions.front();
    row.from = shortName(c->segments[0].path);
    row.into = shortName(c->segments[1].path);
    row.blendFrames = j.blendFrames;
    row.jump = j.quality.largestJump * kCentimetersPerUnit;
    row.ownStep = j.ownStep * kCentimetersPerUnit;
    row.continuous = j.quality.largestJump <= j.ownStep;
    row.slideBlend = slidingPerPlantedStep(j.quality) * kCentimetersPerUnit;

    // The same two clips as a hard cut, measured over as many steps as the blend, centred on
    // the cut, so that the sliding compares.
    const Result<ComposedMotion> hard = concatenated(clips, {0});
    if (hard) {
        const int start = hard->transitions.front().start;
        row.cutJump = transitionQuality(*hard).front().largestJump * kCentimetersPerUnit;
        row.slideCut =
            slidingPerPlantedStep(measureTransition(hard->motion, start - j.blendFrames / 2 - 1,
                                                    start + (j.blendFrames + 1) / 2)) *
            kCentimetersPerUnit;
    }
    row.slideSources = slidingPerPlantedStep(sourceSliding(clips[0], clips[1], j.blendFrames)) *
                       kCentimetersPerUnit;
    return row;
}

void printTable(const std::vector<Row> &rows)
{
    std::printf("| pair (from → into) | blend frames | largest jump, blend | own largest step "
                "| largest jump, hard cut | sliding, blend | sliding, hard cut | sliding, "
                "sources | continuous |\n|---|---|---|---|---|---|---|---|---|\n");
    for (const Row &r : rows) {
        if (!r.error.isEmpty()) {
            std::printf("| %s → %s | %s | | | | | | | |\n", qPrintable(r.from), qPrintable(r.into),
                        qPrintable(r.error));
            continue;
        }
        std::printf("| %s → %s | %d | %s | %s | %s | %s | %s | %s | %s |\n", qPrintable(r.from),
                    qPrintable(r.into), r.blendFrames, qPrintable(cell(r.jump)),
                    qPrintable(cell(r.ownStep)), qPrintable(cell(r.cutJump)),
                    qPrintable(cell(r.slideBlend, 3)), qPrintable(cell(r.slideCut, 3)),
                    qPrintable(cell(r.slideSources, 3)), r.continuous ? "yes" : "**no**");
    }
}

// Means over the composed rows, ignoring rows without planted feet for the sliding columns.
void printSummary(const std::vector<Row> &rows)
{
    int n = 0, continuous = 0;
    double jump = 0, cutJump = 0;
    double slide[3] = {0, 0, 0};
    int slideRows = 0;
    for (const Row &r : rows) {
        if (!r.error.isEmpty())
            continue;
        ++n;
        continuous += r.continuous;
        jump += r.jump;
        cutJump += r.cutJump;
        if (std::isnan(r.slideBlend) || std::isnan(r.slideCut) || std::isnan(r.slideSources))
            continue;
        ++slideRows;
        slide[0] += r.slideBlend;
        slide[1] += r.slideCut;
        slide[2] += r.slideSources;
    }
    std::printf("\n%d pairs composed, %d continuous. Mean largest jump: %.2f cm blended, %.2f cm "
                "as a hard cut. Mean sliding (%d pairs with planted feet): %.3f blended, %.3f "
                "hard cut, %.3f in the sources (cm per planted foot per frame).\n",
                n, continuous, n ? jump / n : 0, n ? cutJump / n : 0, slideRows,
                slideRows ? slide[0] / slideRows : 0, slideRows ? slide[1] / slideRows : 0,
                slideRows ? slide[2] / slideRows : 0);
}

double median(std::vector<double> values)
{
    if (values.empty())
        return 0;
    std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
    return values[values.size() / 2];
}

// Putting the motions on a character: retargeting time per 1,000 frames, over the clips the
// pairs use, and composing each pair with a character against composing it on the clips' own
// skeleton (the median of five runs each, in one run of the benchmark).
void printCharacterTable(const MotionDatabase &db, ClipCache &files, const QString &rigPath)
{
    const Result<Character> character = Character::load(rigPath);
    if (!character) {
        std::printf("\nNo character table: %s\n", qPrintable(character.error()));
        return;
    }
    auto rig = std::make_shared<const Character>(*character);
    double retargetMs = 0;
    qint64 frames = 0;
    QElapsedTimer timer;
    std::vector<double> plainMs, onRigMs;
    for (const PairSpec &pair : kPairs) {
        const int from = exampleClip(db, pair.dataset, QString::fromLatin1(pair.from));
        const int into = exampleClip(db, pair.dataset, QString::fromLatin1(pair.into));
        if (from < 0 || into < 0)
            continue;
        for (const int clip : {from, into}) {
            const Result<Motion> source = files.load(db.motion(clip).path, 0);
            timer.start();
            const Result<Motion> onRig = retargeted(*source, character->rig());
            retargetMs += timer.nsecsElapsed() * 1e-6;
            frames += onRig ? source->frameCount() : 0;
        }
        AutoComposeOptions plain, withRig;
        withRig.character = rig;
        const std::vector<std::vector<SearchResult>> results = {
            candidates(db, files, from, plain.top), candidates(db, files, into, plain.top)};
        for (int run = 0; run < 5; ++run)
            for (auto [options, times] : {std::pair{&plain, &plainMs}, {&withRig, &onRigMs}}) {
                timer.start();
                const Result<Composition> c =
                    AutoComposer::compose(db, results, files.loader(), *options);
                if (c)
                    times->push_back(timer.nsecsElapsed() * 1e-6);
            }
    }
    std::printf("\nOn a character (%s, %d joints; the clips' Bandai skeleton has 27):\n\n"
                "| measure | value |\n|---|---|\n"
                "| retargeting, ms per 1,000 frames (%lld frames) | %.1f |\n"
                "| composing a pair, median ms, the clips' own skeleton | %.1f |\n"
                "| composing a pair, median ms, on the character | %.1f |\n"
                "| ratio, on the character / own skeleton | %.2f |\n",
                qPrintable(character->name()), character->rig().jointCount(), qlonglong(frames),
                frames ? 1000 * retargetMs / double(frames) : 0.0, median(plainMs), median(onRigMs),
                median(plainMs) > 0 ? median(onRigMs) / median(plainMs) : 0.0);
}

} // namespace

int main(int argc, char *argv[])
{
    QCoreApplication app(argc, argv);
    const QString folder = benchDataRoot(argc, argv) + u"/bandai-namco"_qs;
    QTemporaryDir dir;
    const Result<MotionDatabase> db = indexedBandai(folder, dir.filePath(u"catalog.sqlite"_qs));
    if (!db || db->motionCount() == 0) {
        std::fprintf(stderr, "bench_compose: no Bandai Namco data under %s%s%s\n",
                     qPrintable(folder), db ? "" : ": ", db ? "" : qPrintable(db.error()));
        return 1;
    }
    ClipCache files(db->folder());
    std::vector<Row> rows;
    for (const PairSpec &pair : kPairs)
        rows.push_back(composePair(*db, files, pair));

    const int example = exampleClip(*db, 1, u"walk"_qs);
    std::printf("Composed pairs of Bandai Namco clips (AutoComposer, default options: blends of "
                "0.2-1.0 s at 30 fps). Lengths in cm: the BVH unit is the centimetre "
                "(dataset-1 walk_normal_001: legs + trunk + neck %.0f cm). Jumps: the largest "
                "distance any joint moves in one frame across the transition. Sliding: "
                "horizontal travel of planted ankles, cm per planted foot per frame, over the "
                "blend's frames; the hard cut over as many frames centred on the cut; the "
                "sources over the frames the blend overlaps (the measure's noise floor). "
                "Continuous: the blend's largest jump is within the pair's own largest step.\n\n",
                example >= 0 ? bodyCentimeters(*files.load(db->motion(example).path, 0)) : 0.0);
    printTable(rows);
    printSummary(rows);
    // A rig of other names and proportions: the CMU actor's (its BVH conversion).
    printCharacterTable(*db, files, benchDataRoot(argc, argv) + u"/assimp-samples/01_01.bvh"_qs);
    return 0;
}
