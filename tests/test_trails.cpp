// Motion trails (issue 25): the shape a drawn trail is compared by, and a trail drawn on a
// walk's keyframe telling a turn to the left from a turn to the right, which the poses alone
// do not.

#include "TestData.h"
#include "analysis/JointPaths.h"
#include "database/MotionDatabase.h"
#include "database/MotionIndexer.h"
#include "search/SearchEngine.h"
#include "sketch/SketchQuery.h"
#include "sketch/SketchSynthesizer.h"
#include "sketch/TrailAgreement.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <numbers>
#include <optional>

using namespace ms;

class TestTrails : public QObject
{
    Q_OBJECT
private slots:
    void initTestCase();
    void aShapeIsFreeOfPlaceAndSizeButNotOfDirection();
    void aTrailStaysWithTheHandItWasDrawnFrom();
    void everyMotionKeepsItsJointPaths();
    void aTrailDrawnTheOtherWayRoundChangesTheRanking();

private:
    struct Ranking
    {
        int sameTurn = 0;        // results in the top 5 that turn as the source does
        double sameTurnCost = 0; // mean trail cost of those results among the top 10
        bool allHaveTrailCost = true;
    };
    // The source's keyframes at a third and two thirds of it, drawn from a camera looking
    // down; with a trail of the pelvis from the first to the second (reversed: drawn from its
    // end), or none.
    Ranking ranked(int source, std::optional<bool> reversed);

    QTemporaryDir m_dir;
    std::optional<MotionDatabase> m_db;
    std::unique_ptr<PoseLifter> m_lifter;
};

void TestTrails::initTestCase()
{
    QStringList turns[2];
    for (const QString &file : test::bandaiFiles()) {
        const QString name = QFileInfo(file).fileName();
        if (name.startsWith(u"dataset-2_walk-turn-left_"_qs))
            turns[0] << file;
        else if (name.startsWith(u"dataset-2_walk-turn-right_"_qs))
            turns[1] << file;
    }
    if (turns[0].isEmpty() || turns[1].isEmpty())
        return;
    const QString folder = m_dir.filePath(u"library"_qs);
    QVERIFY(QDir().mkpath(folder));
    // Ten of each, from every style the captures have.
    for (const QStringList &files : turns)
        for (qsizetype i = 0; i < 10; ++i) {
            const QString &file = files[i * files.size() / 10];
            QVERIFY(QFile::copy(file, folder + u'/' + QFileInfo(file).fileName()));
        }
    IndexOptions options;
    options.labelPattern = u"^dataset-\\d+_(?<label>[^_]+)_"_qs;
    const Result<IndexSummary> indexed = MotionIndexer::index(folder, options);
    QVERIFY2(indexed.ok(), qPrintable(indexed.error()));
    Result<MotionDatabase> db = MotionDatabase::open(folder);
    QVERIFY2(db.ok(), qPrintable(db.error()));
    QCOMPARE(db->motionCount(), 20);
    m_db = std::move(*db);
    m_lifter = std::make_unique<PoseLifter>(*m_db);
}

// A trail is compared by its shape: wherever it is drawn and however large, but in the
// direction it was drawn.
void TestTrails::aShapeIsFreeOfPlaceAndSizeButNotOfDirection()
{
    std::vector<Eigen::Vector2d> arc, moved, reversed;
    for (int i = 0; i <= 20; ++i) {
        const double a = std::numbers::pi * i / 20;
        arc.emplace_back(std::cos(a), std::sin(a));
        moved.emplace_back(300 + 80 * std::cos(a), 40 + 80 * std::sin(a));
    }
    reversed.assign(arc.rbegin(), arc.rend());
    const auto distance = [](const std::vector<Eigen::Vector2d> &a,
                             const std::vector<Eigen::Vector2d> &b) {
        const std::vector<Eigen::Vector2d> p = TrailAgreement::shape(a, 1e-3);
        const std::vector<Eigen::Vector2d> q = TrailAgreement::shape(b, 1e-3);
        double d = 0;
        for (size_t k = 0; k < p.size(); ++k)
            d += (p[k] - q[k]).squaredNorm();
        return d / double(p.size());
    };
    QCOMPARE(TrailAgreement::shape(arc, 1e-3).size(), size_t(TrailAgreement::kPoints));
    QVERIFY(distance(arc, moved) < 1e-9);
    QVERIFY2(distance(arc, reversed) > 1.0, qPrintable(QString::number(distance(arc, reversed))));
    // Compared elastically: the same line gone along at another pace is the same shape, and
    // it is still the wrong way round reversed.
    const std::vector<Eigen::Vector2d> a = TrailAgreement::shape(arc, 1e-3);
    std::vector<Eigen::Vector2d> uneven;
    for (int i = 0; i <= 20; ++i) {
        const double t = std::pow(i / 20.0, 2); // slow at first, then fast
        uneven.emplace_back(std::cos(std::numbers::pi * t), std::sin(std::numbers::pi * t));
    }
    QCOMPARE(TrailAgreement::distance(a, a), 0.0);
    QVERIFY(TrailAgreement::distance(a, TrailAgreement::shape(uneven, 1e-3)) < 0.01);
    QVERIFY(TrailAgreement::distance(a, TrailAgreement::shape(reversed, 1e-3)) > 0.5);
    // Two sweeps against three of a back-and-forth: closer elastically than point for point.
    std::vector<Eigen::Vector2d> two, three;
    for (int i = 0; i <= 60; ++i) {
        two.emplace_back(std::sin(2 * std::numbers::pi * i / 60.0), 0.1 * i / 60.0);
        three.emplace_back(std::sin(3 * std::numbers::pi * i / 60.0), 0.1 * i / 60.0);
    }
    const std::vector<Eigen::Vector2d> p = TrailAgreement::shape(two, 1e-3);
    const std::vector<Eigen::Vector2d> q = TrailAgreement::shape(three, 1e-3);
    double pointForPoint = 0;
    for (size_t k = 0; k < p.size(); ++k)
        pointForPoint += (p[k] - q[k]).squaredNorm();
    pointForPoint /= double(p.size());
    QVERIFY2(
        TrailAgreement::distance(p, q) < 0.5 * pointForPoint,
        qPrintable(u"%1 against %2"_qs.arg(TrailAgreement::distance(p, q)).arg(pointForPoint)));
    // A joint that hardly moves is a point, not a trail blown up to any size.
    std::vector<Eigen::Vector2d> still;
    for (int i = 0; i <= 20; ++i)
        still.emplace_back(1e-4 * std::cos(i), 1e-4 * std::sin(i));
    for (const Eigen::Vector2d &point : TrailAgreement::shape(still, 0.05))
        QVERIFY(point.norm() < 0.01);
    QVERIFY(TrailAgreement::shape({{1, 1}}, 0.05).empty());
}

// Which drawn arm is "right" is the reading's guess: when it changes after a trail was drawn
// from a hand (an arm drawn on, a limb redrawn), the trail stays with the hand it starts on.
void TestTrails::aTrailStaysWithTheHandItWasDrawnFrom()
{
    RecognizedFigure figure;
    figure.joints.fill(Eigen::Vector2d(200, 200));
    figure.joints[toIndex(StickJoint::LeftWrist)] = {120, 150};
    figure.joints[toIndex(StickJoint::RightWrist)] = {280, 150};
    figure.joints[toIndex(StickJoint::LeftAnkle)] = {170, 380};
    figure.joints[toIndex(StickJoint::RightAnkle)] = {230, 380};
    figure.figureHeight = 300;
    const std::vector<Trail> trails = {
        {StickJoint::LeftWrist, {{282, 148}, {320, 120}, {340, 80}}}, // starts on the right one
        {StickJoint::RightAnkle, {{232, 382}, {260, 380}}},           // on its own
        {StickJoint::Pelvis, {{200, 200}, {260, 210}}},
        {StickJoint::LeftKnee, {{0, 0}, {1, 1}}}, // no trail joint: left out
    };
    const TrailAgreement agreement({trails}, {figure});
    const std::vector<StickJoint> joints = agreement.joints();
    QCOMPARE(joints.size(), size_t(3));
    QCOMPARE(joints[0], StickJoint::RightWrist);
    QCOMPARE(joints[1], StickJoint::RightAnkle);
    QCOMPARE(joints[2], StickJoint::Pelvis);
}

// The index keeps where the hands, feet and pelvis of every motion go, at JointPaths::kRate:
// a walk's pelvis travels, its start at the origin.
void TestTrails::everyMotionKeepsItsJointPaths()
{
    if (!m_db)
        QSKIP("motion data not found: run ../shared/data/unpack.sh or set MOTIONSKETCH_DATA");
    for (int i = 0; i < m_db->motionCount(); ++i) {
        const DatabaseMotion &m = m_db->motion(i);
        const JointPaths &paths = m_db->jointPaths(i);
        QCOMPARE(paths.sampleCount(),
                 int(std::floor((m.frames - 1) / m.fps * JointPaths::kRate)) + 1);
        QVERIFY(paths.at(0, 0).norm() < 1e-6);
        const Eigen::Vector3d end = paths.at(1e9, 0);
        QVERIFY2(Eigen::Vector2d(end.x(), end.z()).norm() > 1.0,
                 qPrintable(m.name)); // more than a body height walked
    }
}

TestTrails::Ranking TestTrails::ranked(int source, std::optional<bool> reversed)
{
    const DatabaseMotion &m = m_db->motion(source);
    const JointPaths &paths = m_db->jointPaths(source);
    SketchCamera camera;
    camera.yaw = 0.7;
    camera.pitch = 20 * std::numbers::pi / 180;
    SketchSynthesizer hand(quint32(40 + source));
    const int n = int(m.keyframes.size());
    const int rows[2] = {m.firstKeyframe + n / 3, m.firstKeyframe + 2 * n / 3};
    Sketch sketch;
    for (int c = 0; c < 2; ++c) {
        SketchKeyframe keyframe;
        keyframe.time = m.keyframes[size_t(rows[c] - m.firstKeyframe)] / m.fps;
        const SynthesisedKeyframe drawn = hand.draw(m_db->keyframePose(rows[c], rows[0]), camera);
        keyframe.strokes = drawn.strokes;
        if (c == 0 && reversed) {
            const double t0 = keyframe.time;
            const double t1 = m.keyframes[size_t(rows[1] - m.firstKeyframe)] / m.fps;
            Trail trail = hand.drawTrail(StickJoint::Pelvis,
                                         paths.seenFrom(t0, t1, trailJointIndex(StickJoint::Pelvis),
                                                        24, m_db->keyframeHeading(rows[0])),
                                         camera, drawn);
            if (*reversed)
                std::reverse(trail.points.begin(), trail.points.end());
            keyframe.trails.push_back(trail);
        }
        sketch.keyframes.push_back(keyframe);
    }
    SketchQueryOptions read;
    read.excludeMotion = source;
    const Result<std::vector<Query>> queries = SketchQuery::queries(sketch, *m_lifter, read);
    Ranking out;
    if (!queries) {
        qWarning("%s", qPrintable(queries.error()));
        return out;
    }
    SearchOptions options;
    options.exclude = {m.path};
    options.top = 10;
    const std::vector<SearchResult> results =
        SearchEngine::search(*m_db, queries->front(), options);
    int same = 0;
    for (size_t r = 0; r < results.size(); ++r) {
        const bool sameTurn = m_db->motion(results[r].motion).label == m.label;
        out.allHaveTrailCost =
            out.allHaveTrailCost && (results[r].trailCost >= 0) == bool(reversed);
        if (r < 5 && sameTurn)
            ++out.sameTurn;
        if (sameTurn) {
            out.sameTurnCost += results[r].trailCost;
            ++same;
        }
    }
    out.sameTurnCost /= std::max(1, same);
    return out;
}

// Drawn as it went, the pelvis's trail brings the clips that turn the same way up; drawn the
// other way round, it is the route of a turn the other way travelled backwards, and those
// clips fall.
void TestTrails::aTrailDrawnTheOtherWayRoundChangesTheRanking()
{
    if (!m_db)
        QSKIP("motion data not found: run ../shared/data/unpack.sh or set MOTIONSKETCH_DATA");
    int poseOnly = 0, withTrail = 0, reversed = 0, sources = 0;
    double costAsDrawn = 0, costReversed = 0;
    for (int source = 0; source < m_db->motionCount(); source += 3) {
        const Ranking none = ranked(source, std::nullopt);
        const Ranking asDrawn = ranked(source, false);
        const Ranking backwards = ranked(source, true);
        QVERIFY(none.allHaveTrailCost && asDrawn.allHaveTrailCost && backwards.allHaveTrailCost);
        poseOnly += none.sameTurn;
        withTrail += asDrawn.sameTurn;
        reversed += backwards.sameTurn;
        costAsDrawn += asDrawn.sameTurnCost;
        costReversed += backwards.sameTurnCost;
        ++sources;
    }
    const QString report = u"%1 sources, of their top 5 turning the same way: pose only %2, with "
                           u"the trail %3, reversed %4; trail cost of those %5 as drawn, %6 "
                           u"reversed"_qs.arg(sources)
                               .arg(poseOnly)
                               .arg(withTrail)
                               .arg(reversed)
                               .arg(costAsDrawn / sources, 0, 'f', 3)
                               .arg(costReversed / sources, 0, 'f', 3);
    qInfo("%s", qPrintable(report));
    // 7 sources: pose only 15, with the trail 16, reversed 13; trail costs 0.33 and 1.91.
    QVERIFY2(withTrail >= poseOnly, qPrintable(report));
    QVERIFY2(reversed < withTrail, qPrintable(report));
    QVERIFY2(costReversed > 2 * costAsDrawn, qPrintable(report));
}

QTEST_GUILESS_MAIN(TestTrails)
#include "test_trails.moc"
