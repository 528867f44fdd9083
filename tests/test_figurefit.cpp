// Figure fitting on its own, on stroke graphs of clean lines: a stick figure is read as the
// figure it is, limbs, neck line and left-pen ink included; what a reading costs follows
// RecognitionWeights term by term (a hidden arm, a head away from the neck); and a graph that
// is no figure gives the reason the user is shown, with no reading or only one too poor to keep.

#include "sketch/FigureFit.h"
#include "sketch/Ink.h"

#include <QTest>

#include <algorithm>
#include <cmath>

using namespace ms;
using Vec2 = Eigen::Vector2d;

namespace {

// The figure's size, as the recogniser measures it on these drawings (head to feet).
constexpr double kScale = 280;

const Vec2 kNeck(200, 120), kPelvis(200, 220);
const Vec2 kLeftElbow(160, 170), kLeftHand(140, 210), kRightElbow(245, 165), kRightHand(260, 205);
const Vec2 kLeftKnee(180, 290), kLeftFoot(175, 360), kRightKnee(225, 290), kRightFoot(230, 360);
// A head that sits on the neck, and one drawn well above it.
const DrawnHead kHead{{200, 96}, 22};
const DrawnHead kFarHead{{200, 20}, 22};

// A line through the corners, resampled as the recogniser resamples strokes.
std::vector<Vec2> line(std::initializer_list<Vec2> corners)
{
    const std::vector<Vec2> c(corners);
    std::vector<Vec2> points;
    for (size_t k = 1; k < c.size(); ++k)
        for (int i = k == 1 ? 0 : 1; i <= 20; ++i)
            points.push_back(c[k - 1] + (c[k] - c[k - 1]) * (i / 20.0));
    return ink::resampled(points, kScale / 120);
}

// A stick figure of separate strokes, each limb bent, with the parts asked for.
struct Drawing
{
    std::vector<std::vector<Vec2>> lines;
    std::vector<Pen> pens;

    Drawing &add(std::initializer_list<Vec2> corners, Pen pen = Pen::Body)
    {
        lines.push_back(line(corners));
        pens.push_back(pen);
        return *this;
    }
    Drawing &trunk() { return add({kNeck, kPelvis}); }
    Drawing &leftArm(Pen pen = Pen::Body) { return add({kNeck, kLeftElbow, kLeftHand}, pen); }
    Drawing &rightArm() { return add({kNeck, kRightElbow, kRightHand}); }
    Drawing &leftLeg() { return add({kPelvis, kLeftKnee, kLeftFoot}); }
    Drawing &rightLeg() { return add({kPelvis, kRightKnee, kRightFoot}); }
};

Drawing wholeFigure()
{
    return Drawing().trunk().leftArm().rightArm().leftLeg().rightLeg();
}

struct Fitted
{
    StrokeGraph graph;
    std::optional<FigureFit::Candidate> figure;
    QString reason;

    Fitted(const Drawing &d, const std::optional<DrawnHead> &head, const RecognitionWeights &w = {})
        : graph(d.lines, d.pens, kScale)
    {
        figure = FigureFit(graph, kScale, head, w).best(reason);
    }
    Vec2 at(int node) const { return graph.nodes()[node].position; }
    // Where each branch ends, sorted left to right on the canvas.
    std::vector<Vec2> ends(const std::vector<FigureFit::Branch> &branches) const
    {
        std::vector<Vec2> out;
        for (const FigureFit::Branch &b : branches)
            out.push_back(at(b.end()));
        std::sort(out.begin(), out.end(),
                  [](const Vec2 &a, const Vec2 &b) { return a.x() < b.x(); });
        return out;
    }
};

bool near(const Vec2 &a, const Vec2 &b)
{
    return (a - b).norm() < 1.0;
}

QString text(const Vec2 &p)
{
    return u"(%1, %2)"_qs.arg(p.x(), 0, 'f', 1).arg(p.y(), 0, 'f', 1);
}

} // namespace

class TestFigureFit : public QObject
{
    Q_OBJECT
private slots:
    void wholeFigureGivesItsLimbs();
    void neckLineIsTheNeck();
    void armsNotDrawnCostWhatTheWeightsSay();
    void upperBodyIsReadWithoutLegs();
    void headAwayFromTheNeckCosts();
    void oneLegIsRefused();
    void noLegsIsRefused();
    void lineAloneIsNoReading();
};

// Trunk, two bent arms and two bent legs: neck and pelvis where they meet, the hands and feet
// at the ends of the arms and legs, no neck line, all the ink explained and nearly nothing
// to pay. The left pen's ink is counted on the arm drawn with it.
void TestFigureFit::wholeFigureGivesItsLimbs()
{
    const Fitted f(Drawing().trunk().leftArm(Pen::Left).rightArm().leftLeg().rightLeg(), kHead);
    QVERIFY2(f.figure, qPrintable(f.reason));
    const FigureFit::Candidate &c = *f.figure;
    QVERIFY2(near(f.at(c.neckNode), kNeck), qPrintable(text(f.at(c.neckNode))));
    QVERIFY2(near(f.at(c.pelvisNode), kPelvis), qPrintable(text(f.at(c.pelvisNode))));
    QCOMPARE(c.arms.size(), size_t(2));
    QCOMPARE(c.legs.size(), size_t(2));
    QVERIFY(c.neck.edges.empty());
    const std::vector<Vec2> hands = f.ends(c.arms), feet = f.ends(c.legs);
    QVERIFY2(near(hands[0], kLeftHand) && near(hands[1], kRightHand),
             qPrintable(text(hands[0]) + text(hands[1])));
    QVERIFY2(near(feet[0], kLeftFoot) && near(feet[1], kRightFoot),
             qPrintable(text(feet[0]) + text(feet[1])));
    // Every edge belongs to the trunk or a limb.
    size_t explained = c.trunk.edges.size();
    for (const FigureFit::Branch &b : c.arms)
        explained += b.edges.size();
    for (const FigureFit::Branch &b : c.legs)
        explained += b.edges.size();
    QCOMPARE(explained, f.graph.edges().size());
    QVERIFY2(c.cost < 0.05, qPrintable(QString::number(c.cost)));
    // The arm drawn with the left pen is all left ink; the other has none.
    const FigureFit::Branch &left = f.at(c.arms[0].end()).x() < 200 ? c.arms[0] : c.arms[1];
    const FigureFit::Branch &right = &left == &c.arms[0] ? c.arms[1] : c.arms[0];
    QVERIFY(std::abs(left.leftInk - left.length) < 1e-9);
    QCOMPARE(right.leftInk, 0.0);
    // The same without a drawn head: no head to reach, no other reading.
    const Fitted headless(Drawing().trunk().leftArm().rightArm().leftLeg().rightLeg(),
                          std::nullopt);
    QVERIFY(headless.figure);
    QCOMPARE(headless.figure->arms.size(), size_t(2));
    QVERIFY(near(headless.at(headless.figure->neckNode), kNeck));
}

// A short line from the shoulders up to the head is the neck line, not a third arm.
void TestFigureFit::neckLineIsTheNeck()
{
    const DrawnHead high{{200, 75}, 22};
    const Vec2 chin(200, 98);
    const Fitted f(wholeFigure().add({kNeck, chin}), high);
    QVERIFY2(f.figure, qPrintable(f.reason));
    QVERIFY(!f.figure->neck.edges.empty());
    QVERIFY2(near(f.at(f.figure->neck.end()), chin), qPrintable(text(f.at(f.figure->neck.end()))));
    QCOMPARE(f.figure->arms.size(), size_t(2));
    QVERIFY(near(f.at(f.figure->neckNode), kNeck));
}

// An arm left out is read as not drawn (a partial figure), at armNotDrawn a missing arm and
// nothing else: with that weight at zero, one arm costs what two do.
void TestFigureFit::armsNotDrawnCostWhatTheWeightsSay()
{
    const RecognitionWeights weights;
    const Fitted both(wholeFigure(), kHead);
    const Fitted one(Drawing().trunk().leftArm().leftLeg().rightLeg(), kHead);
    const Fitted none(Drawing().trunk().leftLeg().rightLeg(), kHead);
    QVERIFY(both.figure && one.figure && none.figure);
    QCOMPARE(one.figure->arms.size(), size_t(1));
    QVERIFY(near(one.at(one.figure->arms[0].end()), kLeftHand));
    QCOMPARE(none.figure->arms.size(), size_t(0));
    QVERIFY(std::abs(one.figure->cost - both.figure->cost - weights.armNotDrawn) < 1e-9);
    QVERIFY(std::abs(none.figure->cost - both.figure->cost - 2 * weights.armNotDrawn) < 1e-9);
    // A figure without arms is still one a reading may take (a partial figure).
    QVERIFY(none.figure->cost < weights.refusedReading);
    RecognitionWeights free;
    free.armNotDrawn = 0;
    const Fitted oneFree(Drawing().trunk().leftArm().leftLeg().rightLeg(), kHead, free);
    QVERIFY(oneFree.figure);
    QVERIFY(std::abs(oneFree.figure->cost - both.figure->cost) < 1e-9);
}

// An upper body (head, trunk, both arms) is read without legs, the trunk from the head down;
// without a drawn head the same lines are no figure, since nothing tells the neck.
void TestFigureFit::upperBodyIsReadWithoutLegs()
{
    const RecognitionWeights weights;
    const Fitted upper(Drawing().trunk().leftArm().rightArm(), kHead);
    QVERIFY2(upper.figure, qPrintable(upper.reason));
    QVERIFY(upper.figure->legs.empty());
    QCOMPARE(upper.figure->arms.size(), size_t(2));
    QVERIFY(near(upper.at(upper.figure->neckNode), kNeck));
    QVERIFY(upper.figure->cost >= weights.legsNotDrawn);
    QVERIFY(upper.figure->cost < weights.refusedReading);
    const Fitted headless(Drawing().trunk().leftArm().rightArm(), std::nullopt);
    QVERIFY(!headless.figure || !headless.figure->legs.empty());
    // Legs drawn are read as legs: the whole reading costs less than any without them.
    const Fitted whole(wholeFigure(), kHead);
    QVERIFY(whole.figure);
    QCOMPARE(whole.figure->legs.size(), size_t(2));
}

// A drawn head should sit on the neck: one farther off than half a join costs headApart per
// figure size of the gap between the neck and its outline.
void TestFigureFit::headAwayFromTheNeckCosts()
{
    const RecognitionWeights weights;
    const Fitted onNeck(wholeFigure(), kHead);
    const Fitted away(wholeFigure(), kFarHead);
    QVERIFY(onNeck.figure && away.figure);
    QVERIFY(near(away.at(away.figure->neckNode), kNeck));
    const double gap = ((kNeck - kFarHead.center).norm() - kFarHead.radius) / kScale;
    const double expected = weights.headApart * (gap - 0.5 * StrokeGraph::kJoinDistance);
    QVERIFY2(std::abs(away.figure->cost - onNeck.figure->cost - expected) < 1e-9,
             qPrintable(u"%1 against %2"_qs.arg(away.figure->cost).arg(onNeck.figure->cost)));
}

// One leg drawn: the upright readings find no second leg, and that is the reason given. What
// does come back takes an arm for a leg and costs more than a reading may.
void TestFigureFit::oneLegIsRefused()
{
    const Fitted f(Drawing().trunk().leftArm().rightArm().leftLeg(), kHead);
    QCOMPARE(f.reason, u"no second leg found"_qs);
    if (f.figure)
        QVERIFY2(f.figure->cost > RecognitionWeights().refusedReading,
                 qPrintable(QString::number(f.figure->cost)));
}

// No legs and no head: nothing tells the neck from the pelvis, refused with a reason about the
// legs (with a head it is an upper body: upperBodyIsReadWithoutLegs).
void TestFigureFit::noLegsIsRefused()
{
    const Fitted f(Drawing().trunk().leftArm().rightArm(), std::nullopt);
    QVERIFY2(f.reason.contains(u"leg"_qs), qPrintable(f.reason));
    if (f.figure)
        QVERIFY2(f.figure->cost > RecognitionWeights().worstReading || !f.figure->legs.empty(),
                 qPrintable(QString::number(f.figure->cost)));
}

// A lone line is a body with nothing below it, and a short one not even a body line.
void TestFigureFit::lineAloneIsNoReading()
{
    const Fitted body(Drawing().trunk(), kHead);
    QVERIFY(!body.figure);
    QCOMPARE(body.reason, u"no legs found below the body line"_qs);
    const Fitted dash(Drawing().add({kNeck, kNeck + Vec2(0, 10)}), std::nullopt);
    QVERIFY(!dash.figure);
    QCOMPARE(dash.reason, u"no body line found"_qs);
}

QTEST_GUILESS_MAIN(TestFigureFit)
#include "test_figurefit.moc"
