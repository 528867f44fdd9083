// Issue 25's retrieval table: queries whose classes differ by how a joint moves (a walk going
// straight, turning left or right; a hand waving or raised, left, right or both), drawn from
// Bandai dataset 2 clips as two keyframes from one random camera, with and without a motion
// trail on the first keyframe, searched within dataset 2 with the source clip excluded.
// The trail is the joint's true path up to the next keyframe (at most 2.5 s), projected with
// the query's camera (looking down 5-30 degrees) and drawn by the same hand: the pelvis for a body
// that travels, else the hand or foot that moves most. Prints P@10 (strict labels) per class and
// overall, pose only against with trails, per drawing family (the second hand is held out of all
// tuning), the same with each trail drawn the wrong way round, and the median query time of
// each; beside pose only, pose only judged from the views a query with trails is (above or
// level only).
//   bench_trails [DATA_DIR] [QUERIES_PER_CLASS]

#include "BenchData.h"
#include "Retrieval.h"
#include "analysis/JointPaths.h"
#include "database/MotionDatabase.h"
#include "search/SearchEngine.h"
#include "sketch/SketchQuery.h"
#include "sketch/SketchSynthesizer.h"

#include <QCoreApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QMap>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>

using namespace ms;

namespace {

const QStringList kClasses = {u"walk"_qs,
                              u"walk-turn-left"_qs,
                              u"walk-turn-right"_qs,
                              u"wave-left-hand"_qs,
                              u"wave-right-hand"_qs,
                              u"wave-both-hands"_qs,
                              u"raise-up-left-hand"_qs,
                              u"raise-up-right-hand"_qs,
                              u"raise-up-both-hands"_qs};

// Pose only with views from above: what a query with trails is judged by, without its trails
// (the cameras all look down, so that alone may help).
enum Mode { PoseOnly, PoseFromAbove, WithTrails, Reversed, ModeCount };
const char *kModeNames[] = {"pose only", "pose only, views from above", "with trails",
                            "trails reversed"};

// The joint an animator would draw a trail from over [t0, t1]: the pelvis when the body
// travels, else the joint that moves most about the pelvis.
int trailJointOf(const JointPaths &paths, double t0, double t1)
{
    constexpr int kSteps = 20;
    double travel = 0;
    std::vector<double> moved(kTrailJointCount, 0.0);
    for (int i = 1; i <= kSteps; ++i) {
        const double a = t0 + (t1 - t0) * (i - 1) / kSteps, b = t0 + (t1 - t0) * i / kSteps;
        const Eigen::Vector3d pa = paths.at(a, 0), pb = paths.at(b, 0);
        travel += (pb - pa).norm();
        for (int j = 1; j < kTrailJointCount; ++j)
            moved[size_t(j)] += ((paths.at(b, j) - pb) - (paths.at(a, j) - pa)).norm();
    }
    if (travel > 0.5)
        return 0;
    return int(std::max_element(moved.begin() + 1, moved.end()) - moved.begin());
}

} // namespace

int main(int argc, char *argv[])
{
    QCoreApplication app(argc, argv);
    const QString folder = benchDataRoot(std::min(argc, 2), argv) + u"/bandai-namco"_qs;
    const int perClass = argc > 2 ? std::max(1, std::atoi(argv[2])) : 20;
    // Kept between runs: indexing again only reads what changed.
    const QString catalog = QDir::temp().filePath(u"motionsketch-bench_trails.sqlite"_qs);
    const Result<MotionDatabase> db = indexedBandai(folder, catalog);
    if (!db || db->motionCount() == 0 || !db->hasPoses()) {
        std::fprintf(stderr, "bench_trails: no Bandai Namco data under %s\n", qPrintable(folder));
        return 1;
    }
    const auto inDataset2 = [](const DatabaseMotion &m) {
        return m.path.contains(u"dataset-2_"_qs);
    };
    const PoseLifter lifter(*db);
    QMap<QString, std::vector<int>> byClass;
    for (int i = 0; i < db->motionCount(); ++i)
        if (inDataset2(db->motion(i)) && kClasses.contains(db->motion(i).label))
            byClass[db->motion(i).label].push_back(i);
    std::vector<int> queries;
    for (const QString &label : kClasses) {
        const std::vector<int> &members = byClass.value(label);
        for (int k = 0; k < perClass && k < int(members.size()); ++k)
            queries.push_back(members[size_t(k) * members.size() /
                                      std::min<size_t>(size_t(perClass), members.size())]);
    }
    std::printf("%d motions, %lld queries of 2 keyframes from Bandai dataset 2, one random "
                "camera each, searched within dataset 2, source excluded\n\n",
                db->motionCount(), qlonglong(queries.size()));

    const char *familyNames[] = {"default hand", "second hand (held out)"};
    QMap<QString, RankingScores> scores[2][ModeCount];
    RankingScores overall[2][ModeCount];
    std::vector<double> times[ModeCount];
    QMap<QString, int> jointsDrawn;
    for (int f = 0; f < 2; ++f) {
        for (size_t qi = 0; qi < queries.size(); ++qi) {
            const DatabaseMotion &source = db->motion(queries[qi]);
            const JointPaths &paths = db->jointPaths(queries[qi]);
            std::mt19937 random(quint32(7100 + qi));
            SketchCamera camera;
            camera.yaw = SketchSynthesizer::uniform(random, 0, 2 * std::numbers::pi);
            // Looking down on the floor (5-30 degrees): a route or a turn drawn from level or
            // below shows nothing of where the body goes.
            camera.pitch = SketchSynthesizer::uniform(random, 5, 30) * std::numbers::pi / 180;
            SketchSynthesizer hand(quint32(random()),
                                   f == 0 ? DrawingStyle{} : DrawingStyle::secondHand());
            const int n = int(source.keyframes.size());
            const int firstRow = source.firstKeyframe + std::min(n - 1, n / 3);
            Sketch sketch;
            for (int c = 0; c < 2; ++c) {
                const int row = source.firstKeyframe + std::min(n - 1, (c + 1) * n / 3);
                SketchKeyframe keyframe;
                keyframe.time = source.keyframes[size_t(row - source.firstKeyframe)] / source.fps;
                const SynthesisedKeyframe drawn =
                    hand.draw(db->keyframePose(row, firstRow), camera);
                keyframe.strokes = drawn.strokes;
                if (c == 0) {
                    // The joint's path from this keyframe on, in its body frame.
                    // ... up to the next keyframe, at most 2.5 s on.
                    const int next = std::min(n - 1, 2 * n / 3);
                    const double t0 = keyframe.time;
                    const double t1 =
                        std::clamp(source.keyframes[size_t(next)] / source.fps, t0 + 0.3, t0 + 2.5);
                    const int joint = trailJointOf(paths, t0, t1);
                    const Trail trail = hand.drawTrail(
                        kTrailJoints[joint],
                        paths.seenFrom(t0, t1, joint, 24, db->keyframeHeading(row)), camera, drawn);
                    if (trail.points.size() >= 2)
                        keyframe.trails.push_back(trail);
                    if (f == 0)
                        ++jointsDrawn[stickJointName(kTrailJoints[joint])];
                }
                sketch.keyframes.push_back(keyframe);
            }
            SearchOptions options;
            options.exclude = {source.path};
            options.accept = inDataset2;
            options.top = 10;
            for (int mode = 0; mode < ModeCount; ++mode) {
                Sketch asked = sketch;
                if (mode == Reversed)
                    for (Trail &t : asked.keyframes[0].trails)
                        std::reverse(t.points.begin(), t.points.end());
                SketchQueryOptions read;
                read.excludeMotion = queries[qi];
                read.trails = mode == WithTrails || mode == Reversed;
                read.viewsFromAbove = mode == PoseFromAbove;
                QElapsedTimer timer;
                timer.start();
                const Result<std::vector<Query>> query = SketchQuery::queries(asked, lifter, read);
                std::vector<bool> relevant;
                if (query)
                    for (const SearchResult &r : SearchEngine::search(*db, query->front(), options))
                        relevant.push_back(db->motion(r.motion).label == source.label);
                times[mode].push_back(timer.nsecsElapsed() * 1e-6);
                scores[f][mode][source.label].add(relevant);
                overall[f][mode].add(relevant);
            }
        }
    }
    std::printf("Trails drawn from:");
    for (auto it = jointsDrawn.begin(); it != jointsDrawn.end(); ++it)
        std::printf(" %s %d", qPrintable(it.key()), it.value());
    std::printf("\n\nP@10, strict labels\n\n| class | family |");
    for (const char *mode : kModeNames)
        std::printf(" %s |", mode);
    std::printf("\n|---|---|%s\n", QByteArray("---|").repeated(ModeCount).constData());
    const auto row = [](const QString &label, const char *family, const RankingScores *s) {
        std::printf("| %s | %s |", qPrintable(label), family);
        for (int m = 0; m < ModeCount; ++m)
            std::printf(" %.3f |", s[m].p10 / std::max(1, s[m].queries));
        std::printf("\n");
    };
    for (int f = 0; f < 2; ++f) {
        for (const QString &label : kClasses) {
            RankingScores s[ModeCount];
            for (int m = 0; m < ModeCount; ++m)
                s[m] = scores[f][m].value(label);
            if (s[0].queries > 0)
                row(label, familyNames[f], s);
        }
        row(u"**all**"_qs, familyNames[f], overall[f]);
    }
    std::printf("\nMedian time to read and search a query:");
    for (int m = 0; m < ModeCount; ++m)
        std::printf("%s %.1f ms %s", m ? "," : "", bench::median(times[m]), kModeNames[m]);
    std::printf("\n");
    return 0;
}
