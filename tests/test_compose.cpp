// Motion operations for composition: cut, align, blend, concatenate, mirror, speed, retarget and
// the transition measures, on the Bandai Namco and CMU data.

#include "TestData.h"
#include "compose/LegIk.h"
#include "compose/MotionAlign.h"
#include "compose/MotionBlend.h"
#include "compose/MotionCut.h"
#include "compose/MotionMirror.h"
#include "compose/MotionSequence.h"
#include "compose/MotionSpeed.h"
#include "compose/ReferencePose.h"
#include "compose/Retarget.h"
#include "compose/TimeWarp.h"
#include "compose/TransitionQuality.h"
#include "humanoid/HumanoidMap.h"
#include "io/MotionFile.h"
#include "motion/ForwardKinematics.h"

#include <QRegularExpression>
#include <QTest>

#include <cmath>
#include <numbers>
#include <numeric>

using namespace ms;
using S = StickJoint;

namespace {

const QString kWalk =
    u"bandai-namco/dataset/Bandai-Namco-Research-Motiondataset-1/data/dataset-1_walk_normal_001.bvh"_qs;
const QString kPunch =
    u"bandai-namco/dataset/Bandai-Namco-Research-Motiondataset-1/data/dataset-1_punch_normal_001.bvh"_qs;
const QString kCmuWalk = u"cmu-asfamc/subjects/02/02_01.amc"_qs;
const QString kRun =
    u"bandai-namco/dataset/Bandai-Namco-Research-Motiondataset-1/data/dataset-1_run_childish_001.bvh"_qs;
const QString kCall =
    u"bandai-namco/dataset/Bandai-Namco-Research-Motiondataset-1/data/dataset-1_call_normal_002.bvh"_qs;

double headingGap(double a, double b)
{
    return std::abs(std::remainder(a - b, 2 * std::numbers::pi));
}

Eigen::Vector3d joint(const Motion &m, int frame, S j)
{
    const HumanoidMap map = *HumanoidMap::detect(m);
    return worldPositions(m, frame)[map.joint(j)];
}

// The largest difference between two motions' channels: rotation angle and translation.
std::pair<double, double> channelGap(const Motion &a, const Motion &b)
{
    double angle = 0, distance = 0;
    for (int f = 0; f < a.frameCount(); ++f) {
        for (int j = 0; j < a.jointCount(); ++j) {
            angle = std::max(angle, a.rotation(f, j).angularDistance(b.rotation(f, j)));
            distance = std::max(distance, (a.translation(f, j) - b.translation(f, j)).norm());
        }
    }
    return {angle, distance};
}

// The largest distance of every joint from the pelvis, compared frame by frame: zero when b is
// a rigidly moved a.
double shapeGap(const Motion &a, const Motion &b)
{
    const int pelvis = HumanoidMap::detect(a)->joint(S::Pelvis);
    double gap = 0;
    for (int f = 0; f < a.frameCount(); ++f) {
        const auto pa = worldPositions(a, f);
        const auto pb = worldPositions(b, f);
        for (int j = 0; j < a.jointCount(); ++j)
            gap =
                std::max(gap, std::abs((pa[j] - pa[pelvis]).norm() - (pb[j] - pb[pelvis]).norm()));
    }
    return gap;
}

} // namespace

class TestCompose : public QObject
{
    Q_OBJECT
private slots:
    void cutKeepsTheRange();
    void cutRefusesBadRanges();
    void alignContinuesWherePreviousEnds();
    void blendWeightIsSmooth();
    void walkThenPunchIsContinuous();
    void blendKeepsPlantedFeetStill();
    void twoBoneIkReachesKeepsLengthsAndClamps();
    void legIkBendsARealLeg();
    void leastChangeIkKeepsWhatItNeedNotChange();
    void kneesNeverBendBackwards();
    void blendLocksFeetInOtherStances();
    void hardCutIsAlignedButJumps();
    void concatenateRefusesOtherSkeletonsAndLongBlends();
    void mirrorTwiceIsIdentity_data();
    void mirrorTwiceIsIdentity();
    void mirrorSwapsSides_data();
    void mirrorSwapsSides();
    void mirrorPairsTheWholeRig();
    void speedTwiceTakesEveryOtherFrame();
    void speedHalfSlerpsBetweenFrames();
    void speedRefusesAbsurdFactors();
    void timeWarpPlaysKeysAtTheirTimes();
    void timeWarpKeepsWithinItsSpeeds();
    void timeWarpSpeedsUpNoJointPastItsClip();
    void retargetCmuOntoBandai_data();
    void retargetCmuOntoBandai();
    void retargetRefusesNonHumanoids();
    void referencePoseIsFound();
    void handsKeepTheirWristsOnATPosedRig();
    void handsThatMeetStillMeet();
    void transitionTable();
};

void TestCompose::cutKeepsTheRange()
{
    LOAD(walk, kWalk);
    const Result<Motion> piece = cut(walk, 10, 49);
    QVERIFY2(piece.ok(), qPrintable(piece.error()));
    QCOMPARE(piece->frameCount(), 40);
    QCOMPARE(piece->fps(), walk.fps());
    for (int f = 0; f < 40; ++f) {
        for (int j = 0; j < walk.jointCount(); ++j) {
            QCOMPARE(piece->rotation(f, j).coeffs(), walk.rotation(f + 10, j).coeffs());
            QCOMPARE(piece->translation(f, j), walk.translation(f + 10, j));
        }
    }
    const Result<Motion> one = cut(walk, walk.frameCount() - 1, walk.frameCount() - 1);
    QVERIFY(one.ok());
    QCOMPARE(one->frameCount(), 1);
}

void TestCompose::cutRefusesBadRanges()
{
    const Motion walk = test::syntheticWalk(40);
    for (const auto &[first, last] : {std::pair{-1, 10}, {0, 40}, {20, 10}, {-5, -1}}) {
        const Result<Motion> r = cut(walk, first, last);
        QVERIFY(!r.ok());
        QVERIFY2(r.error().contains(u"frames 0 to 39"_qs), qPrintable(r.error()));
    }
    QVERIFY(!cut(Motion(walk.skeleton(), 30, 0), 0, 0).ok());
}

void TestCompose::alignContinuesWherePreviousEnds()
{
    LOAD(walk, kWalk);
    LOAD(punch, kPunch);
    const PlacementReader reader(walk);
    const Placement end = reader.at(walk, walk.frameCount() - 1);
    const Placement before = PlacementReader(punch).at(punch, 0);
    // Otherwise the test would prove nothing.
    QVERIFY((before.position - end.position).norm() > 50 ||
            headingGap(before.heading, end.heading) > 0.3);

    const Motion moved = alignedAfter(walk, punch);
    const Placement start = PlacementReader(moved).at(moved, 0);
    QVERIFY2((start.position - end.position).norm() < 1e-6,
             qPrintable(u"%1 cm apart"_qs.arg((start.position - end.position).norm())));
    QVERIFY(headingGap(start.heading, end.heading) < 1e-9);
    // Heights and the body's own shape stay as they were; only the place on the ground moves.
    for (int f = 0; f < punch.frameCount(); f += 7) {
        QVERIFY(std::abs(joint(moved, f, S::Pelvis).y() - joint(punch, f, S::Pelvis).y()) < 1e-9);
        QVERIFY(std::abs(joint(moved, f, S::RightWrist).y() - joint(punch, f, S::RightWrist).y()) <
                1e-9);
    }
    QVERIFY(shapeGap(punch, moved) < 1e-9);
}

void TestCompose::blendWeightIsSmooth()
{
    for (const int n : {1, 2, 10, 30}) {
        double previous = 0;
        for (int i = 0; i < n; ++i) {
            const double w = blendWeight(i, n);
            QVERIFY(w > previous && w < 1);
            QVERIFY(std::abs(w + blendWeight(n - 1 - i, n) - 1) < 1e-12);
            previous = w;
        }
    }
}

void TestCompose::walkThenPunchIsContinuous()
{
    LOAD(walk, kWalk);
    LOAD(punch, kPunch);
    const double ownStep = std::max(largestStep(walk), largestStep(punch));
    for (const int frames : {10, 15}) {
        const Result<ComposedMotion> c = concatenated({walk, punch}, {frames});
        QVERIFY2(c.ok(), qPrintable(c.error()));
        const TransitionQuality q = transitionQuality(*c)[0];
        qInfo("walk -> punch, %d-frame blend: largest jump %.2f cm at frame %d (sources' own "
              "largest step %.2f), foot sliding %.2f cm in %d planted foot-steps (%.3f cm/frame)",
              frames, q.largestJump, q.jumpFrame, ownStep, q.footSliding, q.contactSteps,
              q.footSlidingPerFrame);
    }
    // The walk ends with the right arm swung forward, the punch starts in guard: the hand has
    // 58 cm to cover, which a 10-frame fade cannot do within the clips' own pace.
    const int needed = shortestContinuousBlend(walk, punch, 30);
    qInfo("shortest continuous blend: %d frames", needed);
    QVERIFY(needed > 10 && needed <= 15);

    const Result<ComposedMotion> composed = concatenated({walk, punch}, {15});
    QVERIFY2(composed.ok(), qPrintable(composed.error()));
    const Motion &m = composed->motion;
    QCOMPARE(m.frameCount(), walk.frameCount() + punch.frameCount() - 15);
    QCOMPARE(composed->transitions.size(), size_t(1));
    const Transition t = composed->transitions[0];
    QCOMPARE(t.start, walk.frameCount() - 15);
    QCOMPARE(t.length, 15);
    QCOMPARE(composed->clipStarts, (std::vector<int>{0, t.start}));
    const double whole = measureTransition(m, 0, m.frameCount() - 1).largestJump;
    QVERIFY2(whole <= ownStep, qPrintable(u"jump %1 > %2"_qs.arg(whole).arg(ownStep)));

    // The walk plays untouched up to the blend; after it the punch plays as itself, moved, but
    // for the legs of feet the blend locked, held where they stood while the punch keeps them
    // planted.
    for (int f = 0; f < t.start; ++f)
        for (int j = 0; j < m.jointCount(); ++j)
            QCOMPARE(m.rotation(f, j).coeffs(), walk.rotation(f, j).coeffs());
    const int pelvis = HumanoidMap::detect(m)->joint(S::Pelvis);
    const Motion after = *cut(m, t.start + t.length, m.frameCount() - 1);
    const Motion punchAfter = *cut(punch, t.length, punch.frameCount() - 1);
    const HumanoidMap map = *HumanoidMap::detect(m);
    for (int f = 0; f < after.frameCount(); ++f) {
        const auto p = worldPositions(after, f);
        const auto q = worldPositions(punchAfter, f);
        for (const S j : {S::Head, S::LeftWrist, S::RightWrist, S::LeftHip, S::RightHip})
            QVERIFY(std::abs((p[map.joint(j)] - p[pelvis]).norm() -
                             (q[map.joint(j)] - q[pelvis]).norm()) < 1e-6);
    }
    for (int f = 0; f < after.frameCount(); f += 5)
        QVERIFY(std::abs(worldPositions(after, f)[pelvis].y() -
                         worldPositions(punchAfter, f)[pelvis].y()) < 1e-6);
    // After the blend the punch moves over the ground as it did on its own.
    const PlacementReader composedReader(m);
    const PlacementReader punchReader(punch);
    const Placement blendEnd = composedReader.at(m, t.start + t.length);
    const Placement punchAtEnd = punchReader.at(punch, t.length);
    for (int f = t.length + 1; f < punch.frameCount(); f += 9) {
        const Placement own = punchAtEnd.stepTo(punchReader.at(punch, f));
        const Placement here = blendEnd.stepTo(composedReader.at(m, t.start + f));
        QVERIFY((own.position - here.position).norm() < 1e-6);
        QVERIFY(headingGap(own.heading, here.heading) < 1e-9);
    }
    // Nor does the heading turn faster in the blend than in either clip.
    auto fastestTurn = [](const Motion &motion, int first, int last) {
        const PlacementReader reader(motion);
        double turn = 0;
        for (int f = first + 1; f <= last; ++f)
            turn = std::max(
                turn, headingGap(reader.at(motion, f).heading, reader.at(motion, f - 1).heading));
        return turn;
    };
    QVERIFY(fastestTurn(m, t.start - 1, t.start + t.length) <=
            std::max(fastestTurn(walk, 0, walk.frameCount() - 1),
                     fastestTurn(punch, 0, punch.frameCount() - 1)));

    // The body neither slides back nor leaps: its ground speed through the blend stays within
    // the two clips' own.
    auto groundStep = [&](const Motion &motion, int f) {
        Eigen::Vector3d d =
            worldPositions(motion, f)[pelvis] - worldPositions(motion, f - 1)[pelvis];
        d.y() = 0;
        return d.norm();
    };
    double fastest = 0;
    for (const Motion *clip : {&walk, &punch})
        for (int f = 1; f < clip->frameCount(); ++f)
            fastest = std::max(fastest, groundStep(*clip, f));
    for (int f = t.start; f <= t.start + t.length; ++f)
        QVERIFY2(groundStep(m, f) <= fastest + 1e-9,
                 qPrintable(u"frame %1: %2 > %3"_qs.arg(f).arg(groundStep(m, f)).arg(fastest)));
}

// A fade mixes where each clip has its feet relative to the body: with the weight changing, a
// foot planted in both clips drifts by the change of weight times the distance between the
// two clips' foot placements (several cm a frame in a walk into a punch) unless the blend
// holds it. Planted feet may slide no more than they do in the clips themselves over the
// frames the blend overlaps (the measure's own floor: an ankle rolls heel to toe).
void TestCompose::blendKeepsPlantedFeetStill()
{
    LOAD(walk, kWalk);
    LOAD(punch, kPunch);
    const double ownStep = std::max(largestStep(walk), largestStep(punch));
    auto perPlantedStep = [](const TransitionQuality &q) {
        return q.contactSteps ? q.footSliding / q.contactSteps : 0.0;
    };
    for (const int frames : {10, 15, 20}) {
        const Result<ComposedMotion> c = concatenated({walk, punch}, {frames});
        QVERIFY2(c.ok(), qPrintable(c.error()));
        const TransitionQuality blend = transitionQuality(*c)[0];
        const int last = walk.frameCount() - 1;
        const TransitionQuality a = measureTransition(walk, last - frames, last);
        const TransitionQuality b = measureTransition(punch, 0, frames);
        const double own =
            (a.footSliding + b.footSliding) / std::max(1, a.contactSteps + b.contactSteps);
        qInfo("%d-frame blend: sliding %.3f cm per planted foot-frame (%d steps), the clips' own "
              "%.3f; largest jump %.2f (own %.2f)",
              frames, perPlantedStep(blend), blend.contactSteps, own, blend.largestJump, ownStep);
        QVERIFY(blend.contactSteps > 0);
        QVERIFY2(perPlantedStep(blend) <= 1.5 * own,
                 qPrintable(u"%1-frame blend: planted feet slide %2 cm a frame, the clips %3"_qs
                                .arg(frames)
                                .arg(perPlantedStep(blend))
                                .arg(own)));
        if (frames >= 15)
            QVERIFY(blend.largestJump <= ownStep);
    }
}

void TestCompose::twoBoneIkReachesKeepsLengthsAndClamps()
{
    const Eigen::Vector3d hip(0, 90, 0), knee(2, 48, 4), ankle(0, 8, 0);
    const double upper = (knee - hip).norm(), lower = (ankle - knee).norm();
    auto place = [&](const TwoBoneIk &ik) {
        const Eigen::Vector3d k = hip + ik.hip * (knee - hip);
        const Eigen::Vector3d a = k + ik.knee * ik.hip * (ankle - knee);
        return std::pair<Eigen::Vector3d, Eigen::Vector3d>{k, a};
    };
    for (const Eigen::Vector3d &target :
         {Eigen::Vector3d(0, 8, 0), Eigen::Vector3d(6, 12, -3), Eigen::Vector3d(-10, 20, 15),
          Eigen::Vector3d(3, 60, 1)}) {
        const TwoBoneIk ik = solveTwoBone(hip, knee, ankle, target, knee);
        const auto [k, a] = place(ik);
        QVERIFY2((a - target).norm() < 1e-9,
                 qPrintable(u"missed by %1"_qs.arg((a - target).norm())));
        QVERIFY((ik.anklePosition - a).norm() < 1e-9 && (ik.kneePosition - k).norm() < 1e-9);
        QVERIFY(std::abs((k - hip).norm() - upper) < 1e-9);
        QVERIFY(std::abs((a - k).norm() - lower) < 1e-9);
        // The knee stays in the plane of the target and the knee it had, on the same side of the
        // hip-target line.
        const Eigen::Vector3d u = (target - hip).normalized();
        auto offLine = [&](const Eigen::Vector3d &p) {
            return Eigen::Vector3d((p - hip) - (p - hip).dot(u) * u);
        };
        QVERIFY(std::abs((k - hip).dot(u.cross(knee - hip).normalized())) < 1e-9);
        QVERIFY(offLine(k).dot(offLine(knee)) > 0);
    }
    // Out of reach: the leg straightens towards the target; too close: it folds.
    const Eigen::Vector3d far(30, -40, 10);
    const auto [k, a] = place(solveTwoBone(hip, knee, ankle, far, knee));
    QVERIFY(std::abs((a - hip).norm() - (upper + lower)) < 1e-4);
    QVERIFY((a - hip).normalized().dot((far - hip).normalized()) > 1 - 1e-9);
    QVERIFY(std::abs((k - hip).norm() - upper) < 1e-9 && std::abs((a - k).norm() - lower) < 1e-9);
    const auto [k2, a2] =
        place(solveTwoBone(hip, knee, ankle, hip + Eigen::Vector3d(0, -1, 0), knee));
    QVERIFY(std::abs((a2 - hip).norm() - std::abs(upper - lower)) < 1e-3);
}

void TestCompose::leastChangeIkKeepsWhatItNeedNotChange()
{
    // A leg folded up under a kneeling body, then one bent as in a stride: a target where the
    // ankle is changes nothing, every reach keeps the bones' lengths, and on the striding leg a
    // target a centimetre off moves the knee about as little.
    const Eigen::Vector3d hip(0, 90, 0);
    struct Leg
    {
        Eigen::Vector3d knee, ankle;
        bool folded;
    };
    for (const Leg &leg : {Leg{{0, 90, 42}, {1, 86, 2}, true}, Leg{{1, 49, 8}, {0, 8, 0}, false}}) {
        const Eigen::Vector3d &knee = leg.knee, &ankle = leg.ankle;
        const double upper = (knee - hip).norm(), lower = (ankle - knee).norm();
        const Eigen::Vector3d pole = knee + Eigen::Vector3d(0, 0, 10);
        const TwoBoneIk still = bendTwoBone(hip, knee, ankle, ankle, pole);
        QVERIFY((still.kneePosition - knee).norm() < 1e-6);
        QVERIFY((still.anklePosition - ankle).norm() < 1e-6);
        for (const Eigen::Vector3d &step :
             {Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 1, 0), Eigen::Vector3d(0, 0, -1)}) {
            const Eigen::Vector3d target = ankle + step;
            const TwoBoneIk ik = bendTwoBone(hip, knee, ankle, target, pole);
            const Eigen::Vector3d k = hip + ik.hip * (knee - hip);
            const Eigen::Vector3d a = k + ik.knee * ik.hip * (ankle - knee);
            QVERIFY((ik.kneePosition - k).norm() < 1e-9 && (ik.anklePosition - a).norm() < 1e-9);
            QVERIFY(std::abs((k - hip).norm() - upper) < 1e-9);
            QVERIFY(std::abs((a - k).norm() - lower) < 1e-9);
            if ((target - hip).norm() < upper + lower)
                QVERIFY2((a - target).norm() < 1e-6,
                         qPrintable(u"missed by %1"_qs.arg((a - target).norm())));
            if (!leg.folded)
                QVERIFY2(
                    (k - knee).norm() < 4,
                    qPrintable(u"the knee moved %1 for a 1 cm reach"_qs.arg((k - knee).norm())));
        }
    }
}

void TestCompose::kneesNeverBendBackwards()
{
    LOAD(walk, kWalk);
    const HumanoidMap map = *HumanoidMap::detect(walk);
    const std::array<LegJoints, 2> legs = legsOf(map);
    const std::array<Eigen::Vector3d, 2> bends = kneeBendsOf(walk, legs);
    const LegJoints &leg = legs[0];
    auto bendAt = [&](const Motion &m) {
        WorldPose pose;
        computeWorldPose(m, 0, pose);
        const Eigen::Vector3d u = (pose.positions[leg.knee] - pose.positions[leg.hip]).normalized();
        const Eigen::Vector3d v =
            (pose.positions[leg.ankle] - pose.positions[leg.knee]).normalized();
        Eigen::Vector3d forward = pose.rotations[leg.hip] * bends[0];
        forward = (forward - forward.dot(u) * u).normalized();
        return std::atan2(u.cross(v).dot(forward.cross(u)), u.dot(v));
    };
    // The frame where the left knee bends most.
    Motion frame(walk.skeleton(), walk.fps(), 0);
    double own = -1;
    for (int f = 0; f < walk.frameCount(); ++f) {
        Motion one(walk.skeleton(), walk.fps(), 0);
        one.appendFrame(walk, f);
        if (const double b = bendAt(one); b > own) {
            own = b;
            frame = one;
        }
    }
    QVERIFY(own > 0.5);
    // Bent the right way, well past the least bend: untouched.
    Motion same = frame;
    const double least = 3 * std::numbers::pi / 180;
    keepHingeBendingForward(same, 0, leg, bends[0], least, least);
    QCOMPARE(same.rotation(0, leg.knee).coeffs(), frame.rotation(0, leg.knee).coeffs());
    // Turned 20 degrees past straight the other way: eased back to just bent the right way.
    WorldPose pose;
    computeWorldPose(frame, 0, pose);
    const Eigen::Vector3d u = (pose.positions[leg.knee] - pose.positions[leg.hip]).normalized();
    Eigen::Vector3d forward = pose.rotations[leg.hip] * bends[0];
    forward = (forward - forward.dot(u) * u).normalized();
    const Eigen::Quaterniond back(Eigen::AngleAxisd(-(own + 0.35), forward.cross(u)));
    const int above = walk.skeleton().joint(leg.knee).parent;
    Motion wrong = frame;
    wrong.rotation(0, leg.knee) =
        (pose.rotations[above].conjugate() * back * pose.rotations[leg.knee]).normalized();
    QVERIFY(bendAt(wrong) < -0.3);
    keepHingeBendingForward(wrong, 0, leg, bends[0], least, least);
    const double eased = bendAt(wrong);
    QVERIFY2(eased > 0 && eased < 0.01, qPrintable(u"bend %1 rad"_qs.arg(eased)));
    QVERIFY(std::abs(hingeAngle(wrong, 0, leg, bends[0]) - eased) < 1e-9);
    // Folded up past itself (the shin turned on through the thigh's line), it reads as bent
    // backwards by nearly a half turn; coming from a deep fold, it is left folded.
    const Eigen::Quaterniond through(
        Eigen::AngleAxisd(std::numbers::pi + 0.1 - own, forward.cross(u)));
    Motion folded = frame;
    folded.rotation(0, leg.knee) =
        (pose.rotations[above].conjugate() * through * pose.rotations[leg.knee]).normalized();
    QVERIFY(bendAt(folded) < -std::numbers::pi + 0.2);
    const Eigen::Vector4d was = folded.rotation(0, leg.knee).coeffs();
    keepHingeBendingForward(folded, 0, leg, bends[0], least, least, std::numbers::pi - 0.1);
    QCOMPARE(folded.rotation(0, leg.knee).coeffs(), was);
}

void TestCompose::legIkBendsARealLeg()
{
    LOAD(walk, kWalk);
    const HumanoidMap map = *HumanoidMap::detect(walk);
    const LegJoints leg{map.joint(S::LeftHip), map.joint(S::LeftKnee), map.joint(S::LeftAnkle)};
    Motion frame(walk.skeleton(), walk.fps(), 0);
    frame.appendFrame(walk, 40);
    WorldPose before, after;
    computeWorldPose(frame, 0, before);
    const Eigen::Vector3d target = before.positions[leg.ankle] + Eigen::Vector3d(4, 2, -3);
    const Eigen::Vector3d reached = reachWithLeg(frame, 0, leg, target);
    computeWorldPose(frame, 0, after);
    QVERIFY((reached - target).norm() < 1e-6);
    QVERIFY((after.positions[leg.ankle] - target).norm() < 1e-6);
    auto length = [](const WorldPose &p, int from, int to) {
        return (p.positions[to] - p.positions[from]).norm();
    };
    QVERIFY(std::abs(length(after, leg.hip, leg.knee) - length(before, leg.hip, leg.knee)) < 1e-6);
    QVERIFY(std::abs(length(after, leg.knee, leg.ankle) - length(before, leg.knee, leg.ankle)) <
            1e-6);
    // The foot keeps its orientation, the rest of the body does not move.
    QVERIFY(after.rotations[leg.ankle].angularDistance(before.rotations[leg.ankle]) < 1e-9);
    QCOMPARE(after.positions[map.joint(S::RightAnkle)], before.positions[map.joint(S::RightAnkle)]);
    QCOMPARE(after.positions[map.joint(S::Head)], before.positions[map.joint(S::Head)]);
}

void TestCompose::blendLocksFeetInOtherStances()
{
    // Run into a standing call and walk into a punch: feet planted in different stances, or by
    // one clip only, which moving the body alone left sliding at two to eight times the clips'.
    LOAD(run, kRun);
    LOAD(call, kCall);
    LOAD(walk, kWalk);
    LOAD(punch, kPunch);
    // Locked feet stay locked after the blend while b keeps them planted, not let go to slide.
    double blendSliding = 0, ownSliding = 0, afterSliding = 0, afterOwn = 0;
    int blendSteps = 0, ownSteps = 0;
    for (const auto &[from, into] : {std::pair{&run, &call}, {&walk, &punch}}) {
        const double ownStep = std::max(largestStep(*from), largestStep(*into));
        for (const int frames : {6, 10, 17}) {
            const Result<ComposedMotion> c = concatenated({*from, *into}, {frames});
            QVERIFY2(c.ok(), qPrintable(c.error()));
            const TransitionQuality blend = transitionQuality(*c)[0];
            const int last = from->frameCount() - 1;
            const TransitionQuality a = measureTransition(*from, last - frames, last);
            const TransitionQuality b = measureTransition(*into, 0, frames);
            qInfo(
                "%s, %d frames: sliding %.3f cm (%d steps), clips %.3f (%d); jump %.2f (own %.2f)",
                qPrintable(from->name()), frames, blend.footSliding, blend.contactSteps,
                a.footSliding + b.footSliding, a.contactSteps + b.contactSteps, blend.largestJump,
                ownStep);
            const int release = int(std::lround(0.5 * from->fps())) + 1;
            const TransitionQuality let =
                measureTransition(c->motion, c->transitions[0].start + frames - 1,
                                  c->transitions[0].start + frames + release);
            const TransitionQuality intoLet =
                measureTransition(*into, frames - 1, frames + release);
            qInfo("  half a second after: %.3f cm (%d steps), the clip %.3f (%d)", let.footSliding,
                  let.contactSteps, intoLet.footSliding, intoLet.contactSteps);
            afterSliding += let.footSliding;
            afterOwn += intoLet.footSliding;
            blendSliding += blend.footSliding;
            blendSteps += blend.contactSteps;
            ownSliding += a.footSliding + b.footSliding;
            ownSteps += a.contactSteps + b.contactSteps;
            if (frames >= 15)
                QVERIFY(blend.largestJump <= ownStep);
        }
    }
    const double perBlendStep = blendSliding / std::max(1, blendSteps);
    const double perOwnStep = ownSliding / std::max(1, ownSteps);
    qInfo("planted feet slide %.3f cm a frame in the blends, %.3f in the clips", perBlendStep,
          perOwnStep);
    QVERIFY(blendSteps > 0);
    QVERIFY2(
        perBlendStep <= perOwnStep,
        qPrintable(u"planted feet slide %1 cm a frame in blends, the clips %2"_qs.arg(perBlendStep)
                       .arg(perOwnStep)));
}

void TestCompose::hardCutIsAlignedButJumps()
{
    LOAD(walk, kWalk);
    LOAD(punch, kPunch);
    const Result<ComposedMotion> composed = concatenated({walk, punch}, {0});
    QVERIFY2(composed.ok(), qPrintable(composed.error()));
    QCOMPARE(composed->motion.frameCount(), walk.frameCount() + punch.frameCount());
    const Transition t = composed->transitions[0];
    QCOMPARE(t.start, walk.frameCount());
    QCOMPARE(t.length, 0);
    // The punch starts one walking step on from where the walk ends, facing the same way.
    const Motion punchPart = *cut(composed->motion, t.start, composed->motion.frameCount() - 1);
    const PlacementReader reader(walk);
    const Placement end = reader.at(walk, walk.frameCount() - 1);
    const Placement pace = reader.at(walk, walk.frameCount() - 2).stepTo(end);
    const Placement start = PlacementReader(punchPart).at(punchPart, 0);
    QVERIFY((start.position - end.advanced(pace).position).norm() < 1e-6);
    QVERIFY(headingGap(start.heading, end.heading + pace.heading) < 1e-9);
    QVERIFY(shapeGap(punch, punchPart) < 1e-6);

    const TransitionQuality cutQuality = transitionQuality(*composed)[0];
    const TransitionQuality blendQuality = transitionQuality(*concatenated({walk, punch}, {10}))[0];
    qInfo("walk -> punch, hard cut: jump %.2f; 10-frame blend: %.2f", cutQuality.largestJump,
          blendQuality.largestJump);
    QVERIFY(cutQuality.largestJump > 2 * blendQuality.largestJump);
}

void TestCompose::concatenateRefusesOtherSkeletonsAndLongBlends()
{
    LOAD(walk, kWalk);
    LOAD(cmu, kCmuWalk);
    const Result<ComposedMotion> mixed = concatenated({walk, cmu}, {10});
    QVERIFY(!mixed.ok());
    QVERIFY2(mixed.error().contains(u"retarget"_qs), qPrintable(mixed.error()));
    QVERIFY(!blended(walk, cmu, 0).ok());

    const Motion shortWalk = *cut(walk, 0, 14);
    QVERIFY(!blended(walk, shortWalk, 20).ok());
    QVERIFY(!blended(walk, walk, -1).ok());
    // Two blends of 10 frames cannot share a 15-frame clip in the middle.
    const Result<ComposedMotion> squeezed = concatenated({walk, shortWalk, walk}, {10, 10});
    QVERIFY(!squeezed.ok());
    QVERIFY2(squeezed.error().contains(u"clip 3"_qs), qPrintable(squeezed.error()));
    QVERIFY(concatenated({walk, shortWalk, walk}, {8, 7}).ok());
    QVERIFY(!concatenated({walk, walk}, {}).ok());
}

void TestCompose::mirrorTwiceIsIdentity_data()
{
    QTest::addColumn<QString>("source");
    QTest::newRow("synthetic") << u"synthetic"_qs;
    QTest::newRow("bandai walk") << kWalk;
    QTest::newRow("bandai punch") << kPunch;
    QTest::newRow("cmu bvh") << u"assimp-samples/01_01.bvh"_qs;
    QTest::newRow("cmu asf/amc") << kCmuWalk;
}

void TestCompose::mirrorTwiceIsIdentity()
{
    QFETCH(QString, source);
    LOAD(motion, source);
    const Result<Motion> once = mirrored(motion);
    QVERIFY2(once.ok(), qPrintable(once.error()));
    const Result<Motion> twice = mirrored(*once);
    QVERIFY2(twice.ok(), qPrintable(twice.error()));
    const auto [angle, distance] = channelGap(motion, *twice);
    QVERIFY2(angle < 1e-9 && distance < 1e-9,
             qPrintable(u"%1 rad, %2 apart"_qs.arg(angle).arg(distance)));
    // And once is not the identity.
    QVERIFY(channelGap(motion, *once).first > 0.1);
}

void TestCompose::mirrorSwapsSides_data()
{
    mirrorTwiceIsIdentity_data();
}

void TestCompose::mirrorSwapsSides()
{
    QFETCH(QString, source);
    LOAD(motion, source);
    const MirrorPlane plane = *sagittalPlane(motion);
    const Result<Motion> flipped = mirrored(motion, plane);
    QVERIFY2(flipped.ok(), qPrintable(flipped.error()));
    const HumanoidMap map = *HumanoidMap::detect(motion);
    const std::vector<int> partner = *leftRightPartners(motion.skeleton(), map);
    const double height = test::motionBodyHeight(motion);
    double worst = 0, moved = 0;
    for (int f = 0; f < motion.frameCount(); ++f) {
        const auto original = worldPositions(motion, f);
        const auto mirror = worldPositions(*flipped, f);
        for (int j = 0; j < motion.jointCount(); ++j)
            worst = std::max(worst, (mirror[j] - plane.reflect(original[partner[j]])).norm());
        const int left = map.joint(S::LeftWrist);
        moved = std::max(moved, (mirror[left] - original[left]).norm());
    }
    QVERIFY2(worst < 1e-6 * height, qPrintable(u"%1 off"_qs.arg(worst)));
    // The left hand really does something else than before.
    QVERIFY(moved > 0.05 * height);
    // The mirrored rig is the rig with its sides swapped: the same bones where the rig is
    // symmetric, and fixed bones stay fixed (no translation channel needed to hold them).
    double offsetDrift = 0, unheld = 0;
    const Skeleton &rig = flipped->skeleton();
    for (int j = 0; j < motion.jointCount(); ++j) {
        const Eigen::Vector3d own = motion.skeleton().joint(j).offset;
        const Eigen::Vector3d other = motion.skeleton().joint(partner[j]).offset;
        if (rig.joint(j).parent < 0)
            continue;
        QVERIFY(std::abs(rig.joint(j).offset.norm() - other.norm()) < 1e-9);
        // Beyond the difference in length of the rig's two sides.
        offsetDrift = std::max(offsetDrift, (rig.joint(j).offset - own).norm() -
                                                std::abs(own.norm() - other.norm()));
        if (!motion.hasAnimatedTranslation(partner[j], 1e-9))
            for (int f = 0; f < motion.frameCount(); ++f)
                unheld =
                    std::max(unheld, (flipped->translation(f, j) - rig.joint(j).offset).norm());
    }
    qInfo("mirrored rig's bones point at most %.4f away from the rig's (body height %.1f)",
          offsetDrift, height);
    QVERIFY(unheld < 1e-9);
    QVERIFY(offsetDrift < (source == u"synthetic" ? 1e-9 : 0.01 * height));
    // The mirrored clip starts where the original does, facing the same way.
    const Placement a = PlacementReader(motion).at(motion, 0);
    const Placement b = PlacementReader(*flipped).at(*flipped, 0);
    QVERIFY((a.position - b.position).norm() < 1e-6 * height);
    QVERIFY(headingGap(a.heading, b.heading) < 1e-6);
}

void TestCompose::mirrorPairsTheWholeRig()
{
    LOAD(walk, kWalk);
    const Skeleton &s = walk.skeleton();
    const std::vector<int> partner = *leftRightPartners(s, *HumanoidMap::detect(walk));
    for (int j = 0; j < s.jointCount(); ++j) {
        static const QRegularExpression side(u"_([LR])(?=_|$)"_qs);
        QString name = s.joint(j).name;
        const QRegularExpressionMatch m = side.match(name);
        if (m.hasMatch())
            name.replace(m.capturedStart(1), 1, m.captured(1) == u"L" ? u"R"_qs : u"L"_qs);
        // End sites are named after their joint by the reader, so they pair by name too.
        QCOMPARE(s.joint(partner[j]).name, name);
    }
    // A rig whose sides differ cannot be mirrored, and says so.
    Motion lopsided = test::syntheticWalk(10);
    Joint extra;
    extra.name = u"LeftThumb"_qs;
    extra.parent = lopsided.skeleton().indexOf(u"LeftHand"_qs);
    Skeleton skeleton = lopsided.skeleton();
    skeleton.addJoint(extra);
    const Result<Motion> refused = mirrored(Motion(skeleton, 30, 10));
    QVERIFY(!refused.ok());
    QVERIFY2(refused.error().contains(u"sides"_qs), qPrintable(refused.error()));
}

// A time map through three keys: each plays exactly at its time, the clip's own frames
// there, with the map rising everywhere and the head and tail as captured.
void TestCompose::timeWarpPlaysKeysAtTheirTimes()
{
    LOAD(walk, kWalk);
    const std::vector<double> keys = {20, 40, 60}, times = {20, 50, 70};
    const Result<TimeMap> map = TimeMap::through(keys, times, walk.frameCount());
    QVERIFY2(map.ok(), qPrintable(map.error()));
    QVERIFY(map->notes().isEmpty());
    QCOMPARE(map->keyTimes(), times);
    for (size_t i = 0; i < keys.size(); ++i) {
        QVERIFY(std::abs(map->input(times[i]) - keys[i]) < 1e-9);
        QVERIFY(std::abs(map->output(keys[i]) - times[i]) < 1e-6);
    }
    QVERIFY(std::abs(map->input(10) - 10) < 1.0); // the head near its own speed
    QCOMPARE(map->outputFrames(), walk.frameCount() + 10);
    for (int u = 1; u < map->outputFrames(); ++u)
        QVERIFY(map->input(u) > map->input(u - 1));
    const Motion warped = timeWarped(walk, *map);
    QCOMPARE(warped.frameCount(), map->outputFrames());
    for (size_t i = 0; i < keys.size(); ++i)
        for (int j = 0; j < walk.jointCount(); ++j)
            QVERIFY(
                warped.rotation(int(times[i]), j).angularDistance(walk.rotation(int(keys[i]), j)) <
                1e-9);
    // Keys at their own times leave the clip as it is.
    const Result<TimeMap> same = TimeMap::through(keys, keys, walk.frameCount());
    QVERIFY(same.ok());
    const Motion kept = timeWarped(walk, *same);
    QCOMPARE(kept.frameCount(), walk.frameCount());
    QVERIFY(test::maxJointError(kept, walk) < 1e-9);
}

// Asked to play 50 frames in 10, the stretch plays at twice its speed at most: the key moves,
// and a note says which and why. Keys out of order or outside the clip are refused.
void TestCompose::timeWarpKeepsWithinItsSpeeds()
{
    LOAD(walk, kWalk);
    const Result<TimeMap> map = TimeMap::through({10, 60}, {10, 20}, walk.frameCount());
    QVERIFY2(map.ok(), qPrintable(map.error()));
    QCOMPARE(map->keyTimes()[1], 35.0);
    QCOMPARE(map->notes().size(), 1);
    QVERIFY2(map->notes()[0].startsWith(u"keyframe 2 plays 15 frame"_qs),
             qPrintable(map->notes()[0]));
    const Result<TimeMap> slow = TimeMap::through({10, 20}, {10, 60}, walk.frameCount());
    QCOMPARE(slow->keyTimes()[1], 30.0); // half speed at most
    QVERIFY(!TimeMap::through({30, 20}, {10, 20}, walk.frameCount()).ok());
    QVERIFY(!TimeMap::through({10, double(walk.frameCount())}, {10, 20}, walk.frameCount()).ok());
    QVERIFY(!TimeMap::through({10}, {10, 20}, walk.frameCount()).ok());
}

// Asked to play a walk 15% faster between two keys, with no joint faster than the
// walk's own fastest step: the key still plays on time, the fastest steps are sped up least,
// and no step of the retimed walk is longer than the walk's longest (within the cubic's
// rounding). Asked for twice the speed, it cannot: the key moves and the note says why.
void TestCompose::timeWarpSpeedsUpNoJointPastItsClip()
{
    LOAD(walk, kWalk);
    const double peak = largestStep(walk);
    const std::vector<double> limits = stepLimits(walk, peak);
    QCOMPARE(limits.size(), size_t(walk.frameCount() - 1));
    const Result<TimeMap> map =
        TimeMap::through({10, 70}, {10, 62}, walk.frameCount(), 0.5, 2.0, limits);
    QVERIFY2(map.ok(), qPrintable(map.error()));
    QVERIFY2(map->notes().isEmpty(), qPrintable(map->notes().join(u'\n')));
    QVERIFY(std::abs(map->keyTimes()[1] - 62) < 1e-6);
    QVERIFY(std::abs(map->input(62) - 70) < 1e-6);
    const Motion fast = timeWarped(walk, *map);
    QVERIFY2(largestStep(fast) <= 1.02 * peak,
             qPrintable(u"%1 against %2"_qs.arg(largestStep(fast)).arg(peak)));
    // Uniformly sped up, the same stretch outruns the walk.
    const Result<TimeMap> uniform = TimeMap::through({10, 70}, {10, 62}, walk.frameCount());
    QVERIFY(largestStep(timeWarped(walk, *uniform)) > 1.1 * peak);

    const Result<TimeMap> tooFast =
        TimeMap::through({10, 70}, {10, 40}, walk.frameCount(), 0.5, 2.0, limits);
    QVERIFY(tooFast.ok());
    QVERIFY(tooFast->keyTimes()[1] > 41);
    QCOMPARE(tooFast->notes().size(), 1);
    QVERIFY2(tooFast->notes()[0].startsWith(u"keyframe 2 plays"_qs) &&
                 tooFast->notes()[0].contains(u"faster than it ever does"_qs),
             qPrintable(tooFast->notes()[0]));
    QVERIFY(!TimeMap::through({10, 70}, {10, 58}, walk.frameCount(), 0.5, 2.0, {1.0, 2.0}).ok());
}

void TestCompose::speedTwiceTakesEveryOtherFrame()
{
    LOAD(walk, kWalk);
    const Result<Motion> fast = speedChanged(walk, 2);
    QVERIFY2(fast.ok(), qPrintable(fast.error()));
    QCOMPARE(fast->fps(), walk.fps());
    QCOMPARE(fast->frameCount(), (walk.frameCount() - 1) / 2 + 1);
    for (int f = 0; f < fast->frameCount(); ++f) {
        for (int j = 0; j < walk.jointCount(); ++j) {
            QVERIFY(fast->rotation(f, j).angularDistance(walk.rotation(2 * f, j)) < 1e-9);
            QVERIFY((fast->translation(f, j) - walk.translation(2 * f, j)).norm() < 1e-9);
        }
    }
    QVERIFY(std::abs(fast->duration() - walk.duration() / 2) <= 1 / walk.fps());
}

void TestCompose::speedHalfSlerpsBetweenFrames()
{
    LOAD(walk, kWalk);
    const Result<Motion> slow = speedChanged(walk, 0.5);
    QVERIFY2(slow.ok(), qPrintable(slow.error()));
    QCOMPARE(slow->frameCount(), 2 * walk.frameCount() - 1);
    for (int f = 0; f + 1 < walk.frameCount(); ++f) {
        for (int j = 0; j < walk.jointCount(); ++j) {
            QVERIFY(slow->rotation(2 * f, j).angularDistance(walk.rotation(f, j)) < 1e-9);
            const Eigen::Quaterniond half = walk.rotation(f, j).slerp(0.5, walk.rotation(f + 1, j));
            QVERIFY(slow->rotation(2 * f + 1, j).angularDistance(half) < 1e-9);
        }
    }
}

void TestCompose::speedRefusesAbsurdFactors()
{
    const Motion walk = test::syntheticWalk(40);
    for (const double factor : {0.0, -1.0, std::nan(""), 1000.0})
        QVERIFY(!speedChanged(walk, factor).ok());
    QCOMPARE(speedChanged(walk, 1)->frameCount(), walk.frameCount());
}

void TestCompose::retargetCmuOntoBandai_data()
{
    QTest::addColumn<QString>("source");
    QTest::newRow("asf/amc walk") << kCmuWalk;
    QTest::newRow("bvh") << u"assimp-samples/01_01.bvh"_qs;
}

void TestCompose::retargetCmuOntoBandai()
{
    QFETCH(QString, source);
    LOAD(cmu, source);
    LOAD(bandai, kWalk);
    const Result<Motion> moved = retargeted(cmu, bandai);
    QVERIFY2(moved.ok(), qPrintable(moved.error()));
    QCOMPARE(moved->skeleton().signature(), bandai.skeleton().signature());
    QCOMPARE(moved->frameCount(), cmu.frameCount());
    QVERIFY(skeletonMismatch(*moved, bandai).isEmpty());

    const HumanoidMap from = *HumanoidMap::detect(cmu);
    const HumanoidMap to = *HumanoidMap::detect(*moved);
    const double height = test::motionBodyHeight(bandai);
    // Limbs point where the source's do.
    const std::pair<S, S> limbs[] = {{S::LeftShoulder, S::LeftElbow}, {S::LeftElbow, S::LeftWrist},
                                     {S::RightHip, S::RightKnee},     {S::RightKnee, S::RightAnkle},
                                     {S::LeftHip, S::LeftKnee},       {S::LeftKnee, S::LeftAnkle}};
    double worstAngle = 0;
    std::vector<double> armAngles;
    // Feet: the lower ankle of each frame, against Bandai's own walk.
    auto lowerAnkle = [](const Motion &m, const HumanoidMap &map, int f) {
        const auto p = worldPositions(m, f);
        return std::min(p[map.joint(S::LeftAnkle)].y(), p[map.joint(S::RightAnkle)].y());
    };
    std::vector<double> planted, own;
    double highest = 0;
    for (int f = 0; f < cmu.frameCount(); ++f) {
        const auto a = worldPositions(cmu, f);
        const auto b = worldPositions(*moved, f);
        for (const auto &[p, c] : limbs) {
            const Eigen::Vector3d da = a[from.joint(c)] - a[from.joint(p)];
            const Eigen::Vector3d db = b[to.joint(c)] - b[to.joint(p)];
            const double angle =
                std::acos(std::clamp(da.normalized().dot(db.normalized()), -1.0, 1.0));
            if (p == S::LeftShoulder || p == S::LeftElbow)
                armAngles.push_back(angle);
            else
                worstAngle = std::max(worstAngle, angle);
        }
        planted.push_back(lowerAnkle(*moved, to, f));
        highest =
            std::max({highest, b[to.joint(S::LeftAnkle)].y(), b[to.joint(S::RightAnkle)].y()});
    }
    for (int f = 0; f < bandai.frameCount(); ++f)
        own.push_back(lowerAnkle(bandai, to, f));
    std::sort(planted.begin(), planted.end());
    std::sort(own.begin(), own.end());
    // The planted level: most frames have a foot on the floor, jumps included.
    const double median = planted[planted.size() / 10];
    const double ownMedian = own[own.size() / 10];
    qInfo("retargeted %s: limb directions within %.2g rad; lower ankle min %.1f planted %.1f "
          "(Bandai's own walk %.1f, %.1f), highest ankle %.1f, body height %.1f",
          qPrintable(source), worstAngle, planted.front(), median, own.front(), ownMedian, highest,
          height);
    // Arms bend only where hands come towards the body's middle (reaching for the chest).
    std::sort(armAngles.begin(), armAngles.end());
    qInfo("arm directions: median %.3f, p90 %.3f, largest %.3f rad off the source's",
          armAngles[armAngles.size() / 2], armAngles[armAngles.size() * 9 / 10], armAngles.back());
    QVERIFY(worstAngle < 1e-6);
    QVERIFY(armAngles[armAngles.size() / 2] < 0.02);
    QVERIFY(armAngles[armAngles.size() * 9 / 10] < 0.1);
    // Feet neither float nor sink: planted where Bandai's own feet are, within 3% of the body.
    QVERIFY2(std::abs(median - ownMedian) < 0.03 * height,
             qPrintable(u"planted ankle %1 against %2"_qs.arg(median).arg(ownMedian)));
    QVERIFY(planted.front() > own.front() - 0.03 * height);
    QVERIFY(highest < 0.5 * height);

    // Now it joins Bandai clips.
    LOAD(punch, kPunch);
    QVERIFY(concatenated({*moved, punch}, {15}).ok());
}

void TestCompose::retargetRefusesNonHumanoids()
{
    LOAD(bandai, kWalk);
    LOAD(spider, u"assimp-samples/spider.fbx"_qs);
    const Result<Motion> from = retargeted(spider, bandai);
    QVERIFY(!from.ok());
    QVERIFY2(from.error().contains(u"not a humanoid"_qs), qPrintable(from.error()));
    const Result<Motion> onto = retargeted(bandai, spider);
    QVERIFY(!onto.ok());
    QVERIFY2(onto.error().contains(u"onto"_qs) && onto.error().contains(u"not a humanoid"_qs),
             qPrintable(onto.error()));
}

void TestCompose::referencePoseIsFound()
{
    LOAD(cmu, kCmuWalk);
    LOAD(bandai, kWalk);
    // CMU's first frame walks; its rest pose is its T-pose.
    const HumanoidMap cmuMap = *HumanoidMap::detect(cmu);
    QCOMPARE(poseKind(worldPositions(cmu, 0), cmuMap), PoseKind::Other);
    const ReferencePose cmuReference = detectReferencePose(cmu, cmuMap);
    QCOMPARE(cmuReference.kind, PoseKind::TPose);
    QCOMPARE(cmuReference.frame, -1);
    QCOMPARE(cmuReference.pose.frameCount(), 1);
    // Bandai's rest pose is folded and its first frame stands with the arms down: neither T nor
    // A, so the first frame it is.
    const HumanoidMap bandaiMap = *HumanoidMap::detect(bandai);
    const ReferencePose bandaiReference = detectReferencePose(bandai, bandaiMap);
    QCOMPARE(bandaiReference.kind, PoseKind::Other);
    QCOMPARE(bandaiReference.frame, 0);
    QVERIFY(channelGap(bandaiReference.pose, *cut(bandai, 0, 0)).first < 1e-12);

    // The T-pose with its upper arms turned down about the forward axis: 40 degrees is an
    // A-pose, 80 is arms down, and raised arms are no reference either.
    auto armsTurned = [&](double degrees) {
        Motion pose = cmuReference.pose;
        for (const auto &[shoulder, side] :
             {std::pair{S::LeftShoulder, -1.0}, std::pair{S::RightShoulder, 1.0}}) {
            const int j = cmuMap.joint(shoulder);
            const Eigen::Quaterniond turn(Eigen::AngleAxisd(side * degrees * std::numbers::pi / 180,
                                                            Eigen::Vector3d::UnitZ()));
            // CMU faces +z in its rest pose: the turn is about the world's forward axis.
            const int parent = pose.skeleton().joint(j).parent;
            const Eigen::Quaterniond parentWorld = [&] {
                WorldPose world;
                computeWorldPose(pose, 0, world);
                return world.rotations[parent];
            }();
            pose.rotation(0, j) =
                parentWorld.conjugate() * turn * parentWorld * pose.rotation(0, j);
        }
        return poseKind(worldPositions(pose, 0), cmuMap);
    };
    QCOMPARE(armsTurned(0), PoseKind::TPose);
    QCOMPARE(armsTurned(40), PoseKind::APose);
    QCOMPARE(armsTurned(80), PoseKind::Other);
    QCOMPARE(armsTurned(-50), PoseKind::Other);
}

namespace {

// Per frame, the angle between each hand's bone (wrist to its first child) and its forearm.
std::vector<double> wristBends(const Motion &m)
{
    const HumanoidMap map = *HumanoidMap::detect(m);
    std::vector<double> bends;
    for (int f = 0; f < m.frameCount(); ++f) {
        const auto p = worldPositions(m, f);
        for (const auto &[elbow, wrist] :
             {std::pair{S::LeftElbow, S::LeftWrist}, std::pair{S::RightElbow, S::RightWrist}}) {
            const int w = map.joint(wrist);
            const int hand = m.skeleton().children(w).front();
            const Eigen::Vector3d forearm = p[w] - p[map.joint(elbow)];
            bends.push_back(std::acos(
                std::clamp(forearm.normalized().dot((p[hand] - p[w]).normalized()), -1.0, 1.0)));
        }
    }
    return bends;
}

} // namespace

// A rig in its T-pose meets a clip whose first frame has its arms down: the hands must still sit
// on their forearms as the source's do, not keep pointing sideways as in the rig's T-pose.
void TestCompose::handsKeepTheirWristsOnATPosedRig()
{
    LOAD(cmu, kCmuWalk);
    LOAD(bandai, kWalk);
    const ReferencePose tPose = detectReferencePose(cmu, *HumanoidMap::detect(cmu));
    QCOMPARE(tPose.kind, PoseKind::TPose);
    const Result<Motion> moved = retargeted(bandai, tPose.pose);
    QVERIFY2(moved.ok(), qPrintable(moved.error()));
    const std::vector<double> own = wristBends(tPose.pose);
    const std::vector<double> bends = wristBends(*moved);
    const std::vector<double> source = wristBends(bandai);
    double gap = 0;
    for (size_t i = 0; i < bends.size(); ++i)
        gap += std::abs(bends[i] - own[i % 2] - (source[i] - source[i % 2]));
    gap /= double(bends.size());
    qInfo("wrists bend %.1f degrees on average from the rig's own T-pose wrist, as the source's "
          "does from its first frame (mean gap %.1f degrees)",
          std::accumulate(bends.begin(), bends.end(), 0.0) / double(bends.size()) * 180 /
              std::numbers::pi,
          gap * 180 / std::numbers::pi);
    QVERIFY2(gap < 10 * std::numbers::pi / 180, qPrintable(QString::number(gap)));
}

// CMU's shoulder joints are twice as far apart for their arms as Bandai's: copying limb
// directions alone parts hands that meet in front of the chest. The arms reach for each other.
void TestCompose::handsThatMeetStillMeet()
{
    LOAD(cmu, kCmuWalk);
    LOAD(bandai, kWalk);
    Motion clap = *cut(cmu, 0, 20);
    const HumanoidMap map = *HumanoidMap::detect(clap);
    const int meet = 10;
    {
        const auto p = worldPositions(clap, meet);
        const Eigen::Vector3d chest =
            0.5 * (p[map.joint(S::LeftShoulder)] + p[map.joint(S::RightShoulder)]);
        const Eigen::Vector3d forward =
            (p[map.joint(S::LeftHip)] - p[map.joint(S::RightHip)]).cross(Eigen::Vector3d::UnitY());
        const Eigen::Vector3d palms =
            chest + 0.6 * 8.3 * forward.normalized() - Eigen::Vector3d(0, 1.5, 0);
        for (const auto &[shoulder, elbow, wrist] :
             {std::array{S::LeftShoulder, S::LeftElbow, S::LeftWrist},
              std::array{S::RightShoulder, S::RightElbow, S::RightWrist}})
            reachWithLeg(clap, meet, {map.joint(shoulder), map.joint(elbow), map.joint(wrist)},
                         palms);
    }
    auto handGap = [](const Motion &m, int f) {
        const HumanoidMap h = *HumanoidMap::detect(m);
        const auto p = worldPositions(m, f);
        return (p[h.joint(S::LeftWrist)] - p[h.joint(S::RightWrist)]).norm();
    };
    QVERIFY(handGap(clap, meet) < 0.01);
    const Result<Motion> moved = retargeted(clap, bandai);
    QVERIFY2(moved.ok(), qPrintable(moved.error()));
    const HumanoidMap to = *HumanoidMap::detect(*moved);
    const auto p = worldPositions(*moved, meet);
    const double arm = (p[to.joint(S::LeftElbow)] - p[to.joint(S::LeftShoulder)]).norm() +
                       (p[to.joint(S::LeftWrist)] - p[to.joint(S::LeftElbow)]).norm();
    qInfo("hands %.2f apart on Bandai's rig (arm %.1f)", handGap(*moved, meet), arm);
    QVERIFY(handGap(*moved, meet) < 0.03 * arm);
}

// The table of the issue: per pair of Bandai clips, the largest joint jump and the foot sliding
// around the junction, blend against hard cut.
void TestCompose::transitionTable()
{
    if (test::dataRoot().isEmpty())
        QSKIP("motion data not found: run ../shared/data/unpack.sh or set MOTIONSKETCH_DATA");
    const QString data =
        test::dataRoot() +
        u"/bandai-namco/dataset/Bandai-Namco-Research-Motiondataset-1/data/dataset-1_"_qs;
    const std::pair<const char *, const char *> pairs[] = {
        {"walk_normal_001", "punch_normal_001"}, {"walk_normal_002", "punch_normal_002"},
        {"walk_normal_001", "kick_normal_001"},  {"walk_normal_001", "slash_normal_001"},
        {"walk_normal_001", "bow_normal_001"},   {"walk_normal_001", "bye_normal_001"},
        {"run_normal_001", "walk_normal_001"},   {"walk_normal_001", "run_normal_001"},
        {"dash_normal_001", "punch_normal_001"}, {"walk-left_normal_001", "walk_normal_001"},
        {"guide_normal_001", "walk_normal_001"}, {"walk-back_normal_001", "kick_normal_001"}};
    constexpr int kBlend = 10;
    int continuous = 0, smoother = 0;
    qInfo("| A -> B | own step | cut jump | blend jump | shortest continuous blend | "
          "sliding cut | sliding blend |");
    for (const auto &[first, second] : pairs) {
        const Result<Motion> a =
            MotionFile::loadFirst(data + QString::fromLatin1(first) + u".bvh"_qs);
        const Result<Motion> b =
            MotionFile::loadFirst(data + QString::fromLatin1(second) + u".bvh"_qs);
        QVERIFY2(a.ok() && b.ok(), first);
        const double own = std::max(largestStep(*a), largestStep(*b));
        const Result<ComposedMotion> hard = concatenated({*a, *b}, {0});
        const Result<ComposedMotion> soft = concatenated({*a, *b}, {kBlend});
        QVERIFY(hard.ok() && soft.ok());
        // Both measured over the same number of frames around the junction.
        const int cutAt = hard->transitions[0].start;
        const TransitionQuality cutQ =
            measureTransition(hard->motion, cutAt - kBlend / 2 - 1, cutAt + kBlend / 2);
        const TransitionQuality blendQ = transitionQuality(*soft)[0];
        const int shortest = shortestContinuousBlend(*a, *b, 30);
        qInfo("| %s -> %s | %.1f | %.1f | %.1f | %d | %.2f | %.2f |", first, second, own,
              cutQ.largestJump, blendQ.largestJump, shortest, cutQ.footSlidingPerFrame,
              blendQ.footSlidingPerFrame);
        if (blendQ.largestJump < cutQ.largestJump)
            ++smoother;
        if (shortest > 0)
            ++continuous;
    }
    // Two walks cut in step can jump less than a blend that mixes their steps; the rest gain.
    QVERIFY(smoother >= 10);
    QVERIFY(continuous == int(std::size(pairs)));
}

QTEST_GUILESS_MAIN(TestCompose)
#include "test_compose.moc"
