// The matching DP on small hand-made cases: order, timing, the matched span, free ends.

#include "database/MotionDatabase.h"
#include "search/Matcher.h"

#include <QRandomGenerator>
#include <QTest>

#include <cmath>

using namespace ms;

namespace {

// A pose whose features are all v: poses A=0, B=1, C=2, D=3 and X=9 (unlike any of them).
FeatureVector pose(float v)
{
    FeatureVector f;
    f.fill(v);
    f[0] = 2 * v; // some spread across features, so weights are not all equal
    return f;
}

Query queryOf(const std::vector<float> &poses, const std::vector<double> &times)
{
    Query q;
    for (size_t i = 0; i < poses.size(); ++i)
        q.keyframes.push_back({times[i], {pose(poses[i])}, {}});
    return q;
}

struct ClipKeys
{
    std::vector<float> rows;
    std::vector<int> frames;
};

ClipKeys clip(const std::vector<float> &poses, const std::vector<int> &frames)
{
    ClipKeys c;
    for (float p : poses) {
        const FeatureVector f = pose(p);
        c.rows.insert(c.rows.end(), f.begin(), f.end());
    }
    c.frames = frames;
    return c;
}

Match run(const Query &q, const ClipKeys &c, const MatchCosts &costs = {})
{
    const FeatureNormalizer identity; // low 0, high 1: features as they are
    return Matcher(q, identity, costs)
        .match(c.rows.data(), c.frames.data(), int(c.frames.size()), 30.0);
}

} // namespace

class TestMatcher : public QObject
{
    Q_OBJECT
private slots:
    void exactMatchCostsNothing();
    void orderIsRespected();
    void timingIsRespected();
    void spanInsideALongerMotion();
    void freeEndsAreFree();
    void skippedQueryKeyframe();
    void bestHypothesisCounts();
    void orderFreeIgnoresOrder();
    void kernelsAgreeWithTheDefinition();
};

void TestMatcher::exactMatchCostsNothing()
{
    const Match m = run(queryOf({0, 1, 2}, {0, 1, 2}), clip({0, 1, 2}, {0, 30, 60}));
    QVERIFY(m.cost < 1e-9);
    QCOMPARE(m.keyframeOfQuery, (std::vector<int>{0, 1, 2}));
}

void TestMatcher::orderIsRespected()
{
    const ClipKeys c = clip({0, 1, 2, 3}, {0, 30, 60, 90});
    const Match forward = run(queryOf({0, 1, 2, 3}, {0, 1, 2, 3}), c);
    const Match reversed = run(queryOf({3, 2, 1, 0}, {0, 1, 2, 3}), c);
    QVERIFY2(reversed.cost > forward.cost + 0.5,
             qPrintable(QStringLiteral("%1 vs %2").arg(reversed.cost).arg(forward.cost)));
    // Matches never run backwards in the motion.
    int previous = -1;
    for (int j : reversed.keyframeOfQuery)
        if (j >= 0) {
            QVERIFY(j > previous);
            previous = j;
        }
}

void TestMatcher::timingIsRespected()
{
    // Sketched two seconds apart: the slow performance (2 s between poses) fits better than
    // the fast one (a third of a second).
    const Query wide = queryOf({0, 1, 2}, {0, 2, 4});
    const Match slow = run(wide, clip({0, 1, 2}, {0, 60, 120}));
    const Match fast = run(wide, clip({0, 1, 2}, {0, 10, 20}));
    QVERIFY(slow.cost < fast.cost);
    // And the other way round for a quick sketch.
    const Query narrow = queryOf({0, 1, 2}, {0, 0.33, 0.67});
    QVERIFY(run(narrow, clip({0, 1, 2}, {0, 10, 20})).cost <
            run(narrow, clip({0, 1, 2}, {0, 60, 120})).cost);
}

void TestMatcher::spanInsideALongerMotion()
{
    const Match m =
        run(queryOf({0, 1, 2}, {0, 1, 2}), clip({9, 9, 0, 1, 2, 9}, {0, 30, 60, 90, 120, 150}));
    QCOMPARE(m.first, 2);
    QCOMPARE(m.last, 4);
    QCOMPARE(m.keyframeOfQuery, (std::vector<int>{2, 3, 4}));
}

void TestMatcher::freeEndsAreFree()
{
    const Query q = queryOf({0, 1, 2}, {0, 1, 2});
    const Match alone = run(q, clip({0, 1, 2}, {0, 30, 60}));
    const Match padded =
        run(q, clip({9, 9, 9, 0, 1, 2, 9, 9}, {0, 30, 60, 90, 120, 150, 180, 210}));
    QVERIFY(std::abs(alone.cost - padded.cost) < 1e-9);
    // Keyframes passed over between matches cost what skipKeyframe says.
    MatchCosts costs;
    costs.skipKeyframe = 0.02;
    const Match gapped = run(q, clip({0, 9, 1, 9, 2}, {0, 15, 30, 45, 60}), costs);
    QVERIFY(std::abs(gapped.cost - alone.cost - 2 * costs.skipKeyframe) < 1e-9);
}

void TestMatcher::skippedQueryKeyframe()
{
    // A query pose the motion never reaches is skipped at the vertical cost, not forced.
    MatchCosts costs;
    costs.skipQuery = 0.5;
    const Match m = run(queryOf({0, 9, 2}, {0, 1, 2}), clip({0, 1, 2}, {0, 30, 60}), costs);
    QCOMPARE(m.keyframeOfQuery[1], -1);
    QVERIFY(std::abs(m.cost - costs.skipQuery) < 0.2);
}

void TestMatcher::bestHypothesisCounts()
{
    Query q = queryOf({5, 1}, {0, 1});
    q.keyframes[0].hypotheses.push_back(pose(0)); // a second reading of the first drawing
    const Match m = run(q, clip({0, 1}, {0, 30}));
    QVERIFY(m.cost < 1e-9);
}

void TestMatcher::orderFreeIgnoresOrder()
{
    MatchCosts costs;
    costs.ordered = false;
    const ClipKeys c = clip({0, 1, 2}, {0, 30, 60});
    QVERIFY(run(queryOf({2, 1, 0}, {0, 1, 2}), c, costs).cost < 1e-9);
}

void TestMatcher::kernelsAgreeWithTheDefinition()
{
    // Every kernel against the weighted L1 distance written out in doubles, on rows of every
    // length a motion run can have (vector blocks and tails), with one and several hypotheses.
    QRandomGenerator rng(11);
    auto randomPose = [&] {
        FeatureVector f;
        for (float &v : f)
            v = float(rng.generateDouble() * 2.0 - 0.5);
        return f;
    };
    const int rows = 203;
    std::vector<float> features;
    for (int j = 0; j < rows; ++j) {
        const FeatureVector f = randomPose();
        features.insert(features.end(), f.begin(), f.end());
    }
    Query q;
    for (int i = 0; i < 4; ++i) {
        q.keyframes.push_back({0.5 * i, {randomPose()}, {}});
        for (int h = 0; h < i; ++h) // keyframe i has i + 1 hypotheses
            q.keyframes.back().hypotheses.push_back(randomPose());
    }
    // One query pose is a database row exactly: its distance must be zero.
    std::copy(features.begin() + 7 * kFeatureCount, features.begin() + 8 * kFeatureCount,
              q.keyframes[2].hypotheses[1].begin());
    // Partial figures: a hypothesis without its legs, one without its left arm. Their missing
    // features weigh nothing and the others weigh more, to the same sum.
    leaveOutLimbs(q.keyframes[3].hypotheses[0], false, false, true, true);
    leaveOutLimbs(q.keyframes[1].hypotheses[1], true, false, false, false);
    const FeatureNormalizer identity;
    int kernels = 0;
    for (FeatureDistance::Kernel kernel :
         {FeatureDistance::Kernel::Portable, FeatureDistance::Kernel::Avx2}) {
        const Matcher matcher(q, identity, {}, kernel);
        if (matcher.kernel() != kernel)
            continue; // not on this CPU
        ++kernels;
        const std::vector<float> &w = matcher.weights();
        for (int count : {1, 7, 8, 9, 16, 203}) {
            std::vector<float> out(size_t(4) * count);
            Matcher::Scratch scratch;
            matcher.distances(features.data(), count, out.data(), size_t(count), scratch);
            for (int i = 0; i < 4; ++i)
                for (int j = 0; j < count; ++j) {
                    double expected = 1e300;
                    for (const FeatureVector &h : q.keyframes[i].hypotheses) {
                        double d = 0, all = 0, drawn = 0;
                        for (int k = 0; k < kFeatureCount; ++k) {
                            all += w[k];
                            if (std::isnan(h[k]))
                                continue;
                            drawn += w[k];
                            d += w[k] * std::abs(double(h[k]) -
                                                 double(features[size_t(j) * kFeatureCount + k]));
                        }
                        expected = std::min(expected, d * all / drawn / kFeatureCount);
                    }
                    const double got = out[size_t(i) * count + j];
                    QVERIFY2(std::abs(got - expected) <= 1e-5 * (1 + expected),
                             qPrintable(
                                 QStringLiteral("%1 kernel, %2 rows, keyframe %3, row %4: "
                                                "%5 instead of %6")
                                     .arg(QString::fromLatin1(FeatureDistance::kernelName(kernel)))
                                     .arg(count)
                                     .arg(i)
                                     .arg(j)
                                     .arg(got)
                                     .arg(expected)));
                    // The one-row distance (used outside the search) is the same definition.
                    QVERIFY(std::abs(matcher.distance(i, &features[size_t(j) * kFeatureCount]) -
                                     expected) <= 1e-5 * (1 + expected));
                }
            if (count > 7)
                QCOMPARE(out[size_t(2) * count + 7], 0.0f);
        }
    }
    QVERIFY(kernels >= 1);
    // The weights come from the keyframes that draw each feature: a left-out one spoils none.
    const std::vector<float> partialWeights = Matcher(q, identity, {}).weights();
    for (float v : partialWeights)
        QVERIFY(std::isfinite(v) && v > 0);
    if (kernels == 1)
        qInfo("this CPU has no AVX2: only the portable kernel was checked");
}

QTEST_GUILESS_MAIN(TestMatcher)
#include "test_matcher.moc"
