// Automatic composition: the DP's choice against every combination, skeletons kept apart,
// the graph it builds, and the paper's scenario end to end over the Bandai Namco data (sketch
// -> search -> compose -> BVH that re-imports continuous, a walk then a punch), in core and
// through motionsketch-cli compose.

#include "CliRun.h"
#include "GraphCommands.h"
#include "TestData.h"
#include "compose/DrawingFit.h"
#include "compose/MotionCut.h"
#include "compose/MotionSequence.h"
#include "compose/TransitionQuality.h"
#include "database/MotionDatabase.h"
#include "database/MotionIndexer.h"
#include "graph/AutoComposer.h"
#include "graph/GraphJson.h"
#include "humanoid/HumanoidMap.h"
#include "io/MotionFile.h"
#include "motion/ForwardKinematics.h"
#include "search/SearchEngine.h"
#include "sketch/SketchFile.h"
#include "sketch/SketchQuery.h"

#include <QElapsedTimer>
#include <QJsonArray>
#include <QJsonDocument>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>

#include <cmath>

using namespace ms;

namespace {

const QString kData = u"bandai-namco/dataset/Bandai-Namco-Research-Motiondataset-1/data/"_qs;
const QStringList kClips = {
    u"dataset-1_walk_normal_001.bvh"_qs,  u"dataset-1_walk_happy_001.bvh"_qs,
    u"dataset-1_run_normal_001.bvh"_qs,   u"dataset-1_punch_normal_001.bvh"_qs,
    u"dataset-1_punch_normal_002.bvh"_qs, u"dataset-1_kick_normal_001.bvh"_qs};
const QString kCmu = u"cmu-asfamc/subjects/02/02_01.amc"_qs;

QString sketchFile()
{
    return QStringLiteral(MOTIONSKETCH_SOURCE_DIR "/tests/data/sketches/walk_then_punch.json");
}

using Run = test::CliRun;
constexpr auto cli = test::runCli;

SearchResult result(int motion, double cost, int start, int end)
{
    return {motion, cost, start, end, {}};
}

// The largest step of any body joint across the whole motion.
double largestJump(const Motion &motion)
{
    return measureTransition(motion, 0, motion.frameCount() - 1).largestJump;
}

} // namespace

class TestAutoCompose : public QObject
{
    Q_OBJECT
private slots:
    void initTestCase();
    void dynamicProgrammingFindsTheCheapestPath();
    void aRouteIsWalkedBeforeTheOutput();
    void skeletonsMeetOnOneCharacter();
    void theEditIsTheSameOnEveryCharacter();
    void overlappingSpansAreAvoided();
    void segmentsWithNothingUsableAreNamed();
    void theGraphPlaysTheChoice();
    void walkThenPunch();
    void blendAgainstHardCut();
    void composeCommand();
    void composeCommandErrors();
    void theSketchsTimingIsFollowed();
    void theDrawnPosesAreFollowed();

private:
    // A database of the clips above (and the CMU walk last), held in memory.
    MotionDatabase m_small;
    ClipCache m_files;
    // The whole Bandai Namco data, indexed once into a catalog of this test's own.
    QTemporaryDir m_dir;
    QString m_bandai, m_catalog;
    std::optional<MotionDatabase> m_database;
    std::vector<std::vector<SearchResult>> m_sketchResults;
    std::vector<std::vector<double>> m_keyTimes; // of the sketch's segments
    std::vector<std::vector<DrawnPose>> m_drawings;
};

void TestAutoCompose::initTestCase()
{
    const QString root = test::dataRoot();
    MS_REQUIRE_DATA(root);
    m_files = ClipCache(root);
    std::vector<DatabaseMotion> motions;
    for (const QString &name : kClips) {
        DatabaseMotion m;
        m.path = kData + name;
        m.label = name.section(u'_', 1, 1);
        motions.push_back(m);
    }
    DatabaseMotion cmu;
    cmu.path = kCmu;
    cmu.label = u"walk"_qs;
    motions.push_back(cmu);
    m_small = MotionDatabase::fromMemory(motions, {}, FeatureNormalizer());

    m_bandai = test::bandaiFolder();
    m_catalog = m_dir.filePath(u"bandai.sqlite"_qs);
    IndexOptions options;
    options.catalogPath = m_catalog;
    options.labelPattern = u"^dataset-\\d+_(?<label>[^_]+)_"_qs;
    const Result<IndexSummary> indexed = MotionIndexer::index(m_bandai, options);
    QVERIFY2(indexed.ok(), qPrintable(indexed.error()));
    QCOMPARE(indexed->motions, 3076);
    Result<MotionDatabase> db = MotionDatabase::open(m_bandai, m_catalog);
    QVERIFY2(db.ok(), qPrintable(db.error()));
    m_database = std::move(*db);

    const Result<Sketch> sketch = SketchFile::read(sketchFile());
    QVERIFY2(sketch.ok(), qPrintable(sketch.error()));
    QCOMPARE(sketch->segments, (std::vector<std::vector<int>>{{0, 1, 2}, {3, 4}}));
    const PoseLifter lifter(*m_database);
    const Result<std::vector<Query>> queries = SketchQuery::queries(*sketch, lifter);
    QVERIFY2(queries.ok(), qPrintable(queries.error()));
    SearchOptions search;
    search.top = 5;
    for (const Query &q : *queries) {
        m_sketchResults.push_back(SearchEngine::search(*m_database, q, search));
        m_keyTimes.push_back(q.times());
        m_drawings.push_back(q.drawings());
    }
}

// Viterbi against trying every combination of three segments' three candidates.
void TestAutoCompose::dynamicProgrammingFindsTheCheapestPath()
{
    const std::vector<std::vector<SearchResult>> candidates = {
        {result(0, 0.30, 40, 80), result(1, 0.32, 30, 60), result(2, 0.31, 2, 20)},
        {result(5, 0.20, 100, 140), result(3, 0.35, 120, 150), result(0, 0.25, 100, 150)},
        {result(4, 0.10, 140, 160), result(3, 0.40, 60, 100), result(1, 0.12, 90, 120)}};
    for (const double lambda : {0.0, 1.0, 20.0}) {
        AutoComposeOptions options;
        options.transitionWeight = lambda;
        options.top = 3;
        options.wholeActionSeconds = 0; // the spans as this test cuts them
        const Result<Composition> c =
            AutoComposer::compose(m_small, candidates, m_files.loader(), options);
        QVERIFY2(c.ok(), qPrintable(c.error()));

        // The same costs, every path.
        double best = 1e300;
        std::vector<int> bestPath;
        std::vector<std::vector<Motion>> clips(3);
        std::vector<std::vector<BodyState>> starts(3), ends(3);
        const int margin = int(std::lround(options.marginSeconds * 30));
        for (size_t s = 0; s < 3; ++s)
            for (const SearchResult &r : candidates[s]) {
                const Result<Motion> source = m_files.load(m_small.motion(r.motion).path, 0);
                QVERIFY(source.ok());
                const Motion clip = *cut(*source, std::max(0, r.startFrame - margin),
                                         std::min(source->frameCount() - 1, r.endFrame + margin));
                starts[s].push_back(*bodyStateAt(clip, 0));
                ends[s].push_back(*bodyStateAt(clip, clip.frameCount() - 1));
            }
        for (int a = 0; a < 3; ++a)
            for (int b = 0; b < 3; ++b)
                for (int d = 0; d < 3; ++d) {
                    const double cost = candidates[0][a].cost + candidates[1][b].cost +
                                        candidates[2][d].cost +
                                        lambda * (transitionCost(ends[0][a], starts[1][b]).total() +
                                                  transitionCost(ends[1][b], starts[2][d]).total());
                    if (cost < best) {
                        best = cost;
                        bestPath = {a, b, d};
                    }
                }
        const std::vector<int> chosen = {c->segments[0].candidate, c->segments[1].candidate,
                                         c->segments[2].candidate};
        QCOMPARE(chosen, bestPath);
        QVERIFY(std::abs(c->searchCost + lambda * c->transitionCost - best) < 1e-9);
        if (lambda == 0)
            QCOMPARE(chosen, (std::vector<int>{0, 0, 0}));
        qInfo("lambda %g: candidates %d %d %d, search cost %.3f, transition cost %.3f", lambda,
              chosen[0], chosen[1], chosen[2], c->searchCost, c->transitionCost);
    }
}

// Clips of two skeletons meet on one: the first segment's best clip's, or the character's.
void TestAutoCompose::skeletonsMeetOnOneCharacter()
{
    const int cmu = m_small.motionCount() - 1;
    // The CMU walk is the cheapest match of the first segment; the Bandai punch follows it,
    // retargeted onto the CMU skeleton.
    const std::vector<std::vector<SearchResult>> candidates = {
        {result(cmu, 0.05, 40, 120), result(0, 0.40, 40, 80)}, {result(3, 0.1, 120, 150)}};
    const Result<Motion> cmuClip = m_files.load(m_small.motion(cmu).path, m_small.motion(cmu).take);
    const Result<Motion> bandaiClip = m_files.load(m_small.motion(0).path, 0);
    QVERIFY(cmuClip.ok() && bandaiClip.ok());
    QVERIFY(cmuClip->skeleton().signature() != bandaiClip->skeleton().signature());

    const Result<Composition> c = AutoComposer::compose(m_small, candidates, m_files.loader());
    QVERIFY2(c.ok(), qPrintable(c.error()));
    QCOMPARE(c->segments[0].result.motion, cmu);
    QCOMPARE(c->segments[1].result.motion, 3);
    QCOMPARE(c->character->path(), m_small.motion(cmu).path);
    QCOMPARE(c->motion->motion.skeleton().signature(), cmuClip->skeleton().signature());

    // With a character, everything is put on it.
    AutoComposeOptions onBandai;
    onBandai.character = std::make_shared<const Character>(
        *Character::fromMotion(*bandaiClip, m_small.motion(0).path));
    const Result<Composition> b =
        AutoComposer::compose(m_small, candidates, m_files.loader(), onBandai);
    QVERIFY2(b.ok(), qPrintable(b.error()));
    QCOMPARE(b->motion->motion.skeleton().signature(), bandaiClip->skeleton().signature());

    // Without one, the skeleton is the first segment's chosen clip's, as a saved project's
    // composition plays on it, not the first result's: the CMU walk would replay the frames
    // the second segment plays, so the Bandai walk is chosen.
    const std::vector<std::vector<SearchResult>> overlapping = {
        {result(cmu, 0.05, 40, 120), result(0, 0.40, 40, 80)}, {result(cmu, 0.1, 60, 100)}};
    const Result<Composition> o = AutoComposer::compose(m_small, overlapping, m_files.loader());
    QVERIFY2(o.ok(), qPrintable(o.error()));
    QCOMPARE(o->segments[0].result.motion, 0);
    QCOMPARE(o->character->path(), m_small.motion(0).path);
    QCOMPARE(o->motion->motion.skeleton().signature(), bandaiClip->skeleton().signature());
}

// Two segments do not play the same matched frames of one clip when another can follow.
// An animator trying the walk then punch on another character expects the same edit: the same
// clips, cut at the same frames, blended over as many, for as long.
void TestAutoCompose::theEditIsTheSameOnEveryCharacter()
{
    AutoComposeOptions top;
    top.top = 5;
    const Result<Composition> own =
        AutoComposer::compose(*m_database, m_sketchResults, ClipCache(m_bandai).loader(), top);
    QVERIFY2(own.ok(), qPrintable(own.error()));
    // CMU's skeleton: other proportions, other joint placements, a T-pose rest.
    const Result<Motion> cmu = m_files.load(kCmu, 0);
    QVERIFY2(cmu.ok(), qPrintable(cmu.error()));
    AutoComposeOptions onCmu = top;
    onCmu.character = std::make_shared<const Character>(*Character::fromMotion(*cmu, kCmu));
    const Result<Composition> other =
        AutoComposer::compose(*m_database, m_sketchResults, ClipCache(m_bandai).loader(), onCmu);
    QVERIFY2(other.ok(), qPrintable(other.error()));
    QCOMPARE(other->motion->motion.skeleton().signature(), cmu->skeleton().signature());
    QCOMPARE(other->segments.size(), own->segments.size());
    for (size_t s = 0; s < own->segments.size(); ++s) {
        QCOMPARE(other->segments[s].path, own->segments[s].path);
        QCOMPARE(other->segments[s].first, own->segments[s].first);
        QCOMPARE(other->segments[s].last, own->segments[s].last);
    }
    for (size_t j = 0; j < own->junctions.size(); ++j)
        QCOMPARE(other->junctions[j].blendFrames, own->junctions[j].blendFrames);
    QCOMPARE(other->motion->motion.frameCount(), own->motion->motion.frameCount());
}

void TestAutoCompose::overlappingSpansAreAvoided()
{
    const std::vector<std::vector<SearchResult>> candidates = {
        {result(0, 0.1, 40, 80)}, {result(0, 0.1, 60, 100), result(3, 0.5, 120, 150)}};
    const Result<Composition> c = AutoComposer::compose(m_small, candidates, m_files.loader());
    QVERIFY2(c.ok(), qPrintable(c.error()));
    QCOMPARE(c->segments[1].result.motion, 3);
    // Where nothing else can follow, the same clip still does.
    const Result<Composition> only = AutoComposer::compose(
        m_small, {{result(0, 0.1, 40, 80)}, {result(0, 0.1, 60, 100)}}, m_files.loader());
    QVERIFY2(only.ok(), qPrintable(only.error()));
}

void TestAutoCompose::segmentsWithNothingUsableAreNamed()
{
    std::vector<DatabaseMotion> motions(1);
    motions[0].path = u"no/such/file.bvh"_qs;
    const MotionDatabase gone = MotionDatabase::fromMemory(motions, {}, FeatureNormalizer());
    const Result<Composition> missing =
        AutoComposer::compose(gone, {{result(0, 0.1, 0, 10)}}, m_files.loader());
    QVERIFY(!missing);
    QVERIFY2(missing.error().contains(u"segment 1 has no clip"_qs) &&
                 missing.error().contains(u"file.bvh"_qs),
             qPrintable(missing.error()));
    const Result<Composition> empty =
        AutoComposer::compose(m_small, {{result(0, 0.1, 0, 10)}, {}}, m_files.loader());
    QVERIFY2(!empty && empty.error().contains(u"segment 2"_qs), qPrintable(empty.error()));
    QVERIFY(!AutoComposer::compose(m_small, {}, m_files.loader()));
    QVERIFY(!AutoComposer::compose(m_small, {{result(99, 0.1, 0, 10)}}, m_files.loader()));
}

// The graph cuts each clip to its widened span and joins them as the report says; read back
// from JSON it plays the same motion.
void TestAutoCompose::theGraphPlaysTheChoice()
{
    const std::vector<std::vector<SearchResult>> candidates = {
        {result(0, 0.3, 40, 80)}, {result(3, 0.1, 120, 150)}, {result(5, 0.2, 100, 160)}};
    Result<Composition> c = AutoComposer::compose(m_small, candidates, m_files.loader());
    QVERIFY2(c.ok(), qPrintable(c.error()));
    QCOMPARE(c->segments.size(), size_t(3));
    QCOMPARE(c->junctions.size(), size_t(2));
    std::vector<int> blends;
    for (const JunctionChoice &j : c->junctions) {
        QVERIFY(j.blendFrames >= 6 && j.blendFrames <= 30);
        blends.push_back(j.blendFrames);
    }
    std::vector<Motion> clips;
    for (const SegmentChoice &s : c->segments) {
        const GraphNode *clip = c->graph.node(s.clipNode);
        QVERIFY(clip && clip->kind == NodeKind::Clip);
        QCOMPARE(clip->stringParameter(u"path"_qs), s.path);
        QCOMPARE(clip->intParameter(u"in"_qs), s.first);
        QCOMPARE(clip->intParameter(u"out"_qs), s.last);
        // The matched span widened by the margin (0.5 s), then to its whole action (within
        // a second more).
        QVERIFY(s.first <= std::max(0, s.result.startFrame - 15));
        QVERIFY(s.first >= std::max(0, s.result.startFrame - 15 - 30));
        QVERIFY(s.last >= s.result.endFrame);
        QCOMPARE(clip->stringParameter(u"label"_qs), m_small.motion(s.result.motion).label);
        clips.push_back(*cut(*m_files.load(s.path, 0), s.first, s.last));
    }
    const Result<ComposedMotion> direct = concatenated(clips, blends);
    QVERIFY(direct.ok());
    QCOMPARE(c->motion->motion.frameCount(), direct->motion.frameCount());
    QCOMPARE(largestJump(c->motion->motion), largestJump(direct->motion));

    Result<MotionGraph> reread =
        GraphJson::read(c->toJson()[u"graph"_qs].toObject(), m_files.loader());
    QVERIFY2(reread.ok(), qPrintable(reread.error()));
    const GraphEvaluation e = reread->evaluate();
    QVERIFY2(e.ok(), qPrintable(e.error));
    QCOMPARE(e.result->motion.frameCount(), c->motion->motion.frameCount());
    QCOMPARE(e.result->clipStarts, c->motion->clipStarts);
}

// The paper's scenario: a sketched walk, then a punch, over all of the Bandai data.
void TestAutoCompose::walkThenPunch()
{
    QVERIFY(m_database);
    QCOMPARE(m_sketchResults.size(), size_t(2));
    ClipCache files(m_database->folder());
    QElapsedTimer timer;
    timer.start();
    const Result<Composition> c =
        AutoComposer::compose(*m_database, m_sketchResults, files.loader());
    const double ms = timer.nsecsElapsed() * 1e-6;
    QVERIFY2(c.ok(), qPrintable(c.error()));
    QCOMPARE(c->segments.size(), size_t(2));
    for (size_t s = 0; s < 2; ++s)
        qInfo("segment %d: %s [%s], result %d, cost %.4f, matched %d-%d, plays %d-%d", int(s) + 1,
              qPrintable(c->segments[s].path), qPrintable(c->segments[s].label),
              c->segments[s].candidate + 1, c->segments[s].result.cost,
              c->segments[s].result.startFrame, c->segments[s].result.endFrame,
              c->segments[s].first, c->segments[s].last);
    QVERIFY2(c->segments[0].label.startsWith(u"walk"_qs), qPrintable(c->segments[0].label));
    QCOMPARE(c->segments[1].label, u"punch"_qs);
    const JunctionChoice &j = c->junctions[0];
    qInfo("blend %d frames (%s), pose %.3f, velocity %.3f; largest jump %.2f at frame %d, own "
          "step %.2f, hard cut %.2f; foot sliding %.3f per frame; composed in %.0f ms",
          j.blendFrames, j.continuous ? "continuous" : "not continuous", j.cost.pose,
          j.cost.velocity, j.quality.largestJump, j.quality.jumpFrame, j.ownStep, j.hardCutJump,
          j.quality.footSlidingPerFrame, ms);
    QVERIFY(j.continuous);
    QVERIFY(j.quality.largestJump <= j.ownStep);

    // Exported, read back, continuous.
    const QString out = m_dir.filePath(u"walk_then_punch.bvh"_qs);
    const Status saved = MotionFile::save(c->motion->motion, out);
    QVERIFY2(saved.ok(), qPrintable(saved.error()));
    const Result<Motion> back = MotionFile::loadFirst(out);
    QVERIFY2(back.ok(), qPrintable(back.error()));
    QCOMPARE(back->frameCount(), c->motion->motion.frameCount());
    QCOMPARE(back->jointCount(), c->motion->motion.jointCount());
    QVERIFY(test::maxJointError(*back, c->motion->motion) < 1e-4);
    double own = 0;
    for (const SegmentChoice &s : c->segments)
        own = std::max(own, largestStep(*cut(*files.load(s.path, s.take), s.first, s.last)));
    const TransitionQuality whole = measureTransition(*back, 0, back->frameCount() - 1);
    qInfo("exported %d frames: largest step anywhere %.2f at frame %d, the clips' own %.2f",
          back->frameCount(), whole.largestJump, whole.jumpFrame, own);
    QVERIFY(whole.largestJump <= own * (1 + 1e-4)); // BVH keeps six decimals
}

// The note's table: each of the top walks into each of the top punch-segment candidates, the
// chosen blend against a hard cut.
void TestAutoCompose::blendAgainstHardCut()
{
    QVERIFY(m_database);
    ClipCache files(m_database->folder());
    int pairs = 0, continuous = 0;
    double blendJumps = 0, cutJumps = 0;
    qInfo("%-34s %-40s %5s %9s %9s %9s %9s %9s", "from", "into", "blend", "jump", "own", "cut jump",
          "slide", "cut slide");
    for (size_t a = 0; a < 4 && a < m_sketchResults[0].size(); ++a)
        for (size_t b = 0; b < 4 && b < m_sketchResults[1].size(); ++b) {
            const Result<Composition> c = AutoComposer::compose(
                *m_database, {{m_sketchResults[0][a]}, {m_sketchResults[1][b]}}, files.loader());
            QVERIFY2(c.ok(), qPrintable(c.error()));
            const JunctionChoice &j = c->junctions[0];
            std::vector<Motion> clips;
            for (const SegmentChoice &s : c->segments)
                clips.push_back(*cut(*files.load(s.path, s.take), s.first, s.last));
            const Result<ComposedMotion> hard = concatenated(clips, {0});
            QVERIFY(hard.ok());
            const TransitionQuality h = transitionQuality(*hard)[0];
            QCOMPARE(h.largestJump, j.hardCutJump);
            // Sliding over the same stretch as the blend's, so that the two compare.
            const int start = hard->transitions[0].start;
            const TransitionQuality hs = measureTransition(
                hard->motion, start - j.blendFrames / 2 - 1, start + (j.blendFrames + 1) / 2);
            qInfo("%-34s %-40s %5d %9.2f %9.2f %9.2f %9.3f %9.3f",
                  qPrintable(c->segments[0].path.section(u'/', -1)),
                  qPrintable(c->segments[1].path.section(u'/', -1)), j.blendFrames,
                  j.quality.largestJump, j.ownStep, h.largestJump, j.quality.footSlidingPerFrame,
                  hs.footSlidingPerFrame);
            ++pairs;
            continuous += j.continuous;
            blendJumps += j.quality.largestJump;
            cutJumps += h.largestJump;
            if (j.continuous)
                QVERIFY(j.quality.largestJump <= j.ownStep);
        }
    QVERIFY(pairs >= 10);
    qInfo("%d pairs, %d continuous; mean largest jump %.2f blended, %.2f hard cut", pairs,
          continuous, blendJumps / pairs, cutJumps / pairs);
    QVERIFY(blendJumps < cutJumps);
}

void TestAutoCompose::composeCommand()
{
    QVERIFY(m_database);
    const QString out = m_dir.filePath(u"cli.bvh"_qs);
    const Run r =
        cli({u"compose"_qs, u"--db"_qs, m_bandai, u"--catalog"_qs, m_catalog, u"--sketch"_qs,
             sketchFile(), u"--out"_qs, out, u"--top"_qs, u"5"_qs, u"--json"_qs});
    QVERIFY2(r.status == 0, r.err.constData());
    const QJsonObject o = QJsonDocument::fromJson(r.out).object();
    const QJsonArray segments = o[u"segments"_qs].toArray();
    QCOMPARE(segments.size(), 2);
    QVERIFY(segments[0][u"label"_qs].toString().startsWith(u"walk"_qs));
    QCOMPARE(segments[1][u"label"_qs].toString(), u"punch"_qs);
    QCOMPARE(segments[0][u"keyframes"_qs].toArray(), (QJsonArray{0, 1, 2}));
    QCOMPARE(segments[1][u"keyframes"_qs].toArray(), (QJsonArray{3, 4}));
    for (const QJsonValue &s : segments) {
        QVERIFY(QFileInfo::exists(m_bandai + u'/' + s[u"path"_qs].toString()));
        QVERIFY(s[u"clip_first"_qs].toInt() <= s[u"start_frame"_qs].toInt());
        QVERIFY(s[u"clip_last"_qs].toInt() >= s[u"end_frame"_qs].toInt());
    }
    const QJsonArray junctions = o[u"junctions"_qs].toArray();
    QCOMPARE(junctions.size(), 1);
    const QJsonObject j = junctions[0].toObject();
    QVERIFY(j[u"blend_frames"_qs].toInt() > 0);
    QVERIFY(j[u"largest_jump"_qs].toDouble() <= j[u"own_step"_qs].toDouble());
    QVERIFY(GraphJson::read(o[u"graph"_qs].toObject()).ok());
    const Result<Motion> written = MotionFile::loadFirst(out);
    QVERIFY2(written.ok(), qPrintable(written.error()));
    QCOMPARE(written->frameCount(), o[u"frames"_qs].toInt());
    qInfo("compose: search %.1f ms, composition %.1f ms", o[u"search_ms"_qs].toDouble(),
          o[u"compose_ms"_qs].toDouble());

    // Without --json: a line per segment and per junction, the file written.
    const QString glb = m_dir.filePath(u"cli.glb"_qs);
    const Run text = cli({u"compose"_qs, u"--db"_qs, m_bandai, u"--catalog"_qs, m_catalog,
                          u"--sketch"_qs, sketchFile(), u"--out"_qs, glb});
    QVERIFY2(text.status == 0, text.err.constData());
    QVERIFY2(text.out.contains("segment 2: ") && text.out.contains("blend of"),
             text.out.constData());
    QVERIFY(MotionFile::loadFirst(glb).ok());
}

void TestAutoCompose::composeCommandErrors()
{
    const QString out = m_dir.filePath(u"x.bvh"_qs);
    const QList<std::pair<QStringList, QString>> cases = {
        {{u"compose"_qs, u"--db"_qs, m_bandai, u"--sketch"_qs, sketchFile()}, u"usage"_qs},
        {{u"compose"_qs, u"--db"_qs, m_bandai, u"--catalog"_qs, m_catalog, u"--sketch"_qs,
          sketchFile(), u"--out"_qs, m_dir.filePath(u"x.txt"_qs)},
         u"cannot write this format"_qs},
        {{u"compose"_qs, u"--db"_qs, m_bandai, u"--catalog"_qs, m_catalog, u"--sketch"_qs,
          m_dir.filePath(u"none.json"_qs), u"--out"_qs, out},
         u"none.json"_qs},
        {{u"compose"_qs, u"--db"_qs, m_bandai, u"--catalog"_qs, m_catalog, u"--sketch"_qs,
          sketchFile(), u"--out"_qs, out, u"--top"_qs, u"0"_qs},
         u"--top"_qs},
        {{u"compose"_qs, u"--db"_qs, m_dir.filePath(u"nowhere"_qs), u"--sketch"_qs, sketchFile(),
          u"--out"_qs, out},
         u"nowhere"_qs}};
    for (const auto &[args, message] : cases) {
        const Run r = cli(args);
        QCOMPARE(r.status, 1);
        QVERIFY2(QString::fromUtf8(r.err).contains(message), r.err.constData());
        QCOMPARE(r.err.count('\n'), 1);
        QVERIFY(r.out.isEmpty());
    }
    QVERIFY(!QFileInfo::exists(out));
}

// A sketch's route becomes a Route node feeding the Output; one the node cannot take (a point
// beyond 10 km) is refused with the reason, not composed without it.
void TestAutoCompose::aRouteIsWalkedBeforeTheOutput()
{
    QVERIFY(m_database);
    ClipCache files(m_database->folder());
    AutoComposeOptions routed;
    routed.route.points = {{0, 0}, {10, 0}};
    const Result<Composition> c =
        AutoComposer::compose(*m_database, m_sketchResults, files.loader(), routed);
    QVERIFY2(c.ok(), qPrintable(c.error()));
    QVERIFY(c->routeNode > 0);
    const std::optional<int> output = c->graph.outputNode();
    QVERIFY(output);
    bool feeds = false;
    for (const GraphEdge &e : c->graph.edges())
        feeds = feeds || (e.from == c->routeNode && e.to == *output);
    QVERIFY(feeds);
    routed.route.points = {{0, 0}, {20'000, 0}};
    const Result<Composition> far =
        AutoComposer::compose(*m_database, m_sketchResults, files.loader(), routed);
    QVERIFY(!far);
    QVERIFY2(far.error().contains(u"points"_qs), qPrintable(far.error()));
}

// Generate on the sketch's timing (issue 22, time warping): a Warp after each clip plays the
// matched poses at the keyframes' times, counted from the first keyframe, which plays where its
// clip has it; every keyframe lands within a frame of its time, the poses there are the
// matched ones, and with the timing off the motion is the one composed without Warps.
void TestAutoCompose::theSketchsTimingIsFollowed()
{
    QVERIFY(m_database);
    ClipCache files(m_database->folder());
    const Result<Composition> plain =
        AutoComposer::compose(*m_database, m_sketchResults, files.loader());
    QVERIFY2(plain.ok(), qPrintable(plain.error()));
    AutoComposeOptions timed;
    timed.keyTimes = m_keyTimes;
    const Result<Composition> c =
        AutoComposer::compose(*m_database, m_sketchResults, files.loader(), timed);
    QVERIFY2(c.ok(), qPrintable(c.error()));
    const double fps = c->motion->motion.fps();
    const std::pair<int, int> first = c->segments[0].keyFrames.at(0);
    const double origin = first.second - m_keyTimes[0][size_t(first.first)] * fps;
    int keys = 0;
    for (size_t s = 0; s < c->segments.size(); ++s) {
        QVERIFY(c->segments[s].warpNode > 0);
        QVERIFY(!c->segments[s].keyFrames.empty());
        for (const auto &[q, frame] : c->segments[s].keyFrames) {
            const double asked = origin + m_keyTimes[s][size_t(q)] * fps;
            qInfo("segment %d keyframe %d: frame %d, sketched %.1f", int(s) + 1, q + 1, frame,
                  asked);
            QVERIFY(std::abs(frame - asked) <= 1.0);
            ++keys;
        }
    }
    QCOMPARE(keys, 5);
    QVERIFY(c->motion->notes.isEmpty());
    // As captured: Warps that only mark the poses, and the same motion as no Warps at all.
    AutoComposeOptions captured = timed;
    captured.followTiming = false;
    const Result<Composition> off =
        AutoComposer::compose(*m_database, m_sketchResults, files.loader(), captured);
    QVERIFY2(off.ok(), qPrintable(off.error()));
    QCOMPARE(off->motion->motion.frameCount(), plain->motion->motion.frameCount());
    QCOMPARE(test::maxJointError(off->motion->motion, plain->motion->motion), 0.0);
    QCOMPARE(off->segments[0].keyFrames.size(), c->segments[0].keyFrames.size());
}

// Generate with the drawings: each keyframe's pose is nearer its drawing than the clip's own,
// where the sketch has it; at follow 0 the composition is the one without drawings, bit for
// bit; "Follow drawing" set to 0 in the graph plays each segment's clip as the plain
// composition does; and undone it gives back the bent motion.
void TestAutoCompose::theDrawnPosesAreFollowed()
{
    QVERIFY(m_database);
    ClipCache files(m_database->folder());
    AutoComposeOptions timed;
    timed.keyTimes = m_keyTimes;
    const Result<Composition> plain =
        AutoComposer::compose(*m_database, m_sketchResults, files.loader(), timed);
    QVERIFY2(plain.ok(), qPrintable(plain.error()));
    AutoComposeOptions drawn = timed;
    drawn.drawings = m_drawings;
    drawn.followDrawing = 0;
    const Result<Composition> none =
        AutoComposer::compose(*m_database, m_sketchResults, files.loader(), drawn);
    QVERIFY(none.ok());
    auto same = [](const Motion &a, const Motion &b) {
        if (a.frameCount() != b.frameCount() || a.jointCount() != b.jointCount())
            return false;
        for (int f = 0; f < a.frameCount(); ++f)
            for (int j = 0; j < a.jointCount(); ++j)
                if (a.rotation(f, j).coeffs() != b.rotation(f, j).coeffs() ||
                    a.translation(f, j) != b.translation(f, j))
                    return false;
        return true;
    };
    QVERIFY(same(none->motion->motion, plain->motion->motion));

    drawn.followDrawing = 1;
    Result<Composition> bent =
        AutoComposer::compose(*m_database, m_sketchResults, files.loader(), drawn);
    QVERIFY2(bent.ok(), qPrintable(bent.error()));
    QVERIFY(!same(bent->motion->motion, plain->motion->motion));
    const HumanoidMap map = *HumanoidMap::detect(bent->motion->motion);
    for (size_t s = 0; s < bent->segments.size(); ++s) {
        std::vector<StickPose> before, after;
        std::vector<DrawnPose> drawings;
        for (const auto &[q, frame] : bent->segments[s].keyFrames) {
            drawings.push_back(m_drawings[s][size_t(q)]);
            before.push_back(map.stickPose(worldPositions(plain->motion->motion, frame)));
            after.push_back(map.stickPose(worldPositions(bent->motion->motion, frame)));
        }
        const DrawingFit was = DrawingFit::best(before, drawings);
        const DrawingFit now = DrawingFit::best(after, drawings);
        for (size_t k = 0; k < drawings.size(); ++k) {
            qInfo("segment %d keyframe %d: %.1f%% of the height from its drawing, was %.1f%%",
                  int(s + 1), int(k + 1), 100 * now.keys[k].error, 100 * was.keys[k].error);
            QVERIFY(now.keys[k].error < was.keys[k].error);
        }
    }

    // Set to 0 in the graph and undone: the bent motion again.
    QUndoStack undo;
    for (const SegmentChoice &segment : bent->segments) {
        QVERIFY(segment.warpNode > 0);
        undo.push(
            new SetParameterCommand(&bent->graph, segment.warpNode, u"follow"_qs, 0.0, false));
    }
    const GraphEvaluation off = bent->graph.evaluate();
    QVERIFY(off.ok());
    // Each segment placed as the plain composition placed it (the first always is; a later
    // one may have been placed after a longer bent one) plays the plain one's frames.
    auto placed = [](const Composition &c, size_t s) {
        QVariantMap warp = c.graph.node(c.segments[s].warpNode)->parameters;
        warp.remove(u"drawings"_qs);
        warp.remove(u"follow"_qs);
        return std::pair(c.graph.node(c.segments[s].clipNode)->parameters, warp);
    };
    size_t asPlain = 0;
    for (size_t s = 0; s < bent->segments.size(); ++s) {
        if (placed(*bent, s) != placed(*plain, s))
            continue;
        const GraphEvaluation unbent = bent->graph.lastEvaluation(bent->segments[s].warpNode);
        const GraphEvaluation captured = plain->graph.lastEvaluation(plain->segments[s].warpNode);
        QVERIFY(unbent.ok() && captured.ok());
        QVERIFY(same(unbent.result->motion, captured.result->motion));
        ++asPlain;
    }
    QVERIFY(asPlain >= 1);
    while (undo.canUndo())
        undo.undo();
    const GraphEvaluation back = bent->graph.evaluate();
    QVERIFY(back.ok());
    QVERIFY(same(back.result->motion, bent->motion->motion));
}

QTEST_GUILESS_MAIN(TestAutoCompose)
#include "test_autocompose.moc"
