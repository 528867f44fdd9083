// The built-in demo library: each performance does what its name says (on real forward
// kinematics, feet on the ground, planted feet not sliding), the library indexes with its
// labels, search by example finds each action's other styles, and the sample sketch of a walk
// then a punch finds a walk and a punch in it.

#include "TestData.h"
#include "database/MotionDatabase.h"
#include "database/MotionIndexer.h"
#include "demo/DemoLibrary.h"
#include "demo/DemoPerformances.h"
#include "humanoid/HumanoidMap.h"
#include "motion/ForwardKinematics.h"
#include "search/SearchEngine.h"
#include "sketch/PoseLifter.h"
#include "sketch/SketchFile.h"
#include "sketch/SketchQuery.h"

#include <QTemporaryDir>
#include <QTest>

using namespace ms;

namespace {

struct Trajectory
{
    std::vector<StickPose> poses;
    std::vector<double> lowestFoot; // the feet's lowest point above the ground, per frame
    double height = 0;              // body height (StickFigure)
};

Trajectory trajectoryOf(const Motion &m)
{
    Trajectory t;
    const Result<HumanoidMap> map = HumanoidMap::detect(m);
    if (!map)
        return t;
    std::vector<int> feet;
    for (int j = 0; j < m.jointCount(); ++j)
        if (m.skeleton().joint(j).name.contains(u"Foot") ||
            m.skeleton().joint(j).name.contains(u"Toe"))
            feet.push_back(j);
    for (int f = 0; f < m.frameCount(); ++f) {
        const std::vector<Eigen::Vector3d> at = worldPositions(m, f);
        t.poses.push_back(map->stickPose(at));
        double lowest = 1e300;
        for (int j : feet)
            lowest = std::min(lowest, at[j].y());
        t.lowestFoot.push_back(lowest);
    }
    t.height = bodyHeight(t.poses.front());
    return t;
}

// Each side's foot joints (ankle, ball, toe tip), left first.
std::vector<std::vector<int>> feetBySide(const Motion &m)
{
    std::vector<std::vector<int>> sides(2);
    for (int j = 0; j < m.jointCount(); ++j) {
        const QString &name = m.skeleton().joint(j).name;
        if (name.contains(u"Foot") || name.contains(u"Toe"))
            sides[name.startsWith(u"Left") ? 0 : 1].push_back(j);
    }
    return sides;
}

Eigen::Vector3d joint(const StickPose &p, StickJoint j)
{
    return p[toIndex(j)];
}

// The body's forward direction on the ground: the hip line (to the left) crossed with up.
Eigen::Vector3d forwardOf(const StickPose &p)
{
    const Eigen::Vector3d left = joint(p, StickJoint::LeftHip) - joint(p, StickJoint::RightHip);
    return Eigen::Vector3d(-left.z(), 0, left.x()).normalized();
}

} // namespace

class TestDemo : public QObject
{
    Q_OBJECT
private slots:
    void everyClipStandsOnTheGround();
    void gaitsTravelWithoutSliding();
    void actionsDoWhatTheySay();
    void libraryIndexesWithLabels();
    void eachActionFindsItsOtherStyles();
    void sampleSketchFindsWalkThenPunch();

private:
    QString library();
    QTemporaryDir m_dir;
};

QString TestDemo::library()
{
    const QString folder = m_dir.filePath(u"demo"_qs);
    if (!DemoLibrary::isComplete(folder)) {
        const Status s = DemoLibrary::write(folder);
        if (!s)
            qWarning("%s", qPrintable(s.error()));
    }
    return folder;
}

void TestDemo::everyClipStandsOnTheGround()
{
    const std::vector<DemoClip> clips = DemoPerformances::all();
    QCOMPARE(int(clips.size()), 24);
    for (const DemoClip &c : clips) {
        const Trajectory t = trajectoryOf(c.motion);
        QVERIFY2(!t.poses.empty(), qPrintable(c.motion.name() + u": not a humanoid"_qs));
        QVERIFY(c.motion.frameCount() >= 45);
        QVERIFY2(std::abs(t.height - 150) < 20, qPrintable(QString::number(t.height)));
        int onGround = 0;
        for (double y : t.lowestFoot) {
            QVERIFY2(y > -0.01, qPrintable(c.motion.name() + u" sinks"_qs));
            onGround += y < 0.01;
        }
        // Only a jump's flight (and a run's) leaves the ground.
        const double share = double(onGround) / t.lowestFoot.size();
        QVERIFY2(share > (c.action == u"jump" || c.action == u"run" ? 0.5 : 0.99),
                 qPrintable(c.motion.name() + QStringLiteral(": on the ground %1").arg(share)));
    }
}

void TestDemo::gaitsTravelWithoutSliding()
{
    for (const QString &action : {u"walk"_qs, u"run"_qs})
        for (const QString &style : DemoPerformances::styles()) {
            const Motion m = DemoPerformances::perform(action, style);
            const Trajectory t = trajectoryOf(m);
            const Eigen::Vector3d start = joint(t.poses.front(), StickJoint::Pelvis);
            const Eigen::Vector3d end = joint(t.poses.back(), StickJoint::Pelvis);
            Eigen::Vector3d travel = end - start;
            travel.y() = 0;
            const double speed = travel.norm() / 100 / m.duration(); // m/s
            const QString what = m.name() + QStringLiteral(": %1 m/s").arg(speed);
            QVERIFY2(action == u"walk" ? speed > 0.6 && speed < 2.2 : speed > 1.8 && speed < 6,
                     qPrintable(what));
            // Forward, the way the body faces.
            QVERIFY2(travel.normalized().dot(forwardOf(t.poses.front())) > 0.95, qPrintable(what));
            // The foot on the ground stays where it is planted: each side's lowest point (heel
            // or toe) while it touches the ground.
            double worstSlide = 0;
            for (int f = 1; f < m.frameCount(); ++f)
                for (const std::vector<int> &side : feetBySide(m)) {
                    const std::vector<Eigen::Vector3d> before = worldPositions(m, f - 1),
                                                       now = worldPositions(m, f);
                    const int contact =
                        *std::min_element(side.begin(), side.end(),
                                          [&](int a, int b) { return now[a].y() < now[b].y(); });
                    if (now[contact].y() > 0.5 || before[contact].y() > 0.5)
                        continue; // in the air
                    const Eigen::Vector3d slide = now[contact] - before[contact];
                    worstSlide = std::max(worstSlide, Eigen::Vector2d(slide.x(), slide.z()).norm());
                }
            QVERIFY2(worstSlide < 2.5,
                     qPrintable(
                         what +
                         QStringLiteral(", planted foot slides %1 cm per frame").arg(worstSlide)));
        }
}

void TestDemo::actionsDoWhatTheySay()
{
    for (const QString &style : DemoPerformances::styles()) {
        auto most = [&](const QString &action, auto measure) {
            const Trajectory t = trajectoryOf(DemoPerformances::perform(action, style));
            double best = -1e300;
            for (const StickPose &p : t.poses)
                best = std::max(best, measure(p) / t.height);
            return best;
        };
        const QString what = u"style "_qs + style;
        // A punch reaches out in front of the chest.
        QVERIFY2(most(u"punch"_qs,
                      [](const StickPose &p) {
                          return (joint(p, StickJoint::RightWrist) - joint(p, StickJoint::Neck))
                              .dot(forwardOf(p));
                      }) > 0.3,
                 qPrintable(what));
        // A kick raises the foot to the height of the hips or near it.
        QVERIFY2(most(u"kick"_qs,
                      [](const StickPose &p) { return joint(p, StickJoint::RightAnkle).y(); }) >
                     0.4,
                 qPrintable(what));
        // A jump takes both feet off the ground.
        QVERIFY2(most(u"jump"_qs,
                      [](const StickPose &p) {
                          return std::min(joint(p, StickJoint::LeftAnkle).y(),
                                          joint(p, StickJoint::RightAnkle).y());
                      }) > 0.15,
                 qPrintable(what));
        // A wave lifts the hand above the head.
        QVERIFY2(most(u"wave"_qs,
                      [](const StickPose &p) {
                          return joint(p, StickJoint::RightWrist).y() -
                                 joint(p, StickJoint::Head).y();
                      }) > 0,
                 qPrintable(what));
        // A bow brings the head down, a squat the pelvis, from where they stand.
        auto drop = [&](const QString &action, StickJoint j) {
            const Trajectory t = trajectoryOf(DemoPerformances::perform(action, style));
            double lowest = 1e300;
            for (const StickPose &p : t.poses)
                lowest = std::min(lowest, joint(p, j).y());
            return (joint(t.poses.front(), j).y() - lowest) / t.height;
        };
        QVERIFY2(drop(u"bow"_qs, StickJoint::Head) > 0.12, qPrintable(what));
        QVERIFY2(drop(u"squat"_qs, StickJoint::Pelvis) > 0.2, qPrintable(what));
    }
}

void TestDemo::libraryIndexesWithLabels()
{
    const QString folder = library();
    QVERIFY(DemoLibrary::isComplete(folder));
    const Result<IndexSummary> s = MotionIndexer::index(folder, {});
    QVERIFY2(s.ok(), qPrintable(s.error()));
    QCOMPARE(s->motions, 24);
    QVERIFY(s->failures.empty());
    const Result<MotionDatabase> db = MotionDatabase::open(folder);
    QVERIFY(db.ok());
    for (const DatabaseMotion &m : db->motions())
        QCOMPARE(m.label, QFileInfo(m.path).baseName().section(u'_', 0, 0));
}

void TestDemo::eachActionFindsItsOtherStyles()
{
    // Leave-one-out by example: three poses of each clip; the best other clip is the same
    // action in another style.
    const QString folder = library();
    QVERIFY(MotionIndexer::index(folder, {}).ok());
    const Result<MotionDatabase> db = MotionDatabase::open(folder);
    QVERIFY(db.ok());
    int right = 0;
    QStringList wrong;
    for (const DatabaseMotion &m : db->motions()) {
        const int n = int(m.keyframes.size());
        const Motion motion =
            DemoPerformances::perform(m.label, QFileInfo(m.path).baseName().section(u'_', 1));
        const Result<Query> q = Query::fromMotion(
            motion, {m.keyframes[n / 5], m.keyframes[n / 2], m.keyframes[4 * n / 5]});
        QVERIFY(q.ok());
        SearchOptions options;
        options.top = 1;
        options.exclude = {m.path};
        const std::vector<SearchResult> r = SearchEngine::search(*db, *q, options);
        QCOMPARE(int(r.size()), 1);
        if (db->motion(r.front().motion).label == m.label)
            ++right;
        else
            wrong << m.path + u" → "_qs + db->motion(r.front().motion).path;
    }
    QVERIFY2(right >= 22,
             qPrintable(QStringLiteral("%1 of 24; wrong: %2").arg(right).arg(wrong.join(u", "))));
}

void TestDemo::sampleSketchFindsWalkThenPunch()
{
    const QString folder = library();
    QVERIFY(MotionIndexer::index(folder, {}).ok());
    const Result<MotionDatabase> db = MotionDatabase::open(folder);
    QVERIFY(db.ok());
    const Result<Sketch> sketch =
        SketchFile::read(QFINDTESTDATA("data/sketches/walk_then_punch.json"));
    QVERIFY2(sketch.ok(), qPrintable(sketch.error()));
    const PoseLifter lifter(*db);
    const Result<std::vector<Query>> queries = SketchQuery::queries(*sketch, lifter);
    QVERIFY2(queries.ok(), qPrintable(queries.error()));
    QCOMPARE(int(queries->size()), 2);
    const QStringList expected{u"walk"_qs, u"punch"_qs};
    for (int s = 0; s < 2; ++s) {
        SearchOptions options;
        options.top = 3;
        const std::vector<SearchResult> r = SearchEngine::search(*db, (*queries)[s], options);
        QVERIFY(!r.empty());
        int hits = 0;
        for (const SearchResult &x : r)
            hits += db->motion(x.motion).label == expected[s];
        // Two of the top three are the sketched action (run_tired is as slow as a walk).
        QVERIFY2(hits >= 2, qPrintable(QStringLiteral("segment %1: %2 of 3, first %3")
                                           .arg(s + 1)
                                           .arg(hits)
                                           .arg(db->motion(r.front().motion).path)));
    }
}

QTEST_GUILESS_MAIN(TestDemo)
#include "test_demo.moc"
