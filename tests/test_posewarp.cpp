// Pose warping (issue 22): a clip bent towards drawn keyframe poses, the view the drawings are
// seen from, and how the bend is spread over the frames about the keys; on Bandai Namco clips.

#include "TestData.h"
#include "TestPoses.h"
#include "analysis/BodyFrame.h"
#include "compose/DrawingFit.h"
#include "compose/DrawnPose.h"
#include "compose/FootContact.h"
#include "compose/FootHold.h"
#include "compose/LegIk.h"
#include "compose/PoseWarp.h"
#include "humanoid/HumanoidMap.h"
#include "motion/ForwardKinematics.h"

#include <QTest>

#include <cmath>
#include <numbers>

using namespace ms;
using S = StickJoint;

namespace {

const QString kWalk =
    u"bandai-namco/dataset/Bandai-Namco-Research-Motiondataset-1/data/dataset-1_walk_normal_001.bvh"_qs;

StickPose stickAt(const Motion &m, const HumanoidMap &map, int frame)
{
    return map.stickPose(worldPositions(m, frame));
}

// A pose drawn exactly from a camera, every drawn joint read, left and right known.
DrawnPose drawingOf(const StickPose &world, double yaw, double pitch)
{
    return test::drawnExactly(world, yaw, pitch, true);
}

double fitError(const Motion &m, const HumanoidMap &map, int frame, const DrawnPose &drawing)
{
    return DrawingFit::best({stickAt(m, map, frame)}, {drawing}).keys[0].error;
}

} // namespace

class TestPoseWarp : public QObject
{
    Q_OBJECT

private slots:
    void drawnPoseKeepsItsNumbers();
    void keyWeightsPassThroughTheKeysAndFade();
    void fitFindsTheViewADrawingWasMadeFrom();
    void warpReachesTheDrawnPose();
    void straightDrawnLimbShowsStraight();
    void followZeroIsTheClip();
    void followHalfGoesHalfWay();
    void warpKeepsPlantedFeetStill();
    void heldFeetDoNotSnap();
    void holdLeavesTheKeysAsBent();
};

void TestPoseWarp::drawnPoseKeepsItsNumbers()
{
    DrawnPose pose;
    for (int k = 0; k < kStickJointCount; ++k) {
        pose.joints[size_t(k)] = {0.1 * k, -0.05 * k};
        pose.weights[size_t(k)] = k % 3;
    }
    pose.legSidesKnown = true;
    QList<double> numbers{7.0};
    pose.appendTo(numbers);
    QCOMPARE(numbers.size(), 1 + DrawnPose::kNumbers);
    const std::optional<DrawnPose> back = DrawnPose::read(numbers, 1);
    QVERIFY(back);
    for (int k = 0; k < kStickJointCount; ++k) {
        QCOMPARE(back->joints[size_t(k)], pose.joints[size_t(k)]);
        QCOMPARE(back->weights[size_t(k)], pose.weights[size_t(k)]);
    }
    QVERIFY(!back->armSidesKnown && back->legSidesKnown);
    // Too few numbers, a weight out of range, a coordinate that is no number: no drawing.
    QVERIFY(!DrawnPose::read(numbers, 2));
    QList<double> bad = numbers;
    bad[1 + 2] = 5;
    QVERIFY(!DrawnPose::read(bad, 1));
    bad = numbers;
    bad[1] = std::nan("");
    QVERIFY(!DrawnPose::read(bad, 1));

    // Swapping sides trades the limbs of a pair and leaves the trunk.
    const DrawnPose swapped = pose.withSidesSwapped(true, false);
    QCOMPARE(swapped.at(S::LeftElbow), pose.at(S::RightElbow));
    QCOMPARE(swapped.at(S::LeftKnee), pose.at(S::LeftKnee));
    QCOMPARE(swapped.at(S::Neck), pose.at(S::Neck));
}

void TestPoseWarp::keyWeightsPassThroughTheKeysAndFade()
{
    const std::vector<int> keys{20, 30, 100};
    const std::vector<double> reaches(3, 15.0);
    auto w = [&](double f) { return PoseWarp::keyWeights(keys, reaches, f); };
    for (size_t k = 0; k < keys.size(); ++k)
        for (size_t other = 0; other < keys.size(); ++other)
            QCOMPARE(w(keys[other])[k], k == other ? 1.0 : 0.0);
    // Nothing before the reach of the first key, after the last's, nor between keys that are
    // more than two reaches apart.
    for (const double f : {0.0, 5.0, 50.0, 60.0, 85.0, 115.0, 200.0})
        for (const double v : w(f))
            QCOMPARE(v, 0.0);
    QVERIFY(w(65)[1] == 0 && w(44)[1] > 0 && w(86)[2] > 0);
    // Smooth: no step from one frame's tenth to the next bigger than a straight fade's.
    for (double f = 0; f < 120; f += 0.1)
        for (size_t k = 0; k < keys.size(); ++k)
            QVERIFY2(std::abs(w(f + 0.1)[k] - w(f)[k]) < 0.1 * 2.5 / 10,
                     qPrintable(u"key %1 at %2"_qs.arg(k).arg(f)));
}

void TestPoseWarp::fitFindsTheViewADrawingWasMadeFrom()
{
    LOAD(walk, kWalk);
    const HumanoidMap map = *HumanoidMap::detect(walk);
    const StickPose pose = stickAt(walk, map, 100);
    // A side view of the walk as it is: the fit should see the drawing exactly.
    for (const double yaw : {0.3, 1.6, 3.5}) {
        const DrawnPose drawing = drawingOf(pose, yaw, 0.2);
        const DrawingFit fit = DrawingFit::best({pose}, {drawing});
        QVERIFY2(fit.keys[0].error < 1e-3, qPrintable(QString::number(fit.keys[0].error)));
        // The same drawing with its sides unknown is read the right way round.
        DrawnPose unsure = drawing.withSidesSwapped(true, true);
        unsure.armSidesKnown = unsure.legSidesKnown = false;
        const DrawingFit again = DrawingFit::best({pose}, {unsure});
        QVERIFY(again.keys[0].error < 1e-3);
        QCOMPARE(again.keys[0].drawing.at(S::LeftWrist), drawing.at(S::LeftWrist));
    }
}

void TestPoseWarp::warpReachesTheDrawnPose()
{
    LOAD(walk, kWalk);
    const HumanoidMap map = *HumanoidMap::detect(walk);
    // The pose half a stride later, drawn from the side, is the target of frame 100; the same
    // skeleton, so every drawn joint is in reach.
    const int key = 100;
    const StickPose target = stickAt(walk, map, 118);
    const double heading = bodyHeading(stickAt(walk, map, key));
    const DrawnPose drawing = drawingOf(target, std::numbers::pi / 2 - heading + 0.4, 0.1);
    const double before = fitError(walk, map, key, drawing);
    QVERIFY2(before > 0.03, qPrintable(QString::number(before)));

    Result<PoseWarp::Warped> warped = PoseWarp::warped(walk, map, {key}, {drawing}, 1.0);
    QVERIFY2(warped.ok(), qPrintable(warped.error()));
    const double after = fitError(warped->motion, map, key, drawing);
    QVERIFY2(after < 0.01, qPrintable(u"from %1 to %2"_qs.arg(before).arg(after)));
    qInfo("fit error from %.4f to %.4f, largest turn %.1f deg", before, after,
          warped->largestChange);
    QVERIFY(warped->largestChange > 5);

    // Bone lengths are the skeleton's; far from the key the frames are the clip's, and just
    // beyond the reach they are within what holding a planted foot still takes.
    QCOMPARE(warped->motion.skeleton().signature(), walk.skeleton().signature());
    const int reach = int(std::ceil(PoseWarp::kReachSeconds * walk.fps()));
    const double height = test::motionBodyHeight(walk);
    auto gapAt = [&](int f) {
        const auto a = worldPositions(walk, f), b = worldPositions(warped->motion, f);
        double gap = 0;
        for (size_t j = 0; j < a.size(); ++j)
            gap = std::max(gap, (a[j] - b[j]).norm() / height);
        return gap;
    };
    QCOMPARE(gapAt(0), 0.0);
    QVERIFY2(gapAt(key - reach - 1) < 0.01, qPrintable(QString::number(gapAt(key - reach - 1))));
    QVERIFY2(gapAt(key + reach + 1) < 0.01, qPrintable(QString::number(gapAt(key + reach + 1))));
    // A third of the reach away, the pose is nearer the clip's than the key is.
    QVERIFY2(gapAt(key - reach * 2 / 3) < gapAt(key),
             qPrintable(u"%1 against %2"_qs.arg(gapAt(key - reach * 2 / 3)).arg(gapAt(key))));
}

// A leg drawn as one straight stroke has no corner for its knee; the recogniser guesses the
// knee along the stroke and weighs it nothing. The leg must still show straight from the view
// it was drawn from, its bend turned into the depth the drawing cannot show, as far as a hip
// turns a leg: seen from half way between the front and the side, it can; from the side,
// where the knee would have to point sideways, it turns no further than kMostSwivel.
void TestPoseWarp::straightDrawnLimbShowsStraight()
{
    LOAD(walk, kWalk);
    const HumanoidMap map = *HumanoidMap::detect(walk);
    const int hip = map.joint(S::LeftHip), knee = map.joint(S::LeftKnee),
              ankle = map.joint(S::LeftAnkle);
    const double height = test::motionBodyHeight(walk);
    // How far the knee shows off the line from hip to ankle, seen from `view`, in heights.
    auto offLine = [&](const Motion &m, int f, const DrawingFit &view) {
        const std::vector<Eigen::Vector3d> p = worldPositions(m, f);
        const Eigen::Vector2d a = view.project(p[size_t(hip)]), b = view.project(p[size_t(ankle)]);
        const Eigen::Vector2d k = view.project(p[size_t(knee)]);
        const Eigen::Vector2d along = (b - a).normalized();
        return std::abs((k - a).x() * along.y() - (k - a).y() * along.x()) / height;
    };
    // The frame whose left knee bends most.
    const std::array<LegJoints, 2> legs = legsOf(map);
    const Eigen::Vector3d bend = kneeBendsOf(walk, legs)[0];
    int key = 60;
    for (int f = 60; f < 160; ++f)
        if (hingeAngle(walk, f, legs[0], bend) > hingeAngle(walk, key, legs[0], bend))
            key = f;
    const double side = std::numbers::pi / 2 - bodyHeading(stickAt(walk, map, key));
    for (const double yaw : {side - std::numbers::pi / 4, side}) {
        DrawnPose drawing = drawingOf(stickAt(walk, map, key), yaw, 0);
        const double before =
            offLine(walk, key, DrawingFit::best({stickAt(walk, map, key)}, {drawing}));
        QVERIFY2(before > 0.05, qPrintable(QString::number(before)));
        // Drawn straight from the pelvis to where the ankle is: the knee guessed half way.
        drawing.joints[size_t(toIndex(S::LeftKnee))] =
            0.5 * (drawing.at(S::Pelvis) + drawing.at(S::LeftAnkle));
        drawing.weights[size_t(toIndex(S::LeftKnee))] = DrawnPose::kGuessed;

        Result<PoseWarp::Warped> warped = PoseWarp::warped(walk, map, {key}, {drawing}, 1.0);
        QVERIFY2(warped.ok(), qPrintable(warped.error()));
        const double after = offLine(warped->motion, key, warped->fit);
        qInfo("frame %d, %.0f deg from the side: the knee %.4f heights off the line as "
              "captured, %.4f as warped",
              key, (side - yaw) * 180 / std::numbers::pi, before, after);
        if (yaw != side)
            QVERIFY2(after < 0.01, qPrintable(QString::number(after)));
        else // the knee turned by no more than kMostSwivel out of the picture
            QVERIFY2(after > 0.9 * std::cos(PoseWarp::kMostSwivel) * before && after < before,
                     qPrintable(u"%1 against %2"_qs.arg(after).arg(before)));
        // It bends as much as it did: only the way it bends turned.
        const double was = hingeAngle(walk, key, legs[0], bend);
        const double now = hingeAngle(warped->motion, key, legs[0], bend);
        QVERIFY2(std::abs(now - was) < 2 * std::numbers::pi / 180,
                 qPrintable(u"%1 against %2 rad"_qs.arg(now).arg(was)));
    }
}

void TestPoseWarp::followZeroIsTheClip()
{
    LOAD(walk, kWalk);
    const HumanoidMap map = *HumanoidMap::detect(walk);
    const DrawnPose drawing = drawingOf(stickAt(walk, map, 130), 1.2, 0.1);
    Result<PoseWarp::Warped> warped = PoseWarp::warped(walk, map, {100}, {drawing}, 0.0);
    QVERIFY(warped.ok());
    for (int f = 0; f < walk.frameCount(); ++f)
        for (int j = 0; j < walk.jointCount(); ++j) {
            QVERIFY(warped->motion.rotation(f, j).coeffs() == walk.rotation(f, j).coeffs());
            QVERIFY(warped->motion.translation(f, j) == walk.translation(f, j));
        }
    QCOMPARE(warped->largestChange, 0.0);
    // Keys that are not frames of the clip, in order, are refused.
    QVERIFY(!PoseWarp::warped(walk, map, {walk.frameCount()}, {drawing}, 1.0).ok());
    QVERIFY(!PoseWarp::warped(walk, map, {50, 40}, {drawing, drawing}, 1.0).ok());
    QVERIFY(!PoseWarp::warped(walk, map, {50}, {}, 1.0).ok());

    // A key with nothing drawn (a keyframe not read) is not followed, and changes nothing.
    Result<PoseWarp::Warped> one =
        PoseWarp::warped(walk, map, {40, 100}, {DrawnPose(), drawing}, 1.0);
    QVERIFY(one.ok());
    for (int f = 0; f < walk.frameCount(); ++f)
        for (int j = 0; j < walk.jointCount(); ++j)
            QVERIFY(one->motion.rotation(f, j).coeffs().allFinite());
    for (int f = 0; f < 60; ++f)
        for (int j = 0; j < walk.jointCount(); ++j)
            QVERIFY(one->motion.rotation(f, j).coeffs() == walk.rotation(f, j).coeffs());
}

void TestPoseWarp::followHalfGoesHalfWay()
{
    LOAD(walk, kWalk);
    const HumanoidMap map = *HumanoidMap::detect(walk);
    const DrawnPose drawing = drawingOf(stickAt(walk, map, 118), 1.3, 0.1);
    const double before = fitError(walk, map, 100, drawing);
    const double full = PoseWarp::warped(walk, map, {100}, {drawing}, 1.0)->largestChange;
    Result<PoseWarp::Warped> half = PoseWarp::warped(walk, map, {100}, {drawing}, 0.5);
    QVERIFY(half.ok());
    QVERIFY(std::abs(half->largestChange - full / 2) < 1e-6 * full);
    const double between = fitError(half->motion, map, 100, drawing);
    QVERIFY2(between < before && between > 0.01,
             qPrintable(u"%1 of %2"_qs.arg(between).arg(before)));
}

void TestPoseWarp::warpKeepsPlantedFeetStill()
{
    LOAD(walk, kWalk);
    const HumanoidMap map = *HumanoidMap::detect(walk);
    // Three keys over a stride, each drawn with the pose of nine frames on: the drawn stances
    // are not the clip's, so the hold glides a planted foot from one key's stance to the next
    // (the bend alone slides 0.90 cm a frame against the clip's 0.32).
    std::vector<int> keys{80, 95, 110};
    std::vector<DrawnPose> drawings;
    for (const int k : keys)
        drawings.push_back(drawingOf(stickAt(walk, map, k + 9), 1.4, 0.1));
    Result<PoseWarp::Warped> warped = PoseWarp::warped(walk, map, keys, drawings, 1.0);
    QVERIFY(warped.ok());
    const auto planted = FootContact::plantedFeet(walk);
    const auto ankles = FootContact::ankles(map);
    auto sliding = [&](const Motion &m) {
        double sum = 0;
        int steps = 0;
        for (int f = 1; f < m.frameCount(); ++f)
            for (size_t side = 0; side < 2; ++side)
                if (planted[side][size_t(f)]) {
                    Eigen::Vector3d a = worldPositions(m, f - 1)[size_t(ankles[side])];
                    Eigen::Vector3d b = worldPositions(m, f)[size_t(ankles[side])];
                    a.y() = b.y() = 0;
                    sum += (a - b).norm();
                    ++steps;
                }
        return sum / std::max(1, steps);
    };
    const double clip = sliding(walk), bent = sliding(warped->motion);
    qInfo("sliding %.4f against %.4f", bent, clip);
    QVERIFY2(bent <= clip + 0.15, qPrintable(u"%1 against %2 cm"_qs.arg(bent).arg(clip)));
}

void TestPoseWarp::heldFeetDoNotSnap()
{
    LOAD(walk, kWalk);
    const HumanoidMap map = *HumanoidMap::detect(walk);
    // Each key drawn with the stance of a frame a third of a stride on: the drawn feet are not
    // where the clip plants them, so holding them takes the body along (not the legs alone,
    // which stretched out of reach and let the knees snap where a hold ended).
    double fastest = 0;
    for (int f = 1; f < walk.frameCount(); ++f) {
        const std::vector<Eigen::Vector3d> a = worldPositions(walk, f - 1),
                                           b = worldPositions(walk, f);
        for (size_t j = 0; j < a.size(); ++j)
            fastest = std::max(fastest, (b[j] - a[j]).norm());
    }
    for (const int lead : {6, 10, 14}) {
        std::vector<int> keys{60, 90, 120};
        std::vector<DrawnPose> drawings;
        for (const int k : keys)
            drawings.push_back(drawingOf(stickAt(walk, map, k + lead), 1.4, 0.1));
        Result<PoseWarp::Warped> warped = PoseWarp::warped(walk, map, keys, drawings, 1.0);
        QVERIFY(warped.ok());
        double peak = 0;
        int at = 0;
        for (int f = 1; f < walk.frameCount(); ++f) {
            const std::vector<Eigen::Vector3d> a = worldPositions(warped->motion, f - 1),
                                               b = worldPositions(warped->motion, f);
            for (size_t j = 0; j < a.size(); ++j)
                if ((b[j] - a[j]).norm() > peak) {
                    peak = (b[j] - a[j]).norm();
                    at = f;
                }
        }
        // Added to the clip's own bend between the keys, the offsets bent a knee 26 degrees
        // backwards (lead 14); it eases towards straight instead, never more than a few degrees
        // past the clip's own.
        const std::array<LegJoints, 2> legs = legsOf(map);
        const std::array<Eigen::Vector3d, 2> bends = kneeBendsOf(walk, legs);
        for (int f = 0; f < walk.frameCount(); ++f)
            for (size_t side = 0; side < 2; ++side) {
                const double own = hingeAngle(walk, f, legs[side], bends[side]);
                const double bent = hingeAngle(warped->motion, f, legs[side], bends[side]);
                QVERIFY2(bent >= std::min(0.0, own) - PoseWarp::kLeastBend - 1e-6,
                         qPrintable(
                             u"lead %1: knee %2 bends %3 degrees backwards at frame %4"_qs.arg(lead)
                                 .arg(side)
                                 .arg(-bent * 180 / std::numbers::pi)
                                 .arg(f)));
            }
        QVERIFY2(
            peak <= 1.25 * fastest,
            qPrintable(u"lead %1: fastest step %2 at frame %3 against the clip's %4"_qs.arg(lead)
                           .arg(peak)
                           .arg(at)
                           .arg(fastest)));
    }
}

void TestPoseWarp::holdLeavesTheKeysAsBent()
{
    LOAD(walk, kWalk);
    const HumanoidMap map = *HumanoidMap::detect(walk);
    // A bend that swings the left thigh and turns the body more and more over a stride: the
    // planted feet slide with it. Held, they stay planted between the keys, and at each key the
    // body keeps the legs as bent, only moved as a whole.
    Motion bent = walk;
    const int first = 40, last = 140;
    const std::vector<int> keys{60, 90, 120};
    const int hip = map.joint(S::LeftHip), chest = map.joint(S::Neck);
    for (int f = first; f <= last; ++f) {
        const double s = std::sin(std::numbers::pi * (f - first) / (last - first));
        bent.rotation(f, hip) =
            (Eigen::Quaterniond(Eigen::AngleAxisd(0.35 * s, Eigen::Vector3d::UnitX())) *
             bent.rotation(f, hip))
                .normalized();
        bent.rotation(f, chest) =
            (Eigen::Quaterniond(Eigen::AngleAxisd(0.3 * s, Eigen::Vector3d::UnitY())) *
             bent.rotation(f, chest))
                .normalized();
    }
    Motion held = bent;
    FootHold::hold(
        held, walk, map, keys, [](int) { return 1.0; }, first, last);
    for (const int key : keys) {
        const std::vector<Eigen::Vector3d> a = worldPositions(bent, key),
                                           b = worldPositions(held, key);
        const Eigen::Vector3d shift = b[0] - a[0];
        for (size_t j = 0; j < a.size(); ++j)
            QVERIFY2((b[j] - a[j] - shift).norm() < 1e-4,
                     qPrintable(u"key %1: %2 moved %3 against the body"_qs.arg(key)
                                    .arg(walk.skeleton().joint(int(j)).name)
                                    .arg((b[j] - a[j] - shift).norm())));
    }
    const auto planted = FootContact::plantedFeet(walk);
    const auto ankles = FootContact::ankles(map);
    auto sliding = [&](const Motion &m) {
        double sum = 0;
        for (int f = first + 1; f <= last; ++f)
            for (size_t side = 0; side < 2; ++side)
                if (planted[side][size_t(f)] && planted[side][size_t(f - 1)]) {
                    Eigen::Vector3d a = worldPositions(m, f - 1)[size_t(ankles[side])];
                    Eigen::Vector3d b = worldPositions(m, f)[size_t(ankles[side])];
                    a.y() = b.y() = 0;
                    sum += (a - b).norm();
                }
        return sum;
    };
    qInfo("planted feet slide %.1f cm bent, %.1f held, %.1f in the clip", sliding(bent),
          sliding(held), sliding(walk));
    QVERIFY(sliding(held) < 0.5 * sliding(bent));
}

QTEST_GUILESS_MAIN(TestPoseWarp)
#include "test_posewarp.moc"
