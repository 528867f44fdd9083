// Each pose feature measures what its name says, on constructed poses; features do not
// change with the performer's heading, place or size.

#include "TestData.h"
#include "analysis/BodyFrame.h"
#include "analysis/MotionAnalysis.h"
#include "analysis/PoseFeatures.h"
#include "humanoid/HumanoidMap.h"
#include "io/MotionFile.h"
#include "motion/ForwardKinematics.h"

#include <QRandomGenerator>
#include <QTest>

#include <numbers>

using namespace ms;
using S = StickJoint;
using F = Feature;

namespace {

// A person 1.7 units tall standing at the origin facing +z, arms hanging, in world space.
StickPose standing()
{
    StickPose p;
    auto set = [&](S j, double x, double y, double z) { p[toIndex(j)] = Eigen::Vector3d(x, y, z); };
    set(S::Pelvis, 0, 0.95, 0);
    set(S::Neck, 0, 1.45, 0);
    set(S::Head, 0, 1.62, 0);
    set(S::LeftShoulder, 0.18, 1.42, 0);
    set(S::RightShoulder, -0.18, 1.42, 0);
    set(S::LeftElbow, 0.2, 1.14, 0);
    set(S::RightElbow, -0.2, 1.14, 0);
    set(S::LeftWrist, 0.21, 0.88, 0);
    set(S::RightWrist, -0.21, 0.88, 0);
    set(S::LeftHip, 0.1, 0.92, 0);
    set(S::RightHip, -0.1, 0.92, 0);
    set(S::LeftKnee, 0.1, 0.5, 0.01);
    set(S::RightKnee, -0.1, 0.5, 0.01);
    set(S::LeftAnkle, 0.1, 0.08, 0);
    set(S::RightAnkle, -0.1, 0.08, 0);
    return p;
}

FeatureVector featuresOf(const StickPose &world)
{
    return poseFeatures(toBodyFrame(world, bodyHeight(standing())));
}

float value(const FeatureVector &f, F feature)
{
    return f[static_cast<int>(feature)];
}

} // namespace

class TestFeatures : public QObject
{
    Q_OBJECT
private slots:
    void handsAboveHead();
    void crossedArms();
    void bow();
    void highKick();
    void deepSquat();
    void reachForwardAndBack();
    void bentElbow();
    void namesAreDistinct();
    void invariantToHeadingPlaceAndSize();
    void databasePosesAreInvariant();
    void normalizerUsesRobustRange();
};

void TestFeatures::handsAboveHead()
{
    StickPose p = standing();
    p[toIndex(S::LeftElbow)] = {0.2, 1.75, 0};
    p[toIndex(S::LeftWrist)] = {0.2, 2.0, 0};
    p[toIndex(S::RightElbow)] = {-0.2, 1.75, 0};
    p[toIndex(S::RightWrist)] = {-0.2, 2.0, 0};
    const FeatureVector up = featuresOf(p), down = featuresOf(standing());
    QVERIFY(value(up, F::LeftHandHeight) > 0.25 && value(down, F::LeftHandHeight) < -0.25);
    QVERIFY(value(up, F::RightHandHeight) > 0.25 && value(down, F::RightHandHeight) < -0.25);
    QVERIFY(value(up, F::LeftHandToPelvis) > 2 * value(down, F::LeftHandToPelvis));
    QVERIFY(value(up, F::LeftHandToHead) < value(down, F::LeftHandToHead));
    QCOMPARE(value(up, F::TrunkInclination), value(down, F::TrunkInclination));
}

void TestFeatures::crossedArms()
{
    StickPose p = standing();
    p[toIndex(S::LeftWrist)] = {-0.15, 1.2, 0.25};
    p[toIndex(S::RightWrist)] = {0.15, 1.25, 0.22};
    const FeatureVector crossed = featuresOf(p), open = featuresOf(standing());
    QVERIFY(value(crossed, F::HandOrder) < 0);
    QVERIFY(value(open, F::HandOrder) > 0);
    QVERIFY(value(crossed, F::LeftHandForward) > 0.1);
    // Crossed legs likewise.
    StickPose legs = standing();
    std::swap(legs[toIndex(S::LeftAnkle)], legs[toIndex(S::RightAnkle)]);
    QVERIFY(value(featuresOf(legs), F::FootOrder) < 0);
    QVERIFY(value(open, F::FootOrder) > 0);
}

void TestFeatures::bow()
{
    StickPose p = standing();
    // The trunk tips forward 60° about the hips.
    const Eigen::AngleAxisd tip(std::numbers::pi / 3, Eigen::Vector3d::UnitX());
    const Eigen::Vector3d pelvis = p[toIndex(S::Pelvis)];
    for (S j : {S::Neck, S::Head, S::LeftShoulder, S::RightShoulder})
        p[toIndex(j)] = pelvis + tip * (p[toIndex(j)] - pelvis);
    // The arms hang straight down from the tipped shoulders.
    for (S side : {S::LeftShoulder, S::RightShoulder}) {
        const Eigen::Vector3d shoulder = p[toIndex(side)];
        const bool left = side == S::LeftShoulder;
        p[toIndex(left ? S::LeftElbow : S::RightElbow)] = shoulder + Eigen::Vector3d(0, -0.28, 0);
        p[toIndex(left ? S::LeftWrist : S::RightWrist)] = shoulder + Eigen::Vector3d(0, -0.55, 0);
    }
    const FeatureVector bowed = featuresOf(p);
    QVERIFY(std::abs(value(bowed, F::TrunkInclination) - std::numbers::pi / 3) < 1e-5);
    QVERIFY(value(featuresOf(standing()), F::TrunkInclination) < 1e-5);
    QVERIFY(value(bowed, F::LeftHandForward) > 0.2); // the hanging arms come forward
}

void TestFeatures::highKick()
{
    StickPose p = standing();
    p[toIndex(S::RightKnee)] = {-0.1, 1.0, 0.42};
    p[toIndex(S::RightAnkle)] = {-0.1, 1.3, 0.8};
    const FeatureVector kick = featuresOf(p), rest = featuresOf(standing());
    QVERIFY(value(kick, F::RightFootHeight) > 0.1);
    QVERIFY(value(rest, F::RightFootHeight) < -0.4);
    QVERIFY(value(kick, F::RightFootForward) > 0.4);
    QVERIFY(std::abs(value(kick, F::LeftFootForward)) < 0.01);
    QVERIFY(value(kick, F::FootDistance) > 3 * value(rest, F::FootDistance));
    QCOMPARE(value(kick, F::LeftFootHeight), value(rest, F::LeftFootHeight));
}

void TestFeatures::deepSquat()
{
    StickPose p = standing();
    const double drop = 0.45;
    for (S j : {S::Pelvis, S::Neck, S::Head, S::LeftShoulder, S::RightShoulder, S::LeftElbow,
                S::RightElbow, S::LeftWrist, S::RightWrist, S::LeftHip, S::RightHip})
        p[toIndex(j)].y() -= drop;
    p[toIndex(S::LeftKnee)] = {0.12, 0.5, 0.4};
    p[toIndex(S::RightKnee)] = {-0.12, 0.5, 0.4};
    const FeatureVector squat = featuresOf(p), rest = featuresOf(standing());
    QVERIFY(value(squat, F::LeftKneeAngle) > 1.5);
    // Hips sit at the pelvis (as in a sketch), so even straight legs bend a little there.
    QVERIFY(value(rest, F::LeftKneeAngle) < 0.3);
    QVERIFY(value(squat, F::RightKneeAngle) > 1.5);
    QVERIFY(value(squat, F::LeftFootHeight) > value(rest, F::LeftFootHeight) + 0.2);
}

void TestFeatures::reachForwardAndBack()
{
    StickPose p = standing();
    p[toIndex(S::LeftElbow)] = {0.18, 1.42, 0.3};
    p[toIndex(S::LeftWrist)] = {0.18, 1.42, 0.58};
    p[toIndex(S::RightWrist)] = {-0.21, 0.95, -0.3};
    const FeatureVector f = featuresOf(p);
    QVERIFY(value(f, F::LeftHandForward) > 0.3);
    QVERIFY(value(f, F::RightHandForward) < -0.15);
    QVERIFY(std::abs(value(f, F::LeftHandHeight)) < 0.05);
    const FeatureVector rest = featuresOf(standing());
    QVERIFY(value(f, F::HandDistance) > value(rest, F::HandDistance));
}

void TestFeatures::bentElbow()
{
    StickPose p = standing();
    // Forearm up at a right angle to the upper arm (measured from the neck, as a sketch would).
    const Eigen::Vector3d neck = p[toIndex(S::Neck)];
    const Eigen::Vector3d elbow = neck + Eigen::Vector3d(0.3, 0, 0);
    p[toIndex(S::LeftElbow)] = elbow;
    p[toIndex(S::LeftWrist)] = elbow + Eigen::Vector3d(0, 0.25, 0);
    QVERIFY(std::abs(value(featuresOf(p), F::LeftElbowAngle) - std::numbers::pi / 2) < 1e-5);
    p[toIndex(S::LeftWrist)] = elbow + Eigen::Vector3d(0.25, 0, 0);
    QVERIFY(value(featuresOf(p), F::LeftElbowAngle) < 1e-3);
}

void TestFeatures::namesAreDistinct()
{
    QStringList names;
    for (int k = 0; k < kFeatureCount; ++k)
        names << featureName(Feature(k));
    names.removeDuplicates();
    QCOMPARE(names.size(), kFeatureCount);
}

void TestFeatures::invariantToHeadingPlaceAndSize()
{
    StickPose p = standing();
    p[toIndex(S::LeftWrist)] = {0.3, 1.5, 0.3};
    p[toIndex(S::RightKnee)] = {-0.1, 0.8, 0.3};
    const FeatureVector reference = poseFeatures(toBodyFrame(p, bodyHeight(p)));
    QRandomGenerator rng(7);
    for (int i = 0; i < 50; ++i) {
        const Eigen::AngleAxisd yaw(rng.bounded(2 * std::numbers::pi), Eigen::Vector3d::UnitY());
        const double scale = 0.01 + rng.bounded(100.0);
        const Eigen::Vector3d shift(rng.bounded(1000.0) - 500, rng.bounded(10.0),
                                    rng.bounded(1000.0) - 500);
        StickPose moved;
        for (int j = 0; j < kStickJointCount; ++j)
            moved[j] = scale * (yaw * p[j]) + shift;
        const FeatureVector f = poseFeatures(toBodyFrame(moved, bodyHeight(moved)));
        for (int k = 0; k < kFeatureCount; ++k)
            QVERIFY2(std::abs(f[k] - reference[k]) < 1e-4, qPrintable(featureName(Feature(k))));
    }
}

void TestFeatures::databasePosesAreInvariant()
{
    // A real clip: its features stay the same when the whole motion is turned, moved and scaled.
    const QString path =
        test::dataFile(u"bandai-namco/dataset/Bandai-Namco-Research-Motiondataset-1/data/"
                       "dataset-1_punch_normal_001.bvh"_qs);
    MS_REQUIRE_DATA(path);
    Result<Motion> m = MotionFile::loadFirst(path);
    QVERIFY(m.ok());
    const Result<MotionSummary> reference = analyzeMotion(*m);
    QVERIFY2(reference.ok(), qPrintable(reference.error()));
    Motion moved = *m;
    const Eigen::Quaterniond yaw(Eigen::AngleAxisd(2.1, Eigen::Vector3d::UnitY()));
    const double scale = 2.54;
    for (int j = 0; j < moved.jointCount(); ++j)
        moved.skeleton().joint(j).offset *= scale;
    for (int f = 0; f < moved.frameCount(); ++f) {
        for (int j = 0; j < moved.jointCount(); ++j)
            moved.translation(f, j) *= scale;
        moved.translation(f, 0) = yaw * moved.translation(f, 0) + Eigen::Vector3d(300, 0, -120);
        moved.rotation(f, 0) = yaw * moved.rotation(f, 0);
    }
    const Result<MotionSummary> turned = analyzeMotion(moved);
    QVERIFY(turned.ok());
    QCOMPARE(turned->keyframes, reference->keyframes);
    for (size_t i = 0; i < reference->features.size(); ++i)
        for (int k = 0; k < kFeatureCount; ++k)
            QVERIFY2(std::abs(turned->features[i][k] - reference->features[i][k]) < 1e-4,
                     qPrintable(featureName(Feature(k))));
}

void TestFeatures::normalizerUsesRobustRange()
{
    std::vector<FeatureVector> samples(1000);
    for (int i = 0; i < 1000; ++i)
        samples[i].fill(float(i) / 999.0f);
    samples[0][3] = -1e6f; // one wild value does not stretch the range
    const FeatureNormalizer n = FeatureNormalizer::fromSamples(samples);
    QVERIFY(std::abs(n.low(3) - 0.05f) < 0.01f);
    QVERIFY(std::abs(n.high(3) - 0.95f) < 0.01f);
    const FeatureVector mid = n.apply(samples[500]);
    QVERIFY(std::abs(mid[0] - 0.5f) < 0.02f);
    FeatureNormalizer back;
    QVERIFY(FeatureNormalizer::fromJson(n.toJson(), back));
    QCOMPARE(back.low(3), n.low(3));
    QVERIFY(!FeatureNormalizer::fromJson(QJsonObject(), back));
}

QTEST_GUILESS_MAIN(TestFeatures)
#include "test_features.moc"
