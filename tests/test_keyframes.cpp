// Motion Belt keyframes: at holds and turning points, within the spacing limits, first and
// last frame always; about ten on a Bandai Namco clip.

#include "TestData.h"
#include "analysis/MotionAnalysis.h"
#include "humanoid/HumanoidMap.h"
#include "io/MotionFile.h"
#include "motion/EulerAngles.h"

#include <QTest>

#include <cmath>
#include <numbers>

using namespace ms;

namespace {

// The walk's skeleton standing still, raising the left arm in two moves with a hold after
// each: up over frames 0-30, hold 30-45, down 45-75, hold 75-90 (30 fps).
Motion raiseAndHold()
{
    Motion m = test::syntheticWalk(91, 30);
    const int arm = m.skeleton().indexOf(u"LeftArm"_qs);
    EulerOrder zxy;
    for (int f = 0; f < m.frameCount(); ++f) {
        for (int j = 0; j < m.jointCount(); ++j)
            m.rotation(f, j) = Eigen::Quaterniond::Identity();
        m.rotation(f, 0) = Eigen::Quaterniond::Identity();
        m.rootTranslation(f) = Eigen::Vector3d(0, 95, 0);
        double raise = 0;
        if (f <= 30)
            raise = 0.5 - 0.5 * std::cos(std::numbers::pi * f / 30.0);
        else if (f <= 45)
            raise = 1;
        else if (f <= 75)
            raise = 0.5 + 0.5 * std::cos(std::numbers::pi * (f - 45) / 30.0);
        m.rotation(f, arm) = quaternionFromEulerDegrees(zxy, {-80 + 150 * raise, 0, 0});
    }
    return m;
}

} // namespace

class TestKeyframes : public QObject
{
    Q_OBJECT
private slots:
    void keyframesSitInHolds();
    void spacingLimitsHold();
    void steadyMotionStillGetsKeyframes();
    void tinyClips();
    void bandaiClipsGetAboutTen();
};

void TestKeyframes::keyframesSitInHolds()
{
    const Result<MotionSummary> s = analyzeMotion(raiseAndHold());
    QVERIFY2(s.ok(), qPrintable(s.error()));
    const std::vector<int> &k = s->keyframes;
    QCOMPARE(k.front(), 0);
    QCOMPARE(k.back(), 90);
    auto near = [&](int lo, int hi) {
        return std::any_of(k.begin(), k.end(), [&](int f) { return f >= lo && f <= hi; });
    };
    QVERIFY2(near(30, 45), "a keyframe in the raised hold");
    QVERIFY2(near(75, 90), "a keyframe in the final hold");
    QCOMPARE(s->features.size(), k.size());
}

void TestKeyframes::spacingLimitsHold()
{
    const KeyframeParameters p;
    for (const Motion &m : {raiseAndHold(), test::syntheticWalk(300, 30)}) {
        const Result<MotionSummary> s = analyzeMotion(m, p);
        QVERIFY(s.ok());
        const int minGap = int(std::lround(p.minSpacing * m.fps()));
        const int maxGap = int(std::lround(p.maxSpacing * m.fps()));
        for (size_t i = 1; i < s->keyframes.size(); ++i) {
            const int gap = s->keyframes[i] - s->keyframes[i - 1];
            QVERIFY2(gap >= minGap / 2 && gap <= maxGap, qPrintable(QString::number(gap)));
        }
        QVERIFY(std::is_sorted(s->keyframes.begin(), s->keyframes.end()));
    }
}

void TestKeyframes::steadyMotionStillGetsKeyframes()
{
    // Ten seconds of walking: at least one keyframe a second.
    const Result<MotionSummary> s = analyzeMotion(test::syntheticWalk(301, 30));
    QVERIFY(s.ok());
    QVERIFY2(s->keyframes.size() >= 11, qPrintable(QString::number(s->keyframes.size())));
}

void TestKeyframes::tinyClips()
{
    const Result<MotionSummary> one = analyzeMotion(test::syntheticWalk(1, 30));
    QVERIFY(one.ok());
    QCOMPARE(one->keyframes, std::vector<int>{0});
    const Result<MotionSummary> two = analyzeMotion(test::syntheticWalk(2, 30));
    QVERIFY(two.ok());
    QCOMPARE(two->keyframes, (std::vector<int>{0, 1}));
    // A frame rate no capture has (a file's claim that got past its reader): the smoothing and
    // the spacing in frames stay within the clip instead of overflowing.
    for (const double fps : {1e4, 1e9, 1e300}) {
        const Result<MotionSummary> fast = analyzeMotion(test::syntheticWalk(40, fps));
        QVERIFY2(fast.ok(), qPrintable(fast.error()));
        QVERIFY(!fast->keyframes.empty());
        QVERIFY(fast->keyframes.back() < 40);
    }
}

void TestKeyframes::bandaiClipsGetAboutTen()
{
    const QStringList files = test::bandaiFiles();
    if (files.isEmpty())
        QSKIP("Bandai Namco data not found: run ../shared/data/unpack.sh or set MOTIONSKETCH_DATA");
    int motions = 0, keyframes = 0;
    for (int i = 0; i < files.size(); i += 20) {
        const Result<Motion> m = MotionFile::loadFirst(files[i]);
        QVERIFY(m.ok());
        const Result<MotionSummary> s = analyzeMotion(*m);
        QVERIFY2(s.ok(), qPrintable(s.error()));
        ++motions;
        keyframes += int(s->keyframes.size());
    }
    const double average = double(keyframes) / motions;
    qInfo("%d clips, %.1f keyframes each", motions, average);
    QVERIFY(average > 7 && average < 14);
}

QTEST_GUILESS_MAIN(TestKeyframes)
#include "test_keyframes.moc"
