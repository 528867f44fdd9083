// The retrieval benchmark of DESIGN.md: queries drawn from labelled Bandai Namco clips. For
// each query clip, 2 to 4 of its keyframe poses are drawn by the synthesiser from one random
// view (yaw 0-360 deg, pitch -20..30 deg; the figure turns in front of it as the clip turns)
// and searched within the clip's dataset with the clip
// excluded (and its poses kept out of the lifter). Side by side on the same queries:
//   (a) true 3D poses, the upper bound;
//   (b) the sketch pipeline: recognise, lift, search;
//   (c) the sketch pipeline without lifting: 2D features of the flat drawing;
//   (d) the drawn joints exactly, lifted: what a perfect recogniser would give;
//   (e) the sketch pipeline without ViewAgreement's re-ranking;
//   (f) true 3D poses with left and right unknown (each pose or its mirror image): the bound
//       for a drawing with no left-limb pen, which cannot tell wave-left from wave-right.
// Prints precision@1/5/10, mAP, recognition failures, 2D joint error and median query time,
// per class and overall, strict and merged labels, and P@10 by view (front, side, back); then
// recognition failures and joint errors per drawing style of the synthesiser.
// Last, the storyboards table (storyboards()) and the refusal table (refusals());
// `--storyboards`, `--partial` or `--refusals` as a third argument prints that table alone.
//   bench_sketch [DATA_DIR] [QUERIES_PER_CLASS] [--storyboards | --partial | --refusals]

#include "BenchData.h"
#include "Retrieval.h"
#include "analysis/PoseFeatures.h"
#include "database/MotionDatabase.h"
#include "database/MotionIndexer.h"
#include "search/SearchEngine.h"
#include "sketch/NonFigureSynthesizer.h"
#include "sketch/SketchFile.h"
#include "sketch/SketchQuery.h"
#include "sketch/SketchSynthesizer.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QMap>
#include <QTemporaryDir>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <numbers>
#include <random>

using namespace ms;

namespace {

struct Scores : RankingScores
{
    int keyframes = 0, failures = 0;
    double jointError = 0;
    int measured = 0;
    std::vector<double> times;

    double medianTime() const
    {
        if (times.empty())
            return 0;
        std::vector<double> t = times;
        std::nth_element(t.begin(), t.begin() + t.size() / 2, t.end());
        return t[t.size() / 2];
    }
    void print(const QString &name) const
    {
        const double n = std::max(1, queries);
        std::printf("| %-30s | %4d | %5.3f | %5.3f | %5.3f | %5.3f | %6.2f%% | %6.2f%% | %8.1f |\n",
                    qPrintable(name), queries, p1 / n, p5 / n, p10 / n, ap / n,
                    keyframes ? 100.0 * failures / keyframes : 0.0,
                    measured ? 100.0 * jointError / measured : 0.0, medianTime());
    }
};

void header(const char *title)
{
    std::printf("\n%s\n\n| %-30s | %4s | %5s | %5s | %5s | %5s | %7s | %7s | %8s |\n"
                "|%s|------|-------|-------|-------|-------|---------|---------|----------|\n",
                title, "class", "n", "P@1", "P@5", "P@10", "mAP", "failed", "2D err", "ms/query",
                std::string(32, '-').c_str());
}

// Distances of the recognised joints to the drawn ones, in pixels, each under its best
// left/right reading (the recogniser cannot know which drawn arm is the left one); the joints
// within tolerance pixels are counted in the reading with the smallest worst distance, as
// test_recogniser counts them.
struct JointErrors
{
    double mean = 1e18, worst = 1e18;
    int within = 0;
};

JointErrors jointErrors(const RecognizedFigure &figure, const SketchJoints &truth, double tolerance)
{
    JointErrors best;
    for (int swapArms = 0; swapArms < 2; ++swapArms)
        for (int swapLegs = 0; swapLegs < 2; ++swapLegs) {
            double sum = 0, worst = 0;
            int within = 0;
            for (StickJoint j : kSketchJoints) {
                const double d =
                    (figure.joints[toIndex(readingOf(j, swapArms, swapLegs))] - truth[toIndex(j)])
                        .norm();
                sum += d;
                worst = std::max(worst, d);
                within += d <= tolerance;
            }
            best.mean = std::min(best.mean, sum / kSketchJointCount);
            if (worst < best.worst) {
                best.worst = worst;
                best.within = within;
            }
        }
    return best;
}

// Recognition of the synthesiser's drawings by how the hand drew them: a keyframe counts under
// every style it shows.
struct StyleScores
{
    int keyframes = 0, failures = 0, measured = 0, within = 0;
    int jointsWithin = 0; // of the measured keyframes' kSketchJointCount joints each
    double error = 0;     // mean joint error, figure heights, summed over the measured
    std::vector<double> times;
};

enum Style {
    AllStyles,
    HeadCircle,
    HeadOpenLoop,
    HeadScribble,
    HeadNone,
    ArmsAsOneLine,
    LegsAsOneStroke,
    TrunkWithLeg,
    NeckWithTrunk,
    LimbInTwoStrokes,
    EveryLimbApart,
    FrontView,
    SideView,
    BackView,
    StyleCount
};
const char *const kStyleNames[] = {"every keyframe",
                                   "head: circle",
                                   "head: open loop",
                                   "head: filled scribble",
                                   "head: not drawn",
                                   "both arms as one line",
                                   "both legs as one inverted V",
                                   "trunk and a leg in one stroke",
                                   "neck and trunk in one stroke",
                                   "a limb in two strokes",
                                   "each limb one stroke of its own",
                                   "front view (yaw within 45 deg)",
                                   "side view",
                                   "back view (within 45 deg)"};
static_assert(std::size(kStyleNames) == StyleCount, "a name for every style");

std::vector<Style> stylesOf(const SynthesisedKeyframe &drawn, int view)
{
    std::vector<Style> styles{AllStyles, Style(HeadCircle + int(drawn.head)),
                              Style(FrontView + view)};
    if (drawn.armsAsOneLine)
        styles.push_back(ArmsAsOneLine);
    if (drawn.legsAsOneStroke)
        styles.push_back(LegsAsOneStroke);
    if (drawn.trunkWithLeg)
        styles.push_back(TrunkWithLeg);
    if (drawn.neckWithTrunk)
        styles.push_back(NeckWithTrunk);
    if (drawn.limbsInTwoStrokes > 0)
        styles.push_back(LimbInTwoStrokes);
    if (!drawn.armsAsOneLine && !drawn.legsAsOneStroke && !drawn.trunkWithLeg &&
        drawn.limbsInTwoStrokes == 0)
        styles.push_back(EveryLimbApart);
    return styles;
}

enum Mode { TruePoses, Sketched, Flat, TrueJoints, SketchedAlone, TrueUnsided, ModeCount };
const char *const kModeNames[] = {"(a) true 3D poses",
                                  "(b) sketch, lifted",
                                  "(c) sketch, 2D features",
                                  "(d) true 2D joints, lifted",
                                  "(e) sketch, lifted, without view agreement",
                                  "(f) true 3D poses, left and right unknown"};

// One of the storyboards tables' queries: from a source clip, 2-4 keyframes spread over it
// (their rows and times), a camera per keyframe (the first one sees the whole query when one
// camera does), the hand's random seed, and the search: source excluded, within its dataset.
struct StoryboardQuery
{
    const MotionDatabase &db;
    const DatabaseMotion &source;
    int count = 0;
    std::vector<SketchCamera> cameras;
    quint32 seed = 0;
    int firstRow = 0;
    std::vector<int> rows;
    std::vector<double> times;
    SearchOptions options;

    StoryboardQuery(const MotionDatabase &database, int qi,
                    const std::function<int(const DatabaseMotion &)> &datasetOf)
        : db(database), source(database.motion(qi))
    {
        const int n = int(source.keyframes.size());
        std::mt19937 random(quint32(9000 + qi));
        count = 2 + int(random() % 3);
        std::uniform_real_distribution<double> yawPick(0, 2 * std::numbers::pi);
        std::uniform_real_distribution<double> pitchPick(-20, 30);
        cameras.resize(static_cast<size_t>(count));
        for (SketchCamera &camera : cameras) {
            camera.yaw = yawPick(random);
            camera.pitch = pitchPick(random) * std::numbers::pi / 180;
        }
        seed = quint32(random());
        firstRow = source.firstKeyframe + std::min(n - 1, n / (count + 1));
        for (int c = 0; c < count; ++c) {
            rows.push_back(source.firstKeyframe + std::min(n - 1, (c + 1) * n / (count + 1)));
            times.push_back(source.keyframes[size_t(rows.back() - source.firstKeyframe)] /
                            std::max(1.0, source.fps));
        }
        options.exclude = {source.path};
        const int dataset = datasetOf(source);
        options.accept = [datasetOf, dataset](const DatabaseMotion &m) {
            return datasetOf(m) == dataset;
        };
        options.top = 10;
    }

    // Whether each of the query's top 10 has the source's label, strict and merged, and which
    // clips they are.
    struct Ranked
    {
        std::vector<bool> same, sameMerged;
        std::vector<int> motions;
    };
    Ranked ranked(const Query &query) const
    {
        Ranked out;
        if (!query.keyframes.empty())
            for (const SearchResult &r : SearchEngine::search(db, query, options)) {
                out.same.push_back(db.motion(r.motion).label == source.label);
                out.sameMerged.push_back(mergedLabel(db.motion(r.motion).label) ==
                                         mergedLabel(source.label));
                out.motions.push_back(r.motion);
            }
        return out;
    }
};

// Issue 23's table: the same queries drawn with one camera for the whole query and with a
// camera of its own per keyframe, in the synthesiser's default hand (the one the recogniser,
// lifter and view agreement were tuned on) and in its second family of habits
// (DrawingStyle::secondHand, kept out of all tuning); P@10 with strict and merged labels for
// the true 3D poses, the drawn joints exactly (lifted) and the sketch; and the hubs: how many
// of the queries' top 10 lists hold the clip that is in most of them.
void storyboards(const MotionDatabase &db, const PoseLifter &lifter,
                 const std::vector<int> &queries,
                 const std::function<int(const DatabaseMotion &)> &datasetOf)
{
    enum Kind { Truth, Exact, Drawn, KindCount };
    const char *kindNames[] = {"true 3D poses", "drawn joints exactly", "sketch"};
    const char *familyNames[] = {"default hand", "second hand (held out)"};
    const char *cameraNames[] = {"one camera per query", "a camera per keyframe"};
    RankingScores strict[2][2][KindCount], merged[2][2][KindCount];
    std::map<int, int> inTop10[2][2];
    int refused[2][2] = {}, keyframes[2][2] = {};
    for (const int qi : queries) {
        const StoryboardQuery q(db, qi, datasetOf);
        const int count = q.count;
        auto score = [](const StoryboardQuery::Ranked &r, RankingScores &s, RankingScores &m) {
            s.add(r.same);
            m.add(r.sameMerged);
        };
        Query truth;
        for (int c = 0; c < count; ++c)
            truth.keyframes.push_back(
                {q.times[size_t(c)], {poseFeatures(db.keyframePose(q.rows[size_t(c)]))}, {}});
        // The true poses are searched once: they are the same query in every column.
        const StoryboardQuery::Ranked byTruth = q.ranked(truth);
        for (int f = 0; f < 2; ++f)
            for (int c = 0; c < 2; ++c) {
                score(byTruth, strict[f][c][Truth], merged[f][c][Truth]);
                SketchSynthesizer synthesizer{q.seed,
                                              f == 0 ? DrawingStyle{} : DrawingStyle::secondHand()};
                Sketch drawing, exact;
                for (int k = 0; k < count; ++k) {
                    const int row = q.rows[size_t(k)];
                    // One camera sees the body turn as the clip turns; a camera per keyframe
                    // sees each pose on its own.
                    const StickPose seen =
                        c == 0 ? db.keyframePose(row, q.firstRow) : db.keyframePose(row);
                    const SynthesisedKeyframe drawn =
                        synthesizer.draw(seen, q.cameras[size_t(c == 0 ? 0 : k)]);
                    SketchKeyframe keyframe;
                    keyframe.time = truth.keyframes[size_t(k)].time;
                    keyframe.strokes = drawn.strokes;
                    drawing.keyframes.push_back(keyframe);
                    keyframe.joints = drawn.joints;
                    exact.keyframes.push_back(keyframe);
                }
                SketchQueryOptions reading;
                reading.excludeMotion = qi;
                std::vector<KeyframeReading> readings;
                const Result<std::vector<Query>> sketched =
                    SketchQuery::queries(drawing, lifter, reading, &readings);
                const Result<std::vector<Query>> exactly =
                    SketchQuery::queries(exact, lifter, reading);
                for (const KeyframeReading &r : readings)
                    refused[f][c] += !r.figure;
                keyframes[f][c] += count;
                score(q.ranked(exactly ? exactly->front() : Query{}), strict[f][c][Exact],
                      merged[f][c][Exact]);
                const StoryboardQuery::Ranked bySketch =
                    q.ranked(sketched ? sketched->front() : Query{});
                score(bySketch, strict[f][c][Drawn], merged[f][c][Drawn]);
                for (const int motion : bySketch.motions)
                    ++inTop10[f][c][motion];
            }
    }
    std::printf("\n### Storyboards: one camera or one per keyframe, in the default hand and the "
                "held-out one (%lld queries; P@10 strict / merged labels)\n\n"
                "| %-24s | %-22s | %-15s | %-20s | %-15s | %-7s | %-8s | %-16s |\n"
                "|%s|%s|%s|%s|%s|%s|%s|%s|\n",
                qlonglong(queries.size()), "drawings", "camera", kindNames[0], kindNames[1],
                kindNames[2], "/ 3D", "refused", "hub in top 10s", std::string(26, '-').c_str(),
                std::string(24, '-').c_str(), std::string(17, '-').c_str(),
                std::string(22, '-').c_str(), std::string(17, '-').c_str(),
                std::string(9, '-').c_str(), std::string(10, '-').c_str(),
                std::string(18, '-').c_str());
    for (int f = 0; f < 2; ++f)
        for (int c = 0; c < 2; ++c) {
            const double q = std::max(1, strict[f][c][Truth].queries);
            auto pair = [&](int kind) {
                return QStringLiteral("%1 / %2")
                    .arg(strict[f][c][kind].p10 / q, 0, 'f', 3)
                    .arg(merged[f][c][kind].p10 / q, 0, 'f', 3);
            };
            int hub = -1, most = 0;
            for (const auto &[motion, times] : inTop10[f][c])
                if (times > most) {
                    hub = motion;
                    most = times;
                }
            std::printf(
                "| %-24s | %-22s | %-15s | %-20s | %-15s | %3.0f%% / %3.0f%% | %4d of %4d | "
                "%4.1f%% (%s) |\n",
                familyNames[f], cameraNames[c], qPrintable(pair(Truth)), qPrintable(pair(Exact)),
                qPrintable(pair(Drawn)),
                100 * strict[f][c][Drawn].p10 / std::max(1e-9, strict[f][c][Truth].p10),
                100 * merged[f][c][Drawn].p10 / std::max(1e-9, merged[f][c][Truth].p10),
                refused[f][c], keyframes[f][c], 100.0 * most / q,
                hub >= 0 ? qPrintable(QFileInfo(db.motion(hub).path).completeBaseName()) : "");
        }
}

// Issue 23's partial figures as queries: the same queries drawn whole, without the legs and
// without the left arm (one camera per query, both hands), against the true 3D poses with the
// same limbs left out; P@10 strict / merged, and how many keyframes were read as partial.
void partialQueries(const MotionDatabase &db, const PoseLifter &lifter,
                    const std::vector<int> &queries,
                    const std::function<int(const DatabaseMotion &)> &datasetOf)
{
    const char *familyNames[] = {"default hand", "second hand (held out)"};
    const char *partNames[] = {"whole figures", "without the legs", "without the left arm"};
    const LimbsLeftOut parts[] = {{}, {false, false, true, true}, {true, false, false, false}};
    RankingScores strict[2][3][2], merged[2][3][2]; // [hand][part][true 3D, sketch]
    int partial[2][3] = {}, keyframes[2][3] = {};
    for (const int qi : queries) {
        const StoryboardQuery q(db, qi, datasetOf);
        const int count = q.count;
        for (int part = 0; part < 3; ++part) {
            const LimbsLeftOut &out = parts[part];
            Query truth;
            for (int c = 0; c < count; ++c) {
                FeatureVector f = poseFeatures(db.keyframePose(q.rows[size_t(c)]));
                leaveOutLimbs(f, out.leftArm, out.rightArm, out.leftLeg, out.rightLeg);
                truth.keyframes.push_back({q.times[size_t(c)], {f}, {}});
            }
            const StoryboardQuery::Ranked byTruth = q.ranked(truth); // the same for both hands
            for (int f = 0; f < 2; ++f) {
                strict[f][part][0].add(byTruth.same);
                merged[f][part][0].add(byTruth.sameMerged);
                SketchSynthesizer synthesizer{q.seed,
                                              f == 0 ? DrawingStyle{} : DrawingStyle::secondHand()};
                Sketch drawing;
                for (int k = 0; k < count; ++k) {
                    SketchKeyframe keyframe;
                    keyframe.time = truth.keyframes[size_t(k)].time;
                    keyframe.strokes =
                        synthesizer
                            .draw(db.keyframePose(q.rows[size_t(k)], q.firstRow), q.cameras[0], out)
                            .strokes;
                    drawing.keyframes.push_back(keyframe);
                }
                SketchQueryOptions reading;
                reading.excludeMotion = qi;
                std::vector<KeyframeReading> readings;
                const Result<std::vector<Query>> sketched =
                    SketchQuery::queries(drawing, lifter, reading, &readings);
                for (const KeyframeReading &r : readings)
                    partial[f][part] += r.figure && r.figure->partial();
                keyframes[f][part] += count;
                const StoryboardQuery::Ranked bySketch =
                    q.ranked(sketched ? sketched->front() : Query{});
                strict[f][part][1].add(bySketch.same);
                merged[f][part][1].add(bySketch.sameMerged);
            }
        }
    }
    std::printf("\n### Partial figures as queries (%lld queries, one camera each; P@10 strict / "
                "merged labels)\n\n| %-22s | %-20s | %-15s | %-15s | %-15s |\n|%s|%s|%s|%s|%s|\n",
                qlonglong(queries.size()), "drawings", "drawn", "true 3D poses", "sketch",
                "read as partial", std::string(24, '-').c_str(), std::string(22, '-').c_str(),
                std::string(17, '-').c_str(), std::string(17, '-').c_str(),
                std::string(17, '-').c_str());
    for (int f = 0; f < 2; ++f)
        for (int part = 0; part < 3; ++part) {
            const double q = std::max(1, strict[f][part][1].queries);
            std::printf("| %-22s | %-20s | %.3f / %.3f   | %.3f / %.3f   | %5d of %5d  |\n",
                        familyNames[f], partNames[part], strict[f][part][0].p10 / q,
                        merged[f][part][0].p10 / q, strict[f][part][1].p10 / q,
                        merged[f][part][1].p10 / q, partial[f][part], keyframes[f][part]);
        }
}

// Whether a partial reading leaves out the limbs the drawing left out (which arm, when the
// drawing does not say the sides, is not asked).
bool readAsDrawn(const RecognizedFigure &figure, const LimbsLeftOut &out)
{
    const auto missing = [&](StickJoint j) { return figure.missing[size_t(toIndex(j))]; };
    const int arms = int(missing(StickJoint::LeftWrist)) + int(missing(StickJoint::RightWrist));
    const bool legs = missing(StickJoint::LeftAnkle) || missing(StickJoint::RightAnkle);
    return arms == int(out.leftArm) + int(out.rightArm) && legs == (out.leftLeg || out.rightLeg);
}

// Issue 23's refusal table: drawings that are not whole figures (NonFigureSynthesizer), from
// random Bandai keyframe poses and views, in both hands, against whole figures drawn the same
// way: how many are taken for a whole figure, how many read as partial figures (and of those,
// with the limbs the drawing left out), and how many refused.
void refusals(const MotionDatabase &db, int perKind)
{
    std::mt19937 random(2029);
    std::uniform_real_distribution<double> yawPick(0, 2 * std::numbers::pi);
    std::uniform_real_distribution<double> pitchPick(-20, 30);
    std::uniform_real_distribution<double> sizePick(150, 350);
    std::uniform_int_distribution<int> rowPick(0, db.keyframeCount() - 1);
    const char *familyNames[] = {"default hand", "second hand (held out)"};
    std::printf("\n### Refusal: drawings that are not whole figures (%d of each kind per hand)\n\n"
                "| %-30s | %-22s | %9s | %14s | %22s | %8s |\n|%s|%s|%s|%s|%s|%s|\n",
                perKind, "drawing", "hand", "drawings", "taken as whole", "partial (as drawn)",
                "refused", std::string(32, '-').c_str(), std::string(24, '-').c_str(),
                std::string(11, '-').c_str(), std::string(16, '-').c_str(),
                std::string(24, '-').c_str(), std::string(10, '-').c_str());
    int notWhole[2] = {}, takenWhole[2] = {};
    for (int f = 0; f < 2; ++f) {
        const DrawingStyle style = f == 0 ? DrawingStyle{} : DrawingStyle::secondHand();
        for (int kind = -1; kind < NonFigureSynthesizer::kKinds; ++kind) {
            int whole = 0, partial = 0, asDrawn = 0, refused = 0;
            const int count = kind < 0 ? 4 * perKind : perKind;
            const LimbsLeftOut leftOut =
                kind < 0 ? LimbsLeftOut{}
                         : NonFigureSynthesizer::leftOut(NonFigureSynthesizer::Kind(kind));
            for (int i = 0; i < count; ++i) {
                SketchCamera camera;
                camera.yaw = yawPick(random);
                camera.pitch = pitchPick(random) * std::numbers::pi / 180;
                camera.figureHeight = sizePick(random);
                const quint32 seed = quint32(random());
                const StickPose pose = db.keyframePose(rowPick(random));
                const StickPose other = db.keyframePose(rowPick(random));
                std::vector<Stroke> strokes;
                if (kind < 0) {
                    strokes = SketchSynthesizer(seed, style).draw(pose, camera).strokes;
                } else {
                    NonFigureSynthesizer drawer(seed, style);
                    strokes = drawer.draw(NonFigureSynthesizer::Kind(kind), pose, other, camera);
                }
                const Result<RecognizedFigure> figure = SketchRecognizer::recognize(strokes);
                refused += !figure.ok();
                if (!figure.ok())
                    continue;
                if (figure->partial()) {
                    ++partial;
                    asDrawn += readAsDrawn(*figure, leftOut);
                } else {
                    ++whole;
                }
            }
            const QString name = kind < 0
                                     ? u"whole figures"_qs
                                     : NonFigureSynthesizer::name(NonFigureSynthesizer::Kind(kind));
            std::printf("| %-30s | %-22s | %9d | %13.1f%% | %8.1f%% (%8.1f%%) | %7.1f%% |\n",
                        qPrintable(name), familyNames[f], count, 100.0 * whole / count,
                        100.0 * partial / count, 100.0 * asDrawn / count, 100.0 * refused / count);
            if (kind >= 0) {
                notWhole[f] += count;
                takenWhole[f] += whole;
            }
        }
    }
    for (int f = 0; f < 2; ++f)
        std::printf("%s: %d of %d drawings that are not whole figures taken as whole (%.1f%%)\n",
                    familyNames[f], takenWhole[f], notWhole[f],
                    100.0 * takenWhole[f] / std::max(1, notWhole[f]));
}

} // namespace

int main(int argc, char *argv[])
{
    QCoreApplication app(argc, argv);
    const QString folder = benchDataRoot(std::min(argc, 2), argv) + u"/bandai-namco"_qs;
    const int perClass = argc > 2 ? std::max(1, std::atoi(argv[2])) : 15;
    QTemporaryDir dir;
    IndexOptions index;
    index.catalogPath = dir.filePath(u"catalog.sqlite"_qs);
    index.labelPattern = u"^dataset-\\d+_(?<label>[^_]+)_"_qs;
    const Result<IndexSummary> indexed = MotionIndexer::index(folder, index);
    if (!indexed) {
        std::fprintf(stderr, "bench_sketch: %s\n", qPrintable(indexed.error()));
        return 1;
    }
    const Result<MotionDatabase> db = MotionDatabase::open(folder, index.catalogPath);
    if (!db || db->motionCount() == 0 || !db->hasPoses()) {
        std::fprintf(stderr, "bench_sketch: no Bandai Namco data under %s\n", qPrintable(folder));
        return 1;
    }
    auto datasetOf = [](const DatabaseMotion &m) {
        return m.path.contains(u"dataset-1_"_qs) ? 1 : 2;
    };
    QElapsedTimer timer;
    timer.start();
    const PoseLifter lifter(*db);
    std::printf("Lifter: %d example poses (with mirrors) in %.0f ms\n", lifter.exampleCount(),
                timer.nsecsElapsed() * 1e-6);

    std::vector<int> queries;
    QMap<QPair<int, QString>, std::vector<int>> byClass;
    for (int i = 0; i < db->motionCount(); ++i)
        byClass[{datasetOf(db->motion(i)), db->motion(i).label}].push_back(i);
    for (const std::vector<int> &members : byClass)
        if (members.size() > 1)
            for (int k = 0; k < perClass && k < int(members.size()); ++k)
                queries.push_back(members[size_t(k) * members.size() /
                                          std::min<size_t>(size_t(perClass), members.size())]);
    if (argc > 3 && QByteArray(argv[3]) == "--refusals") {
        refusals(*db, 25);
        return 0;
    }
    if (argc > 3 && QByteArray(argv[3]) == "--storyboards") {
        storyboards(*db, lifter, queries, datasetOf);
        return 0;
    }
    if (argc > 3 && QByteArray(argv[3]) == "--partial") {
        partialQueries(*db, lifter, queries, datasetOf);
        return 0;
    }
    std::printf("%d motions, %lld queries of 2-4 keyframes drawn from one random view each, "
                "source excluded, searched within its dataset\n",
                db->motionCount(), qlonglong(queries.size()));

    QMap<QString, Scores> strict[ModeCount];
    Scores all[ModeCount][3], allMerged[ModeCount][3];
    Scores byView[ModeCount][3]; // front, side, back
    std::vector<double> liftTimes;
    QMap<QString, int> failureReasons;
    StyleScores byStyle[StyleCount];
    std::mt19937 random(2027);
    for (int qi : queries) {
        const DatabaseMotion &source = db->motion(qi);
        const int n = int(source.keyframes.size());
        const int count = 2 + int(random() % 3);
        std::uniform_real_distribution<double> yawPick(0, 2 * std::numbers::pi);
        std::uniform_real_distribution<double> pitchPick(-20, 30);
        SketchCamera camera;
        camera.yaw = yawPick(random);
        camera.pitch = pitchPick(random) * std::numbers::pi / 180;
        // Front, side or back, by the camera's yaw against the body (as the query's first
        // keyframe sees it, for the per-view retrieval table).
        const auto viewOf = [](double yaw) {
            const double facing = std::abs(std::remainder(yaw, 2 * std::numbers::pi));
            return facing < std::numbers::pi / 4 ? 0 : facing < 3 * std::numbers::pi / 4 ? 1 : 2;
        };
        const int view = viewOf(camera.yaw);
        SketchSynthesizer synthesizer{quint32(random())};
        Query queriesByMode[ModeCount];
        int failures = 0;
        double errorSum = 0;
        int measured = 0;
        double sketchMs[ModeCount] = {};
        Sketch drawing, exactDrawing;
        const int firstRow = source.firstKeyframe + std::min(n - 1, n / (count + 1));
        for (int c = 0; c < count; ++c) {
            const int k = std::min(n - 1, (c + 1) * n / (count + 1));
            const int row = source.firstKeyframe + k;
            const StickPose pose = db->keyframePose(row);
            // Drawn as the camera saw it: the body turns in front of it as the clip turns.
            const StickPose seen = db->keyframePose(row, firstRow);
            const double turn = db->keyframeHeading(row) - db->keyframeHeading(firstRow);
            const double time = source.keyframes[size_t(k)] / std::max(1.0, source.fps);
            queriesByMode[TruePoses].keyframes.push_back({time, {poseFeatures(pose)}, {}});
            // (f) the bound for any unmarked drawing: each keyframe's pose or its mirror image.
            queriesByMode[TrueUnsided].keyframes.push_back(
                {time, {poseFeatures(pose), poseFeatures(mirrorImage(pose))}, {}});
            SketchKeyframe keyframe;
            keyframe.time = time;
            const SynthesisedKeyframe drawn = synthesizer.draw(seen, camera);
            keyframe.strokes = drawn.strokes;
            drawing.keyframes.push_back(keyframe);
            // (d) isolates the lifter: the drawn joints exactly, as if recognition were perfect.
            keyframe.joints = drawn.joints;
            exactDrawing.keyframes.push_back(keyframe);
            timer.start();
            const Result<RecognizedFigure> figure = SketchRecognizer::recognize(drawn.strokes);
            const double recognizeMs = timer.nsecsElapsed() * 1e-6;
            // Each keyframe by its own view: the body turns in front of the camera.
            const std::vector<Style> styles = stylesOf(drawn, viewOf(camera.yaw - turn));
            for (Style s : styles) {
                ++byStyle[s].keyframes;
                byStyle[s].times.push_back(recognizeMs);
            }
            if (!figure) {
                for (Style s : styles)
                    ++byStyle[s].failures;
                ++failures;
                ++failureReasons[figure.error()];
                // For a look at what could not be read: MOTIONSKETCH_FAILURES=DIR keeps them.
                if (const QString keep = qEnvironmentVariable("MOTIONSKETCH_FAILURES");
                    !keep.isEmpty()) {
                    Sketch failed;
                    failed.keyframes.push_back(drawing.keyframes.back());
                    SketchFile::write(failed,
                                      QStringLiteral("%1/%2-%3.json").arg(keep).arg(qi).arg(c));
                }
                continue;
            }
            const JointErrors errors =
                jointErrors(*figure, drawn.joints, 0.05 * camera.figureHeight);
            errorSum += errors.mean / camera.figureHeight;
            ++measured;
            for (Style s : styles) {
                ++byStyle[s].measured;
                byStyle[s].error += errors.mean / camera.figureHeight;
                byStyle[s].within += errors.worst <= 0.05 * camera.figureHeight;
                byStyle[s].jointsWithin += errors.within;
            }
            // Badly read drawings are kept too, with the truth as the placed joints.
            if (const QString keep = qEnvironmentVariable("MOTIONSKETCH_FAILURES");
                !keep.isEmpty() && errors.worst > 0.15 * camera.figureHeight) {
                Sketch misread;
                misread.keyframes.push_back(drawing.keyframes.back());
                misread.keyframes.back().joints = drawn.joints;
                SketchKeyframe found;
                found.joints = figure->joints;
                misread.keyframes.push_back(found);
                SketchFile::write(misread,
                                  QStringLiteral("%1/misread-%2-%3.json").arg(keep).arg(qi).arg(c));
            }
        }
        // The pipelines as the application runs them: the whole sketch through SketchQuery.
        auto run = [&](Mode mode, const Sketch &sketch, const SketchQueryOptions &options) {
            timer.start();
            const Result<std::vector<Query>> built = SketchQuery::queries(sketch, lifter, options);
            sketchMs[mode] = timer.nsecsElapsed() * 1e-6;
            if (built)
                queriesByMode[mode] = built->front();
        };
        SketchQueryOptions pipeline;
        pipeline.excludeMotion = qi;
        run(Sketched, drawing, pipeline);
        run(TrueJoints, exactDrawing, pipeline);
        pipeline.viewAgreement = false;
        run(SketchedAlone, drawing, pipeline);
        pipeline.lift = false;
        run(Flat, drawing, pipeline);
        liftTimes.push_back((sketchMs[Sketched] - sketchMs[Flat]) / count);
        for (int mode = 0; mode < ModeCount; ++mode) {
            std::vector<bool> same, sameMerged;
            double ms = sketchMs[mode];
            if (!queriesByMode[mode].keyframes.empty()) {
                SearchOptions options;
                options.exclude = {source.path};
                const int dataset = datasetOf(source);
                options.accept = [&](const DatabaseMotion &m) { return datasetOf(m) == dataset; };
                options.top = db->motionCount();
                timer.start();
                const std::vector<SearchResult> results =
                    SearchEngine::search(*db, queriesByMode[mode], options);
                ms += timer.nsecsElapsed() * 1e-6;
                for (const SearchResult &r : results) {
                    same.push_back(db->motion(r.motion).label == source.label);
                    sameMerged.push_back(mergedLabel(db->motion(r.motion).label) ==
                                         mergedLabel(source.label));
                }
            }
            const int dataset = datasetOf(source);
            Scores &cls = strict[mode][QStringLiteral("%1 %2").arg(dataset).arg(source.label)];
            for (Scores *s : {&cls, &all[mode][0], &all[mode][dataset], &byView[mode][view]}) {
                s->add(same);
                s->times.push_back(ms);
                if (mode == Sketched || mode == Flat || mode == SketchedAlone) {
                    s->keyframes += count;
                    s->failures += failures;
                    s->jointError += errorSum;
                    s->measured += measured;
                }
            }
            for (Scores *s : {&allMerged[mode][0], &allMerged[mode][dataset]}) {
                s->add(sameMerged);
                s->times.push_back(ms);
                if (mode == Sketched || mode == Flat || mode == SketchedAlone) {
                    s->keyframes += count;
                    s->failures += failures;
                    s->jointError += errorSum;
                    s->measured += measured;
                }
            }
        }
    }

    for (int mode = 0; mode < ModeCount; ++mode) {
        header(qPrintable(QStringLiteral("### %1").arg(QString::fromLatin1(kModeNames[mode]))));
        for (auto it = strict[mode].cbegin(); it != strict[mode].cend(); ++it)
            it.value().print(it.key());
        all[mode][1].print(u"dataset 1, strict labels"_qs);
        all[mode][2].print(u"dataset 2, strict labels"_qs);
        all[mode][0].print(u"all, strict labels"_qs);
        allMerged[mode][1].print(u"dataset 1, merged labels"_qs);
        allMerged[mode][2].print(u"dataset 2, merged labels"_qs);
        allMerged[mode][0].print(u"all, merged labels"_qs);
    }
    header("### By view (all, strict labels)");
    const char *views[] = {"front (yaw within 45 deg)", "side", "back (within 45 deg)"};
    for (int mode = 0; mode < ModeCount; ++mode)
        for (int v = 0; v < 3; ++v)
            byView[mode][v].print(QStringLiteral("%1: %2")
                                      .arg(QString::fromLatin1(kModeNames[mode]).left(3))
                                      .arg(QString::fromLatin1(views[v])));
    auto median = [](std::vector<double> v) {
        if (v.empty())
            return 0.0;
        std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
        return v[v.size() / 2];
    };
    std::printf("\n### Recognition by drawing style (the query keyframes; each counts under every "
                "style it shows)\n\n| %-31s | %9s | %14s | %16s | %22s | %16s | %9s |\n"
                "|%s|-----------|----------------|------------------|------------------------|"
                "------------------|-----------|\n",
                "drawing style", "keyframes", "not recognised", "mean joint error",
                "every joint within 5%", "joints within 5%", "median ms",
                std::string(33, '-').c_str());
    for (int s = 0; s < StyleCount; ++s) {
        const StyleScores &st = byStyle[s];
        std::printf("| %-31s | %9d | %13.2f%% | %15.2f%% | %21.1f%% | %15.1f%% | %9.2f |\n",
                    kStyleNames[s], st.keyframes, 100.0 * st.failures / std::max(1, st.keyframes),
                    100.0 * st.error / std::max(1, st.measured),
                    100.0 * st.within / std::max(1, st.measured),
                    100.0 * st.jointsWithin / std::max(1, st.measured * kSketchJointCount),
                    median(st.times));
    }
    std::printf("\nPer keyframe: recognition %.2f ms median, lifting %.2f ms median\n",
                median(byStyle[AllStyles].times), median(liftTimes));
    for (auto it = failureReasons.cbegin(); it != failureReasons.cend(); ++it)
        std::printf("Not recognised %d times: %s\n", it.value(), qPrintable(it.key()));
    auto ratio = [](const Scores &a, const Scores &b) { return a.p10 / std::max(1e-9, b.p10); };
    std::printf("Sketch-pipeline P@10 / true-3D P@10 (all, strict): %.3f; merged: %.3f; "
                "against true 3D with left and right unknown (strict): %.3f\n",
                ratio(all[Sketched][0], all[TruePoses][0]),
                ratio(allMerged[Sketched][0], allMerged[TruePoses][0]),
                ratio(all[Sketched][0], all[TrueUnsided][0]));
    std::printf("Lifting over 2D features, P@10: front %.2fx, side %.2fx, back %.2fx; view "
                "agreement adds %+.3f (strict), %+.3f (merged)\n",
                ratio(byView[Sketched][0], byView[Flat][0]),
                ratio(byView[Sketched][1], byView[Flat][1]),
                ratio(byView[Sketched][2], byView[Flat][2]),
                (all[Sketched][0].p10 - all[SketchedAlone][0].p10) / std::max(1, all[0][0].queries),
                (allMerged[Sketched][0].p10 - allMerged[SketchedAlone][0].p10) /
                    std::max(1, allMerged[0][0].queries));
    storyboards(*db, lifter, queries, datasetOf);
    partialQueries(*db, lifter, queries, datasetOf);
    refusals(*db, 25);
    return 0;
}
