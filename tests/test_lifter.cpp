// The lifter reads a drawn figure as a 3D pose by comparing it with example poses seen from
// every view: a figure drawn from a pose among the examples comes back as that pose, seen from
// the right direction (up to what a drawing cannot tell); excluded motions stay out; the flat
// baseline has one reading per left/right assignment. SketchQuery turns a sketch into one
// query per segment with the sketch's timing, prefers joints the user placed, and names the
// segment it cannot read.

#include "TestData.h"
#include "TestPoses.h"
#include "database/MotionDatabase.h"
#include "database/MotionIndexer.h"
#include "sketch/PoseLifter.h"
#include "sketch/SketchFile.h"
#include "sketch/SketchQuery.h"
#include "sketch/SketchSynthesizer.h"
#include "sketch/ViewAgreement.h"

#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QTemporaryDir>
#include <QTest>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

using namespace ms;
using S = StickJoint;
using F = Feature;
using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;

namespace {

constexpr double kPi = std::numbers::pi;

const QString kSketchDir = QStringLiteral(MOTIONSKETCH_SOURCE_DIR "/tests/data/sketches");

Vec2 at(const SketchJoints &j, S joint)
{
    return j[toIndex(joint)];
}

using test::madePoses;
using test::NamedPose;

SketchCamera view(double yawDegrees, double pitchDegrees)
{
    SketchCamera camera;
    camera.yaw = yawDegrees * kPi / 180;
    camera.pitch = pitchDegrees * kPi / 180;
    return camera;
}

// The figure a perfect drawing of the pose gives the lifter: its projection, with sides
// unknown (no left pen) and the figure height the recogniser measures.
RecognizedFigure drawnFigure(const StickPose &pose, const SketchCamera &camera)
{
    RecognizedFigure f;
    f.joints = SketchSynthesizer::project(pose, camera);
    f.confidence = 1;
    f.headDrawn = true;
    auto length = [&](S a, S b) { return (at(f.joints, a) - at(f.joints, b)).norm(); };
    f.figureHeight = 0.5 * (length(S::Pelvis, S::LeftKnee) + length(S::LeftKnee, S::LeftAnkle) +
                            length(S::Pelvis, S::RightKnee) + length(S::RightKnee, S::RightAnkle)) +
                     length(S::Pelvis, S::Neck) + length(S::Neck, S::Head);
    return f;
}

// Mean absolute difference of the normalised features: the search's keyframe distance with
// uniform weights, divided by the feature count (about 0..1).
double featureDistance(const FeatureNormalizer &n, const FeatureVector &a, const FeatureVector &b)
{
    const FeatureVector x = n.apply(a), y = n.apply(b);
    double sum = 0;
    for (int k = 0; k < kFeatureCount; ++k)
        sum += std::abs(double(x[k]) - double(y[k]));
    return sum / kFeatureCount;
}

// A drawing does not tell left from right, so a hypothesis may be the mirror image of the
// truth; the search compares with both (DESIGN.md).
double distanceToPose(const FeatureNormalizer &n, const FeatureVector &f, const StickPose &truth)
{
    return std::min(featureDistance(n, f, poseFeatures(truth)),
                    featureDistance(n, f, poseFeatures(mirrorImage(truth))));
}

double angleBetween(double a, double b)
{
    const double d = std::remainder(a - b, 2 * kPi);
    return std::abs(d);
}

// How different two drawings are in shape, 0 for the same (the lifter's residual: 1 - cos^2
// of the angle between the pelvis-centred joint vectors). Each limb pair may be swapped.
double shapeDifference(const SketchJoints &a, const SketchJoints &b)
{
    static constexpr S drawn[] = {S::Head,       S::Neck,      S::Pelvis,     S::LeftElbow,
                                  S::RightElbow, S::LeftWrist, S::RightWrist, S::LeftKnee,
                                  S::RightKnee,  S::LeftAnkle, S::RightAnkle};
    double best = 1;
    for (int arms = 0; arms < 2; ++arms)
        for (int legs = 0; legs < 2; ++legs) {
            double dot = 0, na = 0, nb = 0;
            for (S joint : drawn) {
                S other = joint;
                const bool arm = joint == S::LeftElbow || joint == S::RightElbow ||
                                 joint == S::LeftWrist || joint == S::RightWrist;
                const bool leg = joint == S::LeftKnee || joint == S::RightKnee ||
                                 joint == S::LeftAnkle || joint == S::RightAnkle;
                if ((arm && arms) || (leg && legs))
                    other = mirrored(joint);
                const Vec2 p = at(a, joint) - at(a, S::Pelvis), q = at(b, other) - at(b, S::Pelvis);
                dot += p.dot(q);
                na += p.squaredNorm();
                nb += q.squaredNorm();
            }
            if (na > 0 && nb > 0)
                best = std::min(best, 1 - dot * dot / (na * nb));
        }
    return best;
}

struct LiftCase
{
    QString name;
    StickPose pose;
    std::vector<double> others; // feature distances from the pose to the other examples, sorted
    double allowed = 0;         // how far the best hypothesis may be from the truth
};

// The share of the other examples that are nearer the truth than d.
double rank(const LiftCase &c, double d)
{
    return double(std::lower_bound(c.others.begin(), c.others.end(), d) - c.others.begin()) /
           double(std::max<size_t>(1, c.others.size()));
}

struct LiftMeasure
{
    int cases = 0, featureMisses = 0, yawMisses = 0;
    int yawAmbiguous = 0; // read from another view that draws the same figure
    std::vector<double> distances, margins;
    QStringList misses;
    double milliseconds = 0;
};

// Draws every case from each view, lifts it and checks the best hypothesis: features close
// to the truth's (closer than the case allows), and the view within 30 deg of the truth modulo
// the mirror ambiguity. Under the orthographic camera a pose seen from (yaw, pitch) draws
// exactly as its mirror image seen from (180 deg - yaw, -pitch), the depth order of every bone
// reversed; the lifter holds every example's mirror and the search compares both ways round,
// so either view is right. A flat pose (a jumping jack) is ambiguous in more ways, front and
// back, and the drawing says so: a view from which the true pose draws the same figure is
// right too.
LiftMeasure liftAll(const PoseLifter &lifter, const FeatureNormalizer &normalizer,
                    const std::vector<LiftCase> &cases)
{
    static constexpr double views[][2] = {{0, 0},    {45, 0},   {90, 0},    {150, 0},
                                          {180, 0},  {270, 0},  {0, 20},    {90, 20},
                                          {135, 20}, {180, 20}, {230, -15}, {315, 25}};
    LiftMeasure m;
    for (const LiftCase &c : cases) {
        const double allowed = c.allowed;
        for (const auto &v : views) {
            const SketchCamera camera = view(v[0], v[1]);
            const RecognizedFigure figure = drawnFigure(c.pose, camera);
            QElapsedTimer timer;
            timer.start();
            const std::vector<LiftedPose> lifts = lifter.lift(figure);
            m.milliseconds += double(timer.nsecsElapsed()) * 1e-6;
            ++m.cases;
            const QString where = u"%1 from yaw %2 pitch %3"_qs.arg(c.name).arg(v[0]).arg(v[1]);
            if (lifts.empty()) {
                ++m.featureMisses;
                m.misses << where + u": no hypothesis"_qs;
                continue;
            }
            const LiftedPose &best = lifts.front();
            const double d = distanceToPose(normalizer, best.features, c.pose);
            m.distances.push_back(d);
            m.margins.push_back(d / allowed);
            if (!(d < allowed)) {
                ++m.featureMisses;
                m.misses << where + u": features %1 from the truth (allowed %2; %3% of the other "
                                    u"examples are nearer), read as yaw %4 pitch %5, residual %6"_qs
                                        .arg(d, 0, 'f', 3)
                                        .arg(allowed, 0, 'f', 3)
                                        .arg(100 * rank(c, d), 0, 'f', 1)
                                        .arg(best.yaw * 180 / kPi, 0, 'f', 1)
                                        .arg(best.pitch * 180 / kPi, 0, 'f', 1)
                                        .arg(best.residual, 0, 'g', 3);
            }
            const double off = std::min(angleBetween(best.yaw, camera.yaw),
                                        angleBetween(best.yaw, kPi - camera.yaw));
            SketchCamera seen = camera;
            seen.yaw = best.yaw;
            seen.pitch = best.pitch;
            const double sameDrawing =
                std::min(shapeDifference(figure.joints, SketchSynthesizer::project(c.pose, seen)),
                         shapeDifference(figure.joints,
                                         SketchSynthesizer::project(mirrorImage(c.pose), seen)));
            if (off > 30 * kPi / 180 && sameDrawing <= 0.01)
                ++m.yawAmbiguous;
            if (off > 30 * kPi / 180 && sameDrawing > 0.01) {
                ++m.yawMisses;
                m.misses << where + u": read as yaw %1 (residual %2)"_qs
                                        .arg(best.yaw * 180 / kPi, 0, 'f', 0)
                                        .arg(best.residual, 0, 'g', 3);
            }
        }
    }
    return m;
}

double percentile(std::vector<double> v, double q)
{
    if (v.empty())
        return 0;
    std::sort(v.begin(), v.end());
    return v[std::min(v.size() - 1, size_t(q * double(v.size())))];
}

void report(const char *what, const LiftMeasure &m)
{
    qInfo("%s: %d lifts; best hypothesis features from the truth: median %.4f, 95th %.4f, max "
          "%.4f (as a share of the allowed distance: median %.2f, max %.2f); %d feature misses, "
          "%d view misses (%d read from another view that draws the same figure); %.2f ms per lift",
          what, m.cases, percentile(m.distances, 0.5), percentile(m.distances, 0.95),
          percentile(m.distances, 1), percentile(m.margins, 0.5), percentile(m.margins, 1),
          m.featureMisses, m.yawMisses, m.yawAmbiguous, m.milliseconds / std::max(1, m.cases));
    for (const QString &miss : m.misses.mid(0, 15))
        qInfo("  %s", qPrintable(miss));
}

SketchKeyframe keyframeOf(const QString &file, int index)
{
    const Result<Sketch> s = SketchFile::read(kSketchDir + u'/' + file);
    if (!s)
        qFatal("%s", qPrintable(s.error()));
    return s->keyframes[size_t(index)];
}

} // namespace

class TestLifter : public QObject
{
    Q_OBJECT
private slots:
    void initTestCase();
    void madeUpPosesComeBack();
    void databasePosesComeBack();
    void excludedMotionsStayOut();
    void flatFeaturesHaveOneReadingPerAssignment();
    void queriesFollowTheSegments();
    void keyframesDrawnAsBeforeKeepTheirReadings();
    void placedJointsWin();
    void unreadableSegmentIsNamed();
    void oneViewExplainsTheMotionsOwnPoses();
    void oneViewFollowsTheTurn();
    void partialFiguresLiftWhatIsDrawn();

private:
    std::vector<NamedPose> m_poses;
    std::unique_ptr<PoseLifter> m_lifter; // the made-up poses, motion i = pose i
    FeatureNormalizer m_normalizer;       // over the made-up poses and their mirrors
    QTemporaryDir m_bandaiDir;
    std::optional<MotionDatabase> m_bandai; // every 25th Bandai file, when the data is there
};

void TestLifter::initTestCase()
{
    m_poses = madePoses();
    std::vector<StickPose> examples;
    std::vector<int> motions;
    std::vector<FeatureVector> samples;
    for (size_t i = 0; i < m_poses.size(); ++i) {
        examples.push_back(m_poses[i].pose);
        motions.push_back(int(i));
        samples.push_back(poseFeatures(m_poses[i].pose));
        samples.push_back(poseFeatures(mirrorImage(m_poses[i].pose)));
    }
    m_lifter = std::make_unique<PoseLifter>(examples, motions);
    // Every example is kept with its mirror image.
    QCOMPARE(m_lifter->exampleCount(), 2 * int(m_poses.size()));
    m_normalizer = FeatureNormalizer::fromSamples(samples);

    const QStringList bandai = test::bandaiFiles();
    if (bandai.isEmpty())
        return;
    const QString folder = m_bandaiDir.filePath(u"library"_qs);
    QVERIFY(QDir().mkpath(folder));
    for (qsizetype i = 0; i < bandai.size(); i += 25)
        QVERIFY(QFile::copy(bandai[i], folder + u'/' + QFileInfo(bandai[i]).fileName()));
    const Result<IndexSummary> s = MotionIndexer::index(folder, {});
    QVERIFY2(s.ok(), qPrintable(s.error()));
    Result<MotionDatabase> db = MotionDatabase::open(folder);
    QVERIFY2(db.ok(), qPrintable(db.error()));
    QVERIFY(db->hasPoses());
    m_bandai = std::move(*db);
}

// A pose among the examples, drawn from the front, the sides, the back and from above and
// below, is read as itself. What "close" means is set by the examples themselves: the best
// hypothesis must be nearer the truth than half the distance from the truth to the nearest
// other example pose (or its mirror), so that it can only be the right pose.
void TestLifter::madeUpPosesComeBack()
{
    std::vector<LiftCase> cases;
    std::vector<double> nearest;
    for (size_t i = 0; i < m_poses.size(); ++i) {
        LiftCase c{QString::fromUtf8(m_poses[i].name), m_poses[i].pose, {}, 0};
        for (size_t k = 0; k < m_poses.size(); ++k)
            if (k != i)
                c.others.push_back(
                    distanceToPose(m_normalizer, poseFeatures(m_poses[k].pose), c.pose));
        std::sort(c.others.begin(), c.others.end());
        c.allowed = 0.5 * c.others.front();
        nearest.push_back(c.others.front());
        cases.push_back(std::move(c));
    }
    qInfo("distance from each pose to the nearest other one: min %.3f, median %.3f",
          percentile(nearest, 0), percentile(nearest, 0.5));
    const LiftMeasure m = liftAll(*m_lifter, m_normalizer, cases);
    report("made-up poses", m);
    QVERIFY2(m.featureMisses == 0 && m.yawMisses == 0, qPrintable(m.misses.join(u"\n"_qs)));
}

// The same with real keyframe poses lifted against an index of part of the Bandai data. With
// many similar poses (consecutive walking keyframes) the nearest other pose can be almost the
// same; the bar is then relative to the database: the best hypothesis must be nearer the truth
// than 98% of the database's keyframe poses are.
void TestLifter::databasePosesComeBack()
{
    if (!m_bandai)
        QSKIP("motion data not found: run ../shared/data/unpack.sh or set MOTIONSKETCH_DATA");
    const std::optional<MotionDatabase> &db = m_bandai;
    const int rows = db->keyframeCount();
    // Every keyframe is an example, so the drawn pose is among them.
    const PoseLifter lifter(*db, rows);
    QCOMPARE(lifter.exampleCount(), 2 * rows);
    std::vector<FeatureVector> all;
    for (int r = 0; r < rows; ++r)
        all.push_back(poseFeatures(db->keyframePose(r)));
    const FeatureNormalizer &normalizer = db->normalizer();

    std::vector<LiftCase> cases;
    std::vector<double> bars;
    constexpr int kCases = 30;
    for (int k = 0; k < kCases; ++k) {
        const int row = int(qint64(k) * rows / kCases + 3) % rows;
        LiftCase c{db->motion(db->motionOfKeyframe(row)).name + u" row "_qs + QString::number(row),
                   db->keyframePose(row),
                   {},
                   0};
        for (int r = 0; r < rows; ++r)
            if (r != row)
                c.others.push_back(distanceToPose(normalizer, all[size_t(r)], c.pose));
        std::sort(c.others.begin(), c.others.end());
        c.allowed = c.others[c.others.size() / 50];
        bars.push_back(c.allowed);
        cases.push_back(std::move(c));
    }
    qInfo("allowed distances (2nd percentile of the database around each pose): min %.3f, "
          "median %.3f",
          percentile(bars, 0), percentile(bars, 0.5));
    const LiftMeasure m = liftAll(lifter, normalizer, cases);
    report("Bandai keyframe poses", m);
    // Views are compared on a 22.5-degree grid: a real pose drawn between two grid views can
    // find a near twin instead (measured: 1 of 360, at yaw 150). At most 1% may.
    QVERIFY2(m.featureMisses + m.yawMisses <= std::max(1, m.cases / 100),
             qPrintable(m.misses.join(u"\n"_qs)));
}

// Leave-one-out: with its motion excluded, the example the figure was drawn from is not what
// the figure is read against. Drawn from a view on the lifter's grid, the example itself fits
// exactly (residual 0); excluded, nothing fits exactly.
void TestLifter::excludedMotionsStayOut()
{
    // yaw 90 deg and pitch 0.3 rad are among the 32 views the lifter compares from.
    SketchCamera camera;
    camera.yaw = kPi / 2;
    camera.pitch = 0.3;
    for (size_t i = 0; i < m_poses.size(); ++i) {
        const RecognizedFigure figure = drawnFigure(m_poses[i].pose, camera);
        const std::vector<LiftedPose> in = m_lifter->lift(figure);
        QVERIFY(!in.empty());
        QVERIFY2(in.front().residual < 1e-9,
                 qPrintable(u"%1: residual %2"_qs.arg(QString::fromUtf8(m_poses[i].name))
                                .arg(in.front().residual)));
        const std::vector<LiftedPose> out = m_lifter->lift(figure, 4, int(i));
        QVERIFY(!out.empty());
        for (const LiftedPose &h : out)
            QVERIFY2(h.residual > 1e-6, qPrintable(u"%1 excluded, still read with residual %2"_qs
                                                       .arg(QString::fromUtf8(m_poses[i].name))
                                                       .arg(h.residual)));
        // The hypotheses are ranked and there are at most as many as asked for.
        QVERIFY(out.size() <= 4);
        for (size_t k = 1; k < out.size(); ++k)
            QVERIFY(out[k - 1].residual <= out[k].residual);
    }
    // A lifter whose only motion is excluded has nothing to read the figure with, and a
    // query reading says so.
    const PoseLifter one({m_poses[0].pose}, {7});
    const RecognizedFigure figure = drawnFigure(m_poses[0].pose, camera);
    QVERIFY(!one.lift(figure).empty());
    QVERIFY(one.lift(figure, 4, 7).empty());
    QVERIFY(!one.lift(figure, 4, 8).empty());
    SketchKeyframe keyframe;
    keyframe.joints = figure.joints;
    SketchQueryOptions options;
    options.excludeMotion = 7;
    const KeyframeReading reading = SketchQuery::read(keyframe, one, options);
    QVERIFY(reading.figure.has_value());
    QVERIFY(reading.hypotheses.empty());
    QVERIFY(!reading.reason.isEmpty());
}

// The 2D baseline reads the figure flat, once per left/right assignment the drawing leaves
// open: four without the left pen, two with one pair known, one with both.
void TestLifter::flatFeaturesHaveOneReadingPerAssignment()
{
    // The T-pose from the front, labels as drawn: the figure's left hand on the image right.
    RecognizedFigure figure = drawnFigure(m_poses[2].pose, view(0, 0));
    const std::vector<FeatureVector> four = PoseLifter::flatFeatures(figure);
    QCOMPARE(int(four.size()), 4);
    const auto value = [](const FeatureVector &f, F feature) {
        return f[static_cast<int>(feature)];
    };
    int handsCrossed = 0, feetCrossed = 0;
    for (const FeatureVector &f : four) {
        handsCrossed += value(f, F::HandOrder) < 0;
        feetCrossed += value(f, F::FootOrder) < 0;
        // Read flat, a T-pose has its hands at neck height and far apart, whatever the labels.
        QVERIFY(std::abs(value(f, F::LeftHandHeight)) < 0.05);
        QVERIFY(value(f, F::HandDistance) > 0.5);
    }
    // Each pair is read both ways round.
    QCOMPARE(handsCrossed, 2);
    QCOMPARE(feetCrossed, 2);
    for (size_t a = 0; a < four.size(); ++a)
        for (size_t b = a + 1; b < four.size(); ++b)
            QVERIFY(four[a] != four[b]);

    figure.armSidesKnown = true;
    const std::vector<FeatureVector> two = PoseLifter::flatFeatures(figure);
    QCOMPARE(int(two.size()), 2);
    for (const FeatureVector &f : two)
        QVERIFY(value(f, F::HandOrder) > 0); // as labelled: not crossed
    figure.legSidesKnown = true;
    const std::vector<FeatureVector> one = PoseLifter::flatFeatures(figure);
    QCOMPARE(int(one.size()), 1);
    QVERIFY(value(one[0], F::HandOrder) > 0 && value(one[0], F::FootOrder) > 0);
    QVERIFY(std::find(four.begin(), four.end(), one[0]) != four.end());

    // A recognised left-pen drawing knows both sides, so it has one reading.
    const Result<RecognizedFigure> pen =
        SketchRecognizer::recognize(keyframeOf(u"left_pen.json"_qs, 0).strokes);
    QVERIFY2(pen.ok(), qPrintable(pen.error()));
    QCOMPARE(int(PoseLifter::flatFeatures(*pen).size()), 1);
    const Result<RecognizedFigure> plain =
        SketchRecognizer::recognize(keyframeOf(u"standing_circle_head.json"_qs, 0).strokes);
    QVERIFY2(plain.ok(), qPrintable(plain.error()));
    QCOMPARE(int(PoseLifter::flatFeatures(*plain).size()), 4);
}

// The paper's scenario: a walk then a guard and a punch, in two segments.
void TestLifter::queriesFollowTheSegments()
{
    const Result<Sketch> sketch = SketchFile::read(kSketchDir + u"/walk_then_punch.json"_qs);
    QVERIFY2(sketch.ok(), qPrintable(sketch.error()));
    for (bool lift : {true, false}) {
        SketchQueryOptions options;
        options.lift = lift;
        std::vector<KeyframeReading> readings;
        const Result<std::vector<Query>> queries =
            SketchQuery::queries(*sketch, *m_lifter, options, &readings);
        QVERIFY2(queries.ok(), qPrintable(queries.error()));
        QCOMPARE(int(readings.size()), 5);
        for (const KeyframeReading &r : readings) {
            QVERIFY2(r.figure.has_value(), qPrintable(r.reason));
            QVERIFY(!r.hypotheses.empty());
            QVERIFY(int(r.hypotheses.size()) <= (lift ? options.hypotheses : 4));
        }
        QCOMPARE(int(queries->size()), 2);
        const std::vector<std::vector<int>> segments{{0, 1, 2}, {3, 4}};
        for (size_t s = 0; s < 2; ++s) {
            const Query &q = (*queries)[s];
            QCOMPARE(q.keyframes.size(), segments[s].size());
            for (size_t k = 0; k < q.keyframes.size(); ++k) {
                const int index = segments[s][k];
                QCOMPARE(q.keyframes[k].time, sketch->keyframes[size_t(index)].time);
                QCOMPARE(q.keyframes[k].hypotheses, readings[size_t(index)].hypotheses);
            }
        }
        // The sketch's own times: 0, 0.5, 1 s for the walk, 2 and 2.3 s for guard and punch.
        QCOMPARE((*queries)[0].keyframes[2].time, 1.0);
        QCOMPARE((*queries)[1].keyframes[0].time, 2.0);
        QCOMPARE((*queries)[1].keyframes[1].time, 2.3);
    }
    // Without segments the whole sketch is one query.
    Sketch whole = *sketch;
    whole.segments.clear();
    const Result<std::vector<Query>> one = SketchQuery::queries(whole, *m_lifter);
    QVERIFY2(one.ok(), qPrintable(one.error()));
    QCOMPARE(int(one->size()), 1);
    QCOMPARE(int(one->front().keyframes.size()), 5);
}

// A storyboard edit changes one keyframe: the others, drawn as they were when last read, keep
// those readings (a marker in them shows which were taken), wherever they have moved to.
void TestLifter::keyframesDrawnAsBeforeKeepTheirReadings()
{
    const Result<Sketch> sketch = SketchFile::read(kSketchDir + u"/walk_then_punch.json"_qs);
    QVERIFY2(sketch.ok(), qPrintable(sketch.error()));
    EarlierReadings earlier{*sketch, {}};
    QVERIFY(SketchQuery::queries(*sketch, *m_lifter, {}, &earlier.readings).ok());
    for (size_t k = 0; k < earlier.readings.size(); ++k)
        earlier.readings[k].reason = u"taken %1"_qs.arg(k);

    Sketch edited = *sketch;
    edited.keyframes[1].strokes.back().points.back().position.x() += 12; // one stroke moved
    std::swap(edited.keyframes[3], edited.keyframes[4]);                 // two keyframes swapped
    edited.keyframes[2].joints = earlier.readings[2].figure->joints;     // joints placed by hand
    std::vector<KeyframeReading> readings;
    QVERIFY(SketchQuery::queries(edited, *m_lifter, {}, &readings, &earlier).ok());
    QCOMPARE(readings.size(), earlier.readings.size());
    QCOMPARE(readings[0].reason, u"taken 0"_qs);
    QVERIFY(readings[1].reason.isEmpty() && readings[1].figure); // read again
    QVERIFY(readings[2].reason.isEmpty() && readings[2].placedByHand);
    QCOMPARE(readings[3].reason, u"taken 4"_qs);
    QCOMPARE(readings[4].reason, u"taken 3"_qs);

    // Legs marked "any" make the drawing another query: read again, without the legs.
    Sketch anyLegs = *sketch;
    anyLegs.keyframes[0].anyLimbs.legs = true;
    QVERIFY(SketchQuery::queries(anyLegs, *m_lifter, {}, &readings, &earlier).ok());
    QVERIFY(readings[0].reason.isEmpty() && readings[0].figure);
    QCOMPARE(readings[0].figure->missingLimbs(), QStringList{u"legs"_qs});
    QVERIFY(!readings[0].hypotheses.empty());
    for (const FeatureVector &h : readings[0].hypotheses) {
        QVERIFY(std::isnan(h[size_t(F::LeftKneeAngle)]) && std::isnan(h[size_t(F::FootDistance)]));
        QVERIFY(!std::isnan(h[size_t(F::LeftElbowAngle)]));
    }
    // The Warp does not pull limbs the search left out.
    const DrawnPose drawn = readings[0].drawnPose();
    QCOMPARE(drawn.weights[size_t(toIndex(S::LeftAnkle))], DrawnPose::kGuessed);
    QCOMPARE(readings[1].reason, u"taken 1"_qs);
}

// Joints the user dragged into place are what the search reads; the strokes are then only
// the picture.
void TestLifter::placedJointsWin()
{
    SketchKeyframe keyframe = keyframeOf(u"walking_bent.json"_qs, 0);
    const KeyframeReading fromStrokes = SketchQuery::read(keyframe, *m_lifter);
    QVERIFY2(fromStrokes.figure.has_value(), qPrintable(fromStrokes.reason));
    // A T-pose from the front, placed over the walking strokes.
    const SketchJoints placed = SketchSynthesizer::project(m_poses[2].pose, view(0, 0));
    keyframe.joints = placed;
    const KeyframeReading reading = SketchQuery::read(keyframe, *m_lifter);
    QVERIFY2(reading.figure.has_value(), qPrintable(reading.reason));
    for (int j = 0; j < kStickJointCount; ++j)
        QCOMPARE(reading.figure->joints[size_t(j)], placed[size_t(j)]);
    QVERIFY(!reading.hypotheses.empty());
    QVERIFY(reading.hypotheses != fromStrokes.hypotheses);
    // Read as the T-pose it is, not as the walk the strokes show.
    const double toT = distanceToPose(m_normalizer, reading.hypotheses.front(), m_poses[2].pose);
    const double toWalk = distanceToPose(m_normalizer, reading.hypotheses.front(), m_poses[1].pose);
    QVERIFY2(toT < toWalk, qPrintable(u"%1 against %2"_qs.arg(toT).arg(toWalk)));
    // The flat baseline reads the placed joints too.
    SketchQueryOptions flat;
    flat.lift = false;
    const KeyframeReading flatReading = SketchQuery::read(keyframe, *m_lifter, flat);
    QVERIFY(flatReading.figure.has_value());
    QCOMPARE(flatReading.hypotheses, PoseLifter::flatFeatures(*flatReading.figure));
    // Placed joints need no strokes at all.
    SketchKeyframe bare;
    bare.joints = placed;
    const KeyframeReading bareReading = SketchQuery::read(bare, *m_lifter);
    QVERIFY(bareReading.figure.has_value());
    QCOMPARE(bareReading.hypotheses, reading.hypotheses);
}

// A segment with no readable keyframe is an error that names it; an unreadable keyframe in a
// segment with others is left out, and its reading says why.
void TestLifter::unreadableSegmentIsNamed()
{
    Sketch sketch;
    sketch.keyframes = {keyframeOf(u"standing_circle_head.json"_qs, 0),
                        keyframeOf(u"walking_bent.json"_qs, 1),
                        keyframeOf(u"not_figure_scribble.json"_qs, 0)};
    sketch.keyframes[1].time = 0.5;
    sketch.keyframes[2].time = 1.0;
    sketch.segments = {{0, 1}, {2}};
    std::vector<KeyframeReading> readings;
    const Result<std::vector<Query>> failed =
        SketchQuery::queries(sketch, *m_lifter, {}, &readings);
    QVERIFY(!failed.ok());
    qInfo("%s", qPrintable(failed.error()));
    QVERIFY2(failed.error().contains(u"segment 2"_qs), qPrintable(failed.error()));
    QCOMPARE(int(readings.size()), 3);
    QVERIFY(!readings[2].figure.has_value());
    QVERIFY(!readings[2].reason.isEmpty());
    // The reason of the keyframe is part of the message.
    QVERIFY2(failed.error().contains(readings[2].reason), qPrintable(failed.error()));

    sketch.segments = {{0, 2}, {1}};
    const Result<std::vector<Query>> partly = SketchQuery::queries(sketch, *m_lifter);
    QVERIFY2(partly.ok(), qPrintable(partly.error()));
    QCOMPARE(int(partly->size()), 2);
    QCOMPARE(int((*partly)[0].keyframes.size()), 1);
    QCOMPARE((*partly)[0].keyframes[0].time, sketch.keyframes[0].time);
    QCOMPARE(int((*partly)[1].keyframes.size()), 1);
    QCOMPARE((*partly)[1].keyframes[0].time, 0.5);

    // The first segment fails first; a lifter without examples cannot read any keyframe.
    sketch.segments = {{2}, {0}};
    const Result<std::vector<Query>> first = SketchQuery::queries(sketch, *m_lifter);
    QVERIFY(!first.ok());
    QVERIFY2(first.error().contains(u"segment 1"_qs), qPrintable(first.error()));
    const PoseLifter empty(std::vector<StickPose>{}, std::vector<int>{});
    sketch.segments = {{0, 1}};
    const Result<std::vector<Query>> none = SketchQuery::queries(sketch, empty);
    QVERIFY(!none.ok());
    QVERIFY2(none.error().contains(u"segment 1"_qs), qPrintable(none.error()));
}

// ViewAgreement: three keyframes of a motion drawn from one camera are explained by the motion's
// own poses from one view; the same poses drawn from three cameras are not, though each alone
// lifts as well; poses matched out of order explain the drawings worse; a keyframe the result
// left unmatched costs. SketchQuery hands the agreement to the search as Query::rescore.
void TestLifter::oneViewExplainsTheMotionsOwnPoses()
{
    if (!m_bandai)
        QSKIP("motion data not found: run ../shared/data/unpack.sh or set MOTIONSKETCH_DATA");
    const std::optional<MotionDatabase> &db = m_bandai;
    int motion = 0;
    while (motion < db->motionCount() && db->motion(motion).keyframes.size() < 8)
        ++motion;
    QVERIFY(motion < db->motionCount());
    const DatabaseMotion &m = db->motion(motion);
    const std::vector<int> keyframes = {1, 4, 7};
    const std::vector<double> floors(3, 0.01);
    auto drawings = [&](const std::vector<double> &yaws) {
        std::vector<RecognizedFigure> out;
        for (size_t i = 0; i < keyframes.size(); ++i)
            out.push_back(drawnFigure(
                db->keyframePose(m.firstKeyframe + keyframes[i], m.firstKeyframe + keyframes[0]),
                view(yaws[i], 14)));
        return out;
    };
    SearchResult matched;
    matched.motion = motion;
    for (size_t i = 0; i < keyframes.size(); ++i)
        matched.matches.emplace_back(int(i), m.keyframes[size_t(keyframes[i])]);
    SearchResult reversed = matched;
    for (size_t i = 0; i < keyframes.size(); ++i)
        reversed.matches[i].second = matched.matches[keyframes.size() - 1 - i].second;
    SearchResult partly = matched;
    partly.matches.pop_back();

    const ViewAgreement oneView(drawings({64, 64, 64}), floors);
    const ViewAgreement threeViews(drawings({64, 154, 244}), floors);
    const double one = oneView.cost(*db, matched);
    const double three = threeViews.cost(*db, matched);
    const double backwards = oneView.cost(*db, reversed);
    const double unmatched = oneView.cost(*db, partly);
    qInfo("%s keyframes 1, 4, 7 drawn from yaw 64: %.3f; from yaws 64, 154, 244: %.3f; "
          "matched backwards: %.3f; last unmatched: %.3f (floor units)",
          qPrintable(m.name), one, three, backwards, unmatched);
    // 7.5-degree views: a drawing between two of them keeps a small residual.
    QVERIFY2(one < 0.3, qPrintable(QString::number(one)));
    QVERIFY2(three > 3 * one + 0.5, qPrintable(QString::number(three)));
    QVERIFY2(backwards > one, qPrintable(QString::number(backwards)));
    QVERIFY(unmatched >= ViewAgreement::kUnmatched / floors[2] / 3);

    // Each drawing seen from its own view, the three-camera storyboard is explained as well.
    const double eachOfThree = threeViews.costFromEachView(*db, matched);
    QVERIFY2(eachOfThree < 0.3 && eachOfThree <= three, qPrintable(QString::number(eachOfThree)));
    QVERIFY(oneView.costFromEachView(*db, matched) <= one + 1e-9);

    // Rescoring adds kWeight times the cost: one view's for a storyboard one camera explains,
    // a view each for one that no result explains from one camera (a storyboard that cuts).
    std::vector<SearchResult> results = {matched};
    results[0].cost = 1;
    oneView.rescore(*db, results);
    QCOMPARE(results[0].cost, 1 + ViewAgreement::kWeight * one);
    results[0].cost = 1;
    threeViews.rescore(*db, results);
    QCOMPARE(results[0].cost, 1 + ViewAgreement::kWeight * eachOfThree);
    Sketch sketch;
    for (const RecognizedFigure &figure : drawings({64, 64, 64})) {
        SketchKeyframe keyframe;
        keyframe.time = double(sketch.keyframes.size());
        keyframe.joints = figure.joints;
        sketch.keyframes.push_back(keyframe);
    }
    const PoseLifter lifter(*db);
    const Result<std::vector<Query>> lifted = SketchQuery::queries(sketch, lifter);
    QVERIFY2(lifted.ok(), qPrintable(lifted.error()));
    QVERIFY(bool(lifted->front().rescore));
    SketchQueryOptions alone;
    alone.viewAgreement = false;
    QVERIFY(!SketchQuery::queries(sketch, lifter, alone)->front().rescore);
    alone.viewAgreement = true;
    alone.lift = false;
    QVERIFY(!SketchQuery::queries(sketch, lifter, alone)->front().rescore);
}

// A storyboard of a turn: keyframes of a turning walk drawn from one camera show the figure
// turning from drawing to drawing. The database keeps each keyframe's body heading (it turns
// the way the clip's name says), and the agreement turns the motion's body-frame poses back
// by it, so one view explains the drawings; the same poses drawn as if the figure had kept
// facing one way are explained worse.
void TestLifter::oneViewFollowsTheTurn()
{
    if (!m_bandai)
        QSKIP("motion data not found: run ../shared/data/unpack.sh or set MOTIONSKETCH_DATA");
    const MotionDatabase &db = *m_bandai;
    int turning = -1;
    double turn = 0;
    for (int i = 0; i < db.motionCount() && turning < 0; ++i) {
        const DatabaseMotion &m = db.motion(i);
        if (!m.path.contains(u"walk-turn"_qs) || m.keyframes.size() < 3)
            continue;
        // Unwrapped over the keyframes: a clip may cross the +-180 degree line.
        double total = 0;
        for (size_t k = 1; k < m.keyframes.size(); ++k)
            total += std::remainder(db.keyframeHeading(m.firstKeyframe + int(k)) -
                                        db.keyframeHeading(m.firstKeyframe + int(k) - 1),
                                    2 * kPi);
        if (std::abs(total) > kPi / 3) {
            turning = i;
            turn = total;
        }
    }
    QVERIFY2(turning >= 0, "no walk-turn clip turning more than 60 degrees among the test's files");
    const DatabaseMotion &m = db.motion(turning);
    qInfo("%s turns %.0f degrees over %d keyframes", qPrintable(m.path), turn * 180 / kPi,
          int(m.keyframes.size()));
    // Heading grows as the body turns to its left (x left, z forward).
    QCOMPARE(turn > 0, m.path.contains(u"walk-turn-left"_qs));

    const int n = int(m.keyframes.size());
    const std::vector<int> keyframes = {0, n / 2, n - 1};
    const std::vector<double> floors(3, 0.01);
    auto drawings = [&](bool asSeen) {
        std::vector<RecognizedFigure> out;
        for (int k : keyframes) {
            const int row = m.firstKeyframe + k;
            out.push_back(
                drawnFigure(asSeen ? db.keyframePose(row, m.firstKeyframe) : db.keyframePose(row),
                            view(30, 10)));
        }
        return out;
    };
    SearchResult matched;
    matched.motion = turning;
    for (size_t i = 0; i < keyframes.size(); ++i)
        matched.matches.emplace_back(int(i), m.keyframes[size_t(keyframes[i])]);
    const double scene = ViewAgreement(drawings(true), floors).cost(db, matched);
    const double facingOneWay = ViewAgreement(drawings(false), floors).cost(db, matched);
    qInfo("drawn as the camera saw it: %.3f; as if it had not turned: %.3f (floor units)", scene,
          facingOneWay);
    QVERIFY2(scene < 0.3, qPrintable(QString::number(scene)));
    QVERIFY2(facingOneWay > 3 * scene + 0.5, qPrintable(QString::number(facingOneWay)));
}

// A figure drawn without its legs or an arm is lifted on what is drawn: where its missing
// joints lie changes nothing, the features of the missing limbs are left out (NaN), and the
// drawn ones come back as the pose's own: nearer the truth than half the distance to the
// nearest other example, over the features drawn (poses whose drawn parts are alike are
// not asked to be told apart).
void TestLifter::partialFiguresLiftWhatIsDrawn()
{
    const std::array<S, 4> legs = {S::LeftKnee, S::RightKnee, S::LeftAnkle, S::RightAnkle};
    const std::array<S, 2> rightArm = {S::RightElbow, S::RightWrist};
    // Mean absolute difference over the features a hypothesis draws.
    const auto drawnDistance = [&](const FeatureVector &h, const StickPose &truth) {
        double best = 1e30;
        for (const StickPose &p : {truth, mirrorImage(truth)}) {
            const FeatureVector x = m_normalizer.apply(h), y = m_normalizer.apply(poseFeatures(p));
            double sum = 0;
            int n = 0;
            for (int k = 0; k < kFeatureCount; ++k)
                if (!std::isnan(x[k])) {
                    sum += std::abs(double(x[k]) - double(y[k]));
                    ++n;
                }
            best = std::min(best, sum / std::max(1, n));
        }
        return best;
    };
    int cases = 0, misses = 0;
    QStringList missed;
    for (const bool withoutLegs : {true, false}) {
        for (size_t i = 0; i < m_poses.size(); ++i) {
            for (const double yaw : {0.0, 60.0, 90.0, 200.0}) {
                RecognizedFigure figure = drawnFigure(m_poses[i].pose, view(yaw, 10));
                const auto leaveOut = [&](auto joints) {
                    for (S j : joints)
                        figure.missing[size_t(toIndex(j))] = true;
                };
                withoutLegs ? leaveOut(legs) : leaveOut(rightArm);
                const std::vector<LiftedPose> lifts = m_lifter->lift(figure);
                QVERIFY(!lifts.empty());
                // Missing joints moved far away: the same reading.
                RecognizedFigure moved = figure;
                for (int j = 0; j < kStickJointCount; ++j)
                    if (figure.missing[size_t(j)])
                        moved.joints[size_t(j)] += Vec2(300, -170);
                const std::vector<LiftedPose> again = m_lifter->lift(moved);
                QCOMPARE(again.size(), lifts.size());
                for (size_t h = 0; h < lifts.size(); ++h)
                    QCOMPARE(again[h].residual, lifts[h].residual);
                const FeatureVector &f = lifts.front().features;
                const F left = withoutLegs ? F::LeftKneeAngle : F::LeftElbowAngle;
                const F right = withoutLegs ? F::RightKneeAngle : F::RightElbowAngle;
                QVERIFY(std::isnan(f[size_t(left)]) || std::isnan(f[size_t(right)]));
                QVERIFY(!std::isnan(f[size_t(F::TrunkInclination)]));
                double nearest = 1e30;
                for (size_t k = 0; k < m_poses.size(); ++k)
                    if (k != i) {
                        FeatureVector other = poseFeatures(m_poses[k].pose);
                        for (int n = 0; n < kFeatureCount; ++n)
                            if (std::isnan(f[size_t(n)]))
                                other[size_t(n)] = f[size_t(n)];
                        nearest = std::min(nearest, drawnDistance(other, m_poses[i].pose));
                    }
                if (nearest < 0.02)
                    continue; // what is drawn of it is another pose's too
                ++cases;
                const double d = drawnDistance(f, m_poses[i].pose);
                if (!(d < 0.5 * nearest)) {
                    ++misses;
                    missed << u"%1 without %2 from yaw %3: %4 (allowed %5)"_qs
                                  .arg(QString::fromUtf8(m_poses[i].name))
                                  .arg(withoutLegs ? u"legs"_qs : u"an arm"_qs)
                                  .arg(yaw)
                                  .arg(d, 0, 'f', 3)
                                  .arg(0.5 * nearest, 0, 'f', 3);
                }
            }
        }
    }
    qInfo("%d partial figures lifted, %d not read as their own pose", cases, misses);
    QVERIFY(cases >= 40);
    QVERIFY2(misses <= cases / 20, qPrintable(missed.join(u"\n"_qs)));
}

QTEST_GUILESS_MAIN(TestLifter)
#include "test_lifter.moc"
