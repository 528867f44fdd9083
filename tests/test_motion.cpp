// The motion model: Euler conversions, forward kinematics, resampling.

#include "TestData.h"
#include "motion/EulerAngles.h"
#include "motion/ForwardKinematics.h"
#include "motion/Resample.h"

#include <QRandomGenerator>
#include <QTest>

#include <numbers>

using namespace ms;

class TestMotion : public QObject
{
    Q_OBJECT
private slots:
    void eulerRoundTripsEveryOrder_data();
    void eulerRoundTripsEveryOrder();
    void eulerStaysContinuous();
    void eulerOrderParsing();
    void forwardKinematicsOfAChain();
    void skeletonRejectsChildBeforeParent();
    void resampleKeepsDurationAndInterpolates();
    void resampleToSameRateIsIdentity();
    void animatedTranslationIsDetected();
};

void TestMotion::eulerRoundTripsEveryOrder_data()
{
    QTest::addColumn<QString>("order");
    for (const char *o : {"XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX"})
        QTest::newRow(o) << QString::fromLatin1(o);
}

void TestMotion::eulerRoundTripsEveryOrder()
{
    QFETCH(QString, order);
    EulerOrder eo;
    QVERIFY(EulerOrder::parse(order, eo));
    QCOMPARE(eo.toString(), order);
    QRandomGenerator rng(42);
    for (int i = 0; i < 500; ++i) {
        const Eigen::Vector3d angles(rng.bounded(360.0) - 180, rng.bounded(178.0) - 89,
                                     rng.bounded(360.0) - 180);
        const Eigen::Quaterniond q = quaternionFromEulerDegrees(eo, angles);
        const Eigen::Vector3d back = eulerDegreesFromQuaternion(eo, q);
        QVERIFY2(quaternionFromEulerDegrees(eo, back).angularDistance(q) < 1e-9, qPrintable(order));
    }
    // The BVH convention: the first listed axis is the outermost rotation.
    const Eigen::Quaterniond q = quaternionFromEulerDegrees(eo, {90, 0, 0});
    const Eigen::Vector3d axis = Eigen::Vector3d::Unit(eo.axes[0]);
    QVERIFY(q.angularDistance(Eigen::Quaterniond(Eigen::AngleAxisd(std::numbers::pi / 2, axis))) <
            1e-12);
}

void TestMotion::eulerStaysContinuous()
{
    // A spin past 180° about the first axis must come out as one smooth curve (no flip to -180),
    // as an animator expects in a graph editor.
    EulerOrder zxy;
    Eigen::Vector3d previous = Eigen::Vector3d::Zero();
    for (int f = 0; f <= 720; f += 5) {
        const Eigen::Vector3d truth(f, 20, 10);
        const Eigen::Vector3d angles = eulerDegreesFromQuaternion(
            zxy, quaternionFromEulerDegrees(zxy, truth), f ? &previous : nullptr);
        if (f)
            QVERIFY2((angles - previous).cwiseAbs().maxCoeff() < 10,
                     qPrintable(QString::number(f)));
        QVERIFY((angles - truth).norm() < 1e-6);
        previous = angles;
    }
}

void TestMotion::eulerOrderParsing()
{
    EulerOrder eo;
    QVERIFY(EulerOrder::parse(u"zyx"_qs, eo));
    QCOMPARE(eo.toString(), u"ZYX"_qs);
    QVERIFY(!EulerOrder::parse(u"XXY"_qs, eo));
    QVERIFY(!EulerOrder::parse(u"XY"_qs, eo));
    QVERIFY(!EulerOrder::parse(u"ABC"_qs, eo));
}

void TestMotion::forwardKinematicsOfAChain()
{
    Skeleton s;
    s.addJoint({u"root"_qs, -1, {0, 0, 0}});
    s.addJoint({u"a"_qs, 0, {0, 10, 0}});
    s.addJoint({u"b"_qs, 1, {0, 10, 0}});
    Motion m(s, 30, 1);
    m.rotation(0, 0) = Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitZ());
    m.rotation(0, 1) = Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitZ());
    m.translation(0, 0) = {5, 0, 0};
    const std::vector<Eigen::Vector3d> p = worldPositions(m, 0);
    QVERIFY((p[0] - Eigen::Vector3d(5, 0, 0)).norm() < 1e-12);
    QVERIFY((p[1] - Eigen::Vector3d(-5, 0, 0)).norm() < 1e-12);   // root turned 90° about z
    QVERIFY((p[2] - Eigen::Vector3d(-5, -10, 0)).norm() < 1e-12); // and a turned another 90°
    QCOMPARE(s.depth(2), 2);
    QCOMPARE(s.children(0), std::vector<int>{1});
    QCOMPARE(s.indexOf(u"b"_qs), 2);
}

void TestMotion::skeletonRejectsChildBeforeParent()
{
    Skeleton s;
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, s.addJoint({u"x"_qs, 3, {0, 0, 0}}));
    QCOMPARE(s.jointCount(), 0);
}

void TestMotion::resampleKeepsDurationAndInterpolates()
{
    const Motion walk = test::syntheticWalk(61, 30);
    const Motion fast = resampled(walk, 120);
    QCOMPARE(fast.frameCount(), 241);
    QCOMPARE(fast.fps(), 120.0);
    QVERIFY(std::abs(fast.duration() - walk.duration()) < 1e-9);
    // Every 4th frame is an original frame.
    for (int f = 0; f < walk.frameCount(); ++f)
        for (int j = 0; j < walk.jointCount(); ++j) {
            QVERIFY(fast.rotation(4 * f, j).angularDistance(walk.rotation(f, j)) < 1e-9);
            QVERIFY((fast.translation(4 * f, j) - walk.translation(f, j)).norm() < 1e-9);
        }
    // In between, the root moves half way.
    const Eigen::Vector3d mid = 0.5 * (walk.rootTranslation(10) + walk.rootTranslation(11));
    QVERIFY((fast.rootTranslation(42) - mid).norm() < 1e-9);
    const Motion slow = resampled(walk, 24);
    QCOMPARE(slow.frameCount(), 49);
}

void TestMotion::resampleToSameRateIsIdentity()
{
    const Motion walk = test::syntheticWalk(20, 30);
    const Motion same = resampled(walk, 30);
    QCOMPARE(test::maxJointError(walk, same), 0.0);
}

void TestMotion::animatedTranslationIsDetected()
{
    const Motion walk = test::syntheticWalk(10, 30);
    QVERIFY(walk.hasAnimatedTranslation(0));
    QVERIFY(!walk.hasAnimatedTranslation(1));
}

QTEST_GUILESS_MAIN(TestMotion)
#include "test_motion.moc"
