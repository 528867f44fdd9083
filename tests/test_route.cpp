// A clip's travel bent onto a route drawn on the floor (issue 25): the walk goes the way the
// route goes, from its start and facing along it, its planted feet still planted; and a walk
// goes on along its own cycle for as far as a route needs.

#include "TestData.h"
#include "compose/MotionAlign.h"
#include "compose/RouteBend.h"
#include "compose/TransitionQuality.h"
#include "compose/WalkCycle.h"
#include "demo/DemoPerformances.h"
#include "io/MotionFile.h"
#include "motion/Units.h"

#include <QTest>

#include <cmath>
#include <numbers>

using namespace ms;
using Eigen::Vector2d;

namespace {

const QString kBandaiWalk = u"bandai-namco/dataset/Bandai-Namco-Research-Motiondataset-1/data/"
                            u"dataset-1_walk_normal_001.bvh"_qs;

// Degrees between two headings.
double degreesApart(double a, double b)
{
    return std::abs(std::remainder(a - b, 2 * std::numbers::pi)) * 180 / std::numbers::pi;
}

// How far the clip's pelvis travels over the floor, in metres.
double travelled(const Motion &m)
{
    const PlacementReader reader(m);
    const Eigen::Vector3d a = reader.at(m, 0).position,
                          b = reader.at(m, m.frameCount() - 1).position;
    return (b - a).norm() * lengthUnitOf(m).meters;
}

// The bend turns the whole body, and each planted foot with it: the feet the clip plants must
// stay planted, sliding no more than half a centimetre a frame more than in the clip.
bool slidesLittle(const Motion &bent, const Motion &clip)
{
    const double cm = 0.01 / lengthUnitOf(clip).meters;
    const double sliding = measureTransition(bent, 0, bent.frameCount() - 1).footSlidingPerFrame;
    const double own = measureTransition(clip, 0, clip.frameCount() - 1).footSlidingPerFrame;
    qInfo("planted feet slide %.3f cm per frame (the clip's own %.3f)", sliding / cm, own / cm);
    return sliding <= own + 0.5 * cm;
}

} // namespace

class TestRoute : public QObject
{
    Q_OBJECT

private slots:
    void aStraightRouteGivesAStraightWalk();
    void aCornerIsWalkedRound();
    void aCaptureFollowsAnSCurve();
    void aRouteDrawnTheOtherWayEndsElsewhere();
    void pinnedFramesStandAtTheirPins();
    void aRouteOfOnePointLeavesTheClip();
    void aWalkGoesOnAlongItsOwnCycle();
    void aClipStandingStillHasNoCycle();
    void aCaptureWalksASquareRoundAndOn();
};

void TestRoute::aStraightRouteGivesAStraightWalk()
{
    const Motion walk = DemoPerformances::perform(u"walk"_qs, u"normal"_qs);
    QVERIFY(walk.frameCount() > 0);
    QVERIFY2(travelled(walk) > 1.5, qPrintable(QString::number(travelled(walk))));
    // Along +X from (1, 2), whichever way the capture went.
    const FloorRoute route{{1, 2}, {21, 2}};
    const Motion bent = RouteBend::bent(walk, route);
    const RouteBend::Deviation d = RouteBend::deviation(bent, route);
    qInfo("straight route: %d frames, deviation rms %.3f m, largest %.3f m (unbent %.3f m)",
          d.frames, d.rms, d.most, RouteBend::deviation(walk, route).rms);
    QVERIFY(d.frames > walk.frameCount() / 2);
    QVERIFY2(d.rms <= 0.15 && d.most <= 0.4, qPrintable(QString::number(d.most)));
    const PlacementReader reader(bent);
    const Placement start = reader.at(bent, 0), end = reader.at(bent, bent.frameCount() - 1);
    const double meters = lengthUnitOf(bent).meters;
    QVERIFY2((Vector2d(start.position.x(), start.position.z()) * meters - route[0]).norm() < 0.15,
             qPrintable(QString::number(start.position.x() * meters)));
    QVERIFY(end.position.x() * meters > 1 + 0.8 * travelled(walk));
    QVERIFY2(degreesApart(start.heading, std::numbers::pi / 2) < 15,
             qPrintable(QString::number(start.heading)));
    QVERIFY(slidesLittle(bent, walk));
}

void TestRoute::aCornerIsWalkedRound()
{
    const Motion walk = DemoPerformances::perform(u"walk"_qs, u"normal"_qs);
    const double length = travelled(walk);
    // A right angle a third of the way: +X, then +Z.
    const FloorRoute route{{0, 0}, {length / 3, 0}, {length / 3, 10}};
    const Motion bent = RouteBend::bent(walk, route);
    const RouteBend::Deviation d = RouteBend::deviation(bent, route);
    qInfo("corner: %d frames, deviation rms %.3f m, largest %.3f m", d.frames, d.rms, d.most);
    QVERIFY2(d.rms <= 0.15 && d.most <= 0.4, qPrintable(QString::number(d.most)));
    const PlacementReader reader(bent);
    QVERIFY(degreesApart(reader.at(bent, 0).heading, std::numbers::pi / 2) < 15);
    const double last = reader.at(bent, bent.frameCount() - 1).heading;
    QVERIFY2(degreesApart(last, 0) < 15, qPrintable(QString::number(last)));
    QVERIFY(slidesLittle(bent, walk));
}

// A captured walk, which sways and wanders as people do, along an S curve 2 m either side.
void TestRoute::aCaptureFollowsAnSCurve()
{
    const QString path = test::dataFile(kBandaiWalk);
    MS_REQUIRE_DATA(path);
    const Result<Motion> walk = MotionFile::loadFirst(path);
    QVERIFY2(walk.ok(), qPrintable(walk.error()));
    FloorRoute route;
    for (int k = 0; k <= 60; ++k)
        route.push_back({0.25 * k, 2 * std::sin(0.25 * k * 2 * std::numbers::pi / 10)});
    const Motion bent = RouteBend::bent(*walk, route);
    const RouteBend::Deviation d = RouteBend::deviation(bent, route);
    qInfo("S curve: %.1f m walked, %d frames, deviation rms %.3f m, largest %.3f m",
          travelled(*walk), d.frames, d.rms, d.most);
    QVERIFY(d.frames > walk->frameCount() / 2);
    QVERIFY2(d.rms <= 0.15 && d.most <= 0.4, qPrintable(QString::number(d.most)));
    QVERIFY(slidesLittle(bent, *walk));
}

void TestRoute::aRouteDrawnTheOtherWayEndsElsewhere()
{
    const Motion walk = DemoPerformances::perform(u"walk"_qs, u"normal"_qs);
    const Motion there = RouteBend::bent(walk, {{0, 0}, {0, 20}});
    const Motion back = RouteBend::bent(walk, {{0, 20}, {0, 0}});
    const PlacementReader a(there), b(back);
    const double meters = lengthUnitOf(walk).meters;
    const double end = a.at(there, there.frameCount() - 1).position.z() * meters;
    const double endBack = b.at(back, back.frameCount() - 1).position.z() * meters;
    QVERIFY2(std::abs(end - (20 - endBack)) < 0.1, qPrintable(u"%1 %2"_qs.arg(end).arg(endBack)));
    QVERIFY(degreesApart(a.at(there, 10).heading, b.at(back, 10).heading) > 165);
}

// One pin slides the walk along the route to it, at its own pace; two stretch it between them.
void TestRoute::pinnedFramesStandAtTheirPins()
{
    const Motion walk = DemoPerformances::perform(u"walk"_qs, u"normal"_qs);
    const FloorRoute route{{0, 0}, {0, 30}};
    const int last = walk.frameCount() - 1;
    const Motion one = RouteBend::bent(walk, route, {{last / 2, 12}});
    QVERIFY2(RouteBend::distanceFromPin(one, last / 2, route, 12) < 0.05,
             qPrintable(QString::number(RouteBend::distanceFromPin(one, last / 2, route, 12))));
    QVERIFY(slidesLittle(one, walk));
    const double own = travelled(walk);
    const Motion two = RouteBend::bent(walk, route, {{0, 1}, {last, 1 + 1.2 * own}});
    QVERIFY(RouteBend::distanceFromPin(two, 0, route, 1) < 0.05);
    QVERIFY(RouteBend::distanceFromPin(two, last, route, 1 + 1.2 * own) < 0.05);
    // A pin farther back along the route than the one before it is left out.
    const Motion back = RouteBend::bent(walk, route, {{0, 5}, {last, 2}});
    QVERIFY(RouteBend::distanceFromPin(back, 0, route, 5) < 0.05);
}

void TestRoute::aRouteOfOnePointLeavesTheClip()
{
    const Motion walk = DemoPerformances::perform(u"walk"_qs, u"normal"_qs);
    const Motion same = RouteBend::bent(walk, {{1, 1}, {1, 1}});
    QCOMPARE(same.frameCount(), walk.frameCount());
    for (int f = 0; f < walk.frameCount(); f += 7)
        QVERIFY(same.rootTranslation(f).isApprox(walk.rootTranslation(f)));
    QCOMPARE(RouteBend::deviation(walk, {{1, 1}}).frames, 0);
}

void TestRoute::aWalkGoesOnAlongItsOwnCycle()
{
    const Motion walk = DemoPerformances::perform(u"walk"_qs, u"normal"_qs);
    const std::optional<WalkCycle::Cycle> cycle = WalkCycle::find(walk);
    QVERIFY(cycle);
    qInfo("cycle: frames %d to %d of %d, %.2f m, cost %.3f", cycle->from, cycle->to,
          walk.frameCount(), cycle->metres, cycle->cost.total());
    const int times = 4;
    const Result<Motion> on = WalkCycle::repeated(walk, *cycle, times);
    QVERIFY2(on.ok(), qPrintable(on.error()));
    QCOMPARE(on->frameCount(), walk.frameCount() + times * (cycle->to - cycle->from));
    // Up to the first jump back, far enough from it to be untouched, the clip as it was.
    const int spread = int(std::lround(WalkCycle::kSpreadSeconds * walk.fps()));
    for (int f = 0; f < cycle->to - spread; ++f)
        for (int j = 0; j < walk.jointCount(); ++j)
            QVERIFY(on->rotation(f, j).isApprox(walk.rotation(f, j), 1e-12));
    // Further by what the cycles travel; no joint faster than in the clip, the feet planted.
    const double further = RouteBend::travelled(*on).back() - RouteBend::travelled(walk).back();
    qInfo("%d cycles more: %.2f m further (%.2f m a cycle); fastest joint %.3f of the clip's",
          times, further, cycle->metres, largestStep(*on) / largestStep(walk));
    QVERIFY(std::abs(further - times * cycle->metres) < 0.15 * times * cycle->metres);
    QVERIFY(largestStep(*on) <= 1.03 * largestStep(walk));
    QVERIFY(slidesLittle(*on, walk));
    QCOMPARE(WalkCycle::timesFor(*cycle, 3.5 * cycle->metres), 4);
    QCOMPARE(WalkCycle::timesFor(*cycle, 0), 0);

    // So a route four times the clip's travel is walked to its end.
    const double length = 4 * RouteBend::travelled(walk).back();
    const FloorRoute route{{0, 0}, {length, 0}};
    const int more = WalkCycle::timesFor(*cycle, length - RouteBend::travelled(walk).back());
    const Motion bent = RouteBend::bent(*WalkCycle::repeated(walk, *cycle, more), route);
    const RouteBend::Deviation d = RouteBend::deviation(bent, route);
    const RouteBend::Deviation once = RouteBend::deviation(RouteBend::bent(walk, route), route);
    qInfo("a %.1f m route: %.1f m of it walked (%.1f m as captured), rms %.3f m", length, d.reached,
          once.reached, d.rms);
    QVERIFY(d.reached >= 0.97 * length && once.reached < 0.5 * length);
    QVERIFY(d.rms <= 0.15 && d.most <= 0.4);
}

void TestRoute::aClipStandingStillHasNoCycle()
{
    const Motion walk = DemoPerformances::perform(u"walk"_qs, u"normal"_qs);
    Motion still(walk.skeleton(), walk.fps(), 0);
    for (int f = 0; f < 90; ++f)
        still.appendFrame(walk, 10);
    QVERIFY(!WalkCycle::find(still));
    // Nor is a cycle that is not the clip's taken.
    QVERIFY(!WalkCycle::repeated(walk, {40, 20, {}, 1}, 2));
    QVERIFY(!WalkCycle::repeated(walk, {10, walk.frameCount(), {}, 1}, 2));
}

void TestRoute::aCaptureWalksASquareRoundAndOn()
{
    const QString path = test::dataFile(kBandaiWalk);
    MS_REQUIRE_DATA(path);
    const Result<Motion> walk = MotionFile::loadFirst(path);
    QVERIFY2(walk.ok(), qPrintable(walk.error()));
    // Round a 4 m square and on along its first side again: the route passes its start twice.
    const FloorRoute route{{0, 0}, {4, 0}, {4, 4}, {0, 4}, {0, 0}, {4, 0}};
    const std::optional<WalkCycle::Cycle> cycle = WalkCycle::find(*walk);
    QVERIFY(cycle);
    const int more = WalkCycle::timesFor(*cycle, RouteBend::lengthOf(route) -
                                                     RouteBend::travelled(*walk).back());
    const Result<Motion> on = WalkCycle::repeated(*walk, *cycle, more);
    QVERIFY2(on.ok(), qPrintable(on.error()));
    const Motion bent = RouteBend::bent(*on, route);
    const RouteBend::Deviation d = RouteBend::deviation(bent, route);
    qInfo("square: %d cycles more, %.1f of %.0f m walked, rms %.3f m, largest %.3f m", more,
          d.reached, RouteBend::lengthOf(route), d.rms, d.most);
    QVERIFY(d.reached >= 19);
    QVERIFY(d.rms <= 0.15 && d.most <= 0.4);
    QVERIFY(slidesLittle(bent, *walk));
}

QTEST_GUILESS_MAIN(TestRoute)
#include "test_route.moc"
