// The synthesiser projects body-frame poses exactly and draws them as a hand would: the ink
// stays near the bones, covers them up to the gaps, and varies (order, splitting, merging,
// head styles) in the proportions the style asks for, the same way for the same seed.

#include "sketch/NonFigureSynthesizer.h"
#include "sketch/SketchSynthesizer.h"

#include <Eigen/Geometry>
#include <QTest>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>

using namespace ms;
using S = StickJoint;
using Vec2 = Eigen::Vector2d;

namespace {

constexpr double kPi = std::numbers::pi;

void set(StickPose &p, S joint, double x, double y, double z)
{
    p[toIndex(joint)] = Eigen::Vector3d(x, y, z);
}

// Body frame, body-height units: x the body's left, y up, z forward, pelvis at the origin.
StickPose standing()
{
    StickPose p;
    set(p, S::Pelvis, 0, 0, 0);
    set(p, S::Neck, 0, 0.33, 0);
    set(p, S::Head, 0, 0.45, 0);
    set(p, S::LeftShoulder, 0.1, 0.31, 0);
    set(p, S::RightShoulder, -0.1, 0.31, 0);
    set(p, S::LeftElbow, 0.16, 0.15, 0);
    set(p, S::RightElbow, -0.16, 0.15, 0);
    set(p, S::LeftWrist, 0.21, 0.0, 0.02);
    set(p, S::RightWrist, -0.21, 0.0, 0.02);
    set(p, S::LeftHip, 0.06, -0.02, 0);
    set(p, S::RightHip, -0.06, -0.02, 0);
    set(p, S::LeftKnee, 0.07, -0.27, 0.01);
    set(p, S::RightKnee, -0.07, -0.27, 0.01);
    set(p, S::LeftAnkle, 0.07, -0.52, 0);
    set(p, S::RightAnkle, -0.07, -0.52, 0);
    return p;
}

// Mid-stride: left leg forward, arms swinging the other way.
StickPose walking()
{
    StickPose p = standing();
    set(p, S::LeftKnee, 0.07, -0.26, 0.09);
    set(p, S::LeftAnkle, 0.07, -0.5, 0.15);
    set(p, S::RightKnee, -0.07, -0.27, -0.03);
    set(p, S::RightAnkle, -0.07, -0.49, -0.16);
    set(p, S::LeftElbow, 0.12, 0.17, -0.07);
    set(p, S::LeftWrist, 0.13, 0.03, -0.11);
    set(p, S::RightElbow, -0.12, 0.17, 0.07);
    set(p, S::RightWrist, -0.13, 0.05, 0.15);
    return p;
}

StickPose tPose()
{
    StickPose p = standing();
    set(p, S::LeftElbow, 0.17, 0.32, 0);
    set(p, S::RightElbow, -0.17, 0.32, 0);
    set(p, S::LeftWrist, 0.33, 0.32, 0);
    set(p, S::RightWrist, -0.33, 0.32, 0);
    set(p, S::LeftKnee, 0.07, -0.26, 0);
    set(p, S::RightKnee, -0.07, -0.26, 0);
    return p;
}

SketchCamera view(double yaw, double pitch = 0, double height = 300)
{
    SketchCamera camera;
    camera.yaw = yaw;
    camera.pitch = pitch;
    camera.figureHeight = height;
    return camera;
}

// The benchmark's views: yaw 0-360°, pitch -20..30°, figures of varied size.
SketchCamera randomView(std::mt19937 &random)
{
    std::uniform_real_distribution<double> yaw(0, 2 * kPi), pitch(-20 * kPi / 180, 30 * kPi / 180),
        height(150, 400);
    return view(yaw(random), pitch(random), height(random));
}

Vec2 at(const SketchJoints &j, S joint)
{
    return j[toIndex(joint)];
}

struct Bone
{
    Vec2 a, b;
};

// The lines of a stick figure; the neck line runs from the Neck towards the head centre.
std::vector<Bone> bones(const SketchJoints &j)
{
    return {{at(j, S::Neck), at(j, S::Pelvis)},           {at(j, S::Neck), at(j, S::LeftElbow)},
            {at(j, S::LeftElbow), at(j, S::LeftWrist)},   {at(j, S::Neck), at(j, S::RightElbow)},
            {at(j, S::RightElbow), at(j, S::RightWrist)}, {at(j, S::Pelvis), at(j, S::LeftKnee)},
            {at(j, S::LeftKnee), at(j, S::LeftAnkle)},    {at(j, S::Pelvis), at(j, S::RightKnee)},
            {at(j, S::RightKnee), at(j, S::RightAnkle)},  {at(j, S::Neck), at(j, S::Head)}};
}
enum BoneIndex {
    Trunk,
    LeftUpperArm,
    LeftForearm,
    RightUpperArm,
    RightForearm,
    LeftThigh,
    LeftShin,
    RightThigh,
    RightShin,
    NeckBone
};

// Distance from p to the segment, and where along it (0..1) the closest point lies.
double distanceTo(const Bone &bone, const Vec2 &p, double *along = nullptr)
{
    const Vec2 d = bone.b - bone.a;
    const double t =
        d.squaredNorm() > 0 ? std::clamp((p - bone.a).dot(d) / d.squaredNorm(), 0.0, 1.0) : 0.0;
    if (along)
        *along = t;
    return (bone.a + t * d - p).norm();
}

bool finite(const Vec2 &p)
{
    return std::isfinite(p.x()) && std::isfinite(p.y());
}

DrawingStyle noiseless()
{
    DrawingStyle style;
    style.jitter = style.wobble = style.gap = style.overshoot = 0;
    return style;
}

// Every point is recorded as a pen would: finite, in time order, with a pressure. Returns
// what is wrong, or nothing.
QString malformed(const SynthesisedKeyframe &drawn)
{
    if (drawn.strokes.empty())
        return u"no strokes"_qs;
    for (const Stroke &stroke : drawn.strokes) {
        if (stroke.points.empty())
            return u"an empty stroke"_qs;
        if (stroke.points.front().time != 0)
            return u"a stroke starting at %1 ms"_qs.arg(stroke.points.front().time);
        for (size_t k = 0; k < stroke.points.size(); ++k) {
            const StrokePoint &point = stroke.points[k];
            if (!finite(point.position))
                return u"a point not finite"_qs;
            if (k > 0 && !(point.time > stroke.points[k - 1].time))
                return u"time not increasing"_qs;
            if (!(point.pressure >= 0.3 && point.pressure <= 1))
                return u"pressure %1"_qs.arg(point.pressure);
        }
    }
    return {};
}

} // namespace

class TestSynthesizer : public QObject
{
    Q_OBJECT
private slots:
    void frontAndBackViews();
    void sideView();
    void pitchShortensVerticals();
    void projectionIsARotation();
    void drawReturnsTheProjection();
    void sameSeedSameStrokes();
    void strokesAreRecordedLikeAPen();
    void inkStaysNearTheBones();
    void inkCoversTheBones();
    void handIsImperfect();
    void headStylesFollowTheirWeights();
    void limbsAreSplitAndMerged();
    void strokeCountsVary();
    void degeneratePosesStillDraw();
    void secondHandHasHabitsOfItsOwn();
    void nonFiguresAreDrawnAsAsked();
};

void TestSynthesizer::frontAndBackViews()
{
    const SketchCamera front = view(0);
    const SketchJoints j = SketchSynthesizer::project(standing(), front);
    // Facing the viewer, the figure's left is on the viewer's right.
    QVERIFY(at(j, S::LeftWrist).x() > at(j, S::RightWrist).x());
    QVERIFY(at(j, S::LeftAnkle).x() > at(j, S::RightAnkle).x());
    QVERIFY((at(j, S::Pelvis) - front.center).norm() < 1e-9);
    QVERIFY(at(j, S::Head).y() < at(j, S::Neck).y() && at(j, S::Neck).y() < at(j, S::Pelvis).y());
    QVERIFY(at(j, S::LeftAnkle).y() > at(j, S::Pelvis).y());
    // A stick figure has no shoulder or hip width.
    QCOMPARE(at(j, S::LeftShoulder), at(j, S::Neck));
    QCOMPARE(at(j, S::RightShoulder), at(j, S::Neck));
    QCOMPARE(at(j, S::LeftHip), at(j, S::Pelvis));
    QCOMPARE(at(j, S::RightHip), at(j, S::Pelvis));

    const SketchJoints back = SketchSynthesizer::project(standing(), view(kPi));
    QVERIFY(at(back, S::LeftWrist).x() < at(back, S::RightWrist).x());
    QVERIFY(at(back, S::LeftAnkle).x() < at(back, S::RightAnkle).x());
    QVERIFY(std::abs(at(back, S::Head).y() - at(j, S::Head).y()) < 1e-9);

    // figureHeight pixels per body height: the drawn head's centre (kDrawnHeadDistance above
    // the neck at 0.33) to the ankles (-0.52), wrists 0.66 apart.
    const SketchCamera big = view(0, 0, 400);
    const SketchJoints t = SketchSynthesizer::project(tPose(), big);
    QVERIFY(std::abs(at(t, S::LeftAnkle).y() - at(t, S::Head).y() - 0.94 * 400) < 1e-9);
    QVERIFY(std::abs(at(t, S::LeftWrist).x() - at(t, S::RightWrist).x() - 0.66 * 400) < 1e-9);
    QVERIFY((at(t, S::Pelvis) - big.center).norm() < 1e-9);
}

void TestSynthesizer::sideView()
{
    // From the figure's left side the two legs of a standing pose overlap.
    const SketchJoints side = SketchSynthesizer::project(standing(), view(kPi / 2));
    QVERIFY(std::abs(at(side, S::LeftAnkle).x() - at(side, S::RightAnkle).x()) < 0.01 * 300);
    QVERIFY(std::abs(at(side, S::LeftKnee).x() - at(side, S::RightKnee).x()) < 0.01 * 300);
    // The figure faces the viewer's left from its left side: the forward (left) foot of a
    // walking pose is further left on the canvas; from its right side, further right.
    const SketchJoints left = SketchSynthesizer::project(walking(), view(kPi / 2));
    QVERIFY(at(left, S::LeftAnkle).x() < at(left, S::RightAnkle).x() - 0.2 * 300);
    const SketchJoints right = SketchSynthesizer::project(walking(), view(-kPi / 2));
    QVERIFY(at(right, S::LeftAnkle).x() > at(right, S::RightAnkle).x() + 0.2 * 300);
    // A T-pose's arms point straight at and away from the camera.
    const SketchJoints t = SketchSynthesizer::project(tPose(), view(kPi / 2));
    QVERIFY(std::abs(at(t, S::LeftWrist).x() - at(t, S::Neck).x()) < 1e-9);
    QVERIFY(std::abs(at(t, S::RightWrist).x() - at(t, S::Neck).x()) < 1e-9);
}

void TestSynthesizer::pitchShortensVerticals()
{
    const auto span = [](double pitch) {
        const SketchJoints j = SketchSynthesizer::project(tPose(), view(0, pitch));
        return at(j, S::LeftAnkle).y() - at(j, S::Head).y();
    };
    QVERIFY(std::abs(span(0) - 0.94 * 300) < 1e-9);
    QVERIFY(std::abs(span(0.4) - std::cos(0.4) * 0.94 * 300) < 1e-9);
    QVERIFY(span(0.4) < span(0.2) && span(0.2) < span(0));
    QVERIFY(span(-0.3) < span(0));
    // Seen from above, what is in front of the figure (nearer the viewer) drops on the canvas.
    const SketchJoints level = SketchSynthesizer::project(walking(), view(0));
    const SketchJoints above = SketchSynthesizer::project(walking(), view(0, 0.4));
    QVERIFY(at(above, S::RightWrist).y() - at(level, S::RightWrist).y() > 0.1 * 300 * 0.39);
    QVERIFY(at(above, S::Head).y() > at(level, S::Head).y());
    QVERIFY(std::abs(at(above, S::LeftWrist).x() - at(level, S::LeftWrist).x()) < 1e-9);
}

void TestSynthesizer::projectionIsARotation()
{
    // Independently: turn the body so the camera direction becomes +z (yaw about y, then pitch
    // about x), then drop z; canvas y points down.
    std::mt19937 random(5);
    std::uniform_real_distribution<double> coordinate(-0.5, 0.5);
    for (int trial = 0; trial < 50; ++trial) {
        StickPose pose;
        for (auto &joint : pose)
            joint = {coordinate(random), coordinate(random), coordinate(random)};
        pose[toIndex(S::Pelvis)] = Eigen::Vector3d::Zero();
        const SketchCamera camera = randomView(random);
        const Eigen::Matrix3d rotation =
            (Eigen::AngleAxisd(camera.pitch, Eigen::Vector3d::UnitX()) *
             Eigen::AngleAxisd(-camera.yaw, Eigen::Vector3d::UnitY()))
                .toRotationMatrix();
        const SketchJoints j = SketchSynthesizer::project(pose, camera);
        for (S joint : {S::Head, S::Neck, S::Pelvis, S::LeftElbow, S::RightWrist, S::LeftKnee,
                        S::RightAnkle}) {
            // The head is drawn as a circle on the neck: its centre, not the rig's joint.
            const Eigen::Vector3d neck = pose[toIndex(S::Neck)];
            const Eigen::Vector3d p =
                joint == S::Head
                    ? Eigen::Vector3d(neck + (pose[toIndex(S::Head)] - neck).normalized() *
                                                 kDrawnHeadDistance)
                    : pose[toIndex(joint)];
            const Eigen::Vector3d c = rotation * p;
            const Vec2 expected = camera.center + camera.figureHeight * Vec2(c.x(), -c.y());
            QVERIFY2((at(j, joint) - expected).norm() < 1e-9, qPrintable(stickJointName(joint)));
        }
    }
    // The pelvis lands on the centre even when the pose is not centred on it.
    StickPose shifted = standing();
    for (auto &joint : shifted)
        joint += Eigen::Vector3d(0.3, -0.2, 0.1);
    const SketchCamera camera = view(1, 0.2);
    QVERIFY((at(SketchSynthesizer::project(shifted, camera), S::Pelvis) - camera.center).norm() <
            1e-9);
}

void TestSynthesizer::drawReturnsTheProjection()
{
    SketchSynthesizer synthesizer(1);
    std::mt19937 random(2);
    for (int k = 0; k < 20; ++k) {
        const SketchCamera camera = randomView(random);
        const SynthesisedKeyframe drawn = synthesizer.draw(walking(), camera);
        const SketchJoints expected = SketchSynthesizer::project(walking(), camera);
        for (int i = 0; i < kStickJointCount; ++i)
            QCOMPARE(drawn.joints[static_cast<size_t>(i)], expected[static_cast<size_t>(i)]);
    }
}

void TestSynthesizer::sameSeedSameStrokes()
{
    const auto drawThree = [](quint32 seed) {
        SketchSynthesizer synthesizer(seed);
        std::vector<SynthesisedKeyframe> out;
        for (double yaw : {0.0, 1.0, 2.5})
            out.push_back(synthesizer.draw(walking(), view(yaw, 0.2)));
        return out;
    };
    const auto same = [](const std::vector<SynthesisedKeyframe> &a,
                         const std::vector<SynthesisedKeyframe> &b) {
        for (size_t k = 0; k < a.size(); ++k) {
            if (a[k].head != b[k].head || a[k].strokes.size() != b[k].strokes.size())
                return false;
            for (size_t s = 0; s < a[k].strokes.size(); ++s) {
                const auto &p = a[k].strokes[s].points, &q = b[k].strokes[s].points;
                if (p.size() != q.size())
                    return false;
                for (size_t i = 0; i < p.size(); ++i)
                    if (p[i].position != q[i].position || p[i].time != q[i].time ||
                        p[i].pressure != q[i].pressure)
                        return false;
            }
        }
        return true;
    };
    QVERIFY(same(drawThree(42), drawThree(42)));
    QVERIFY(!same(drawThree(42), drawThree(43)));
    // Successive draws of one synthesiser differ too.
    SketchSynthesizer synthesizer(9);
    const SynthesisedKeyframe first = synthesizer.draw(walking(), view(0));
    const SynthesisedKeyframe second = synthesizer.draw(walking(), view(0));
    QVERIFY(!same({first}, {second}));
}

void TestSynthesizer::strokesAreRecordedLikeAPen()
{
    const DrawingStyle style;
    SketchSynthesizer synthesizer(3, style);
    std::mt19937 random(4);
    double spacing = 0, length = 0, duration = 0;
    int gaps = 0;
    for (int k = 0; k < 200; ++k) {
        const SynthesisedKeyframe drawn =
            synthesizer.draw(k % 2 ? walking() : standing(), randomView(random));
        const QString why = malformed(drawn);
        QVERIFY2(why.isEmpty(), qPrintable(why));
        for (const Stroke &stroke : drawn.strokes) {
            double strokeLength = 0;
            for (size_t i = 1; i < stroke.points.size(); ++i)
                strokeLength += (stroke.points[i].position - stroke.points[i - 1].position).norm();
            if (strokeLength < 30)
                continue;
            length += strokeLength;
            duration += stroke.points.back().time;
            gaps += static_cast<int>(stroke.points.size()) - 1;
            QVERIFY(stroke.pen == Pen::Body);
        }
    }
    spacing = length / gaps;
    const double speed = length / duration * 1000; // px/s
    QVERIFY2(spacing > 0.8 * style.pointSpacing && spacing < 1.6 * style.pointSpacing,
             qPrintable(QString::number(spacing)));
    QVERIFY2(speed > 300 && speed < 800, qPrintable(QString::number(speed)));
}

void TestSynthesizer::inkStaysNearTheBones()
{
    const DrawingStyle style;
    SketchSynthesizer synthesizer(11, style);
    std::mt19937 random(12);
    double worst = 0;
    for (const StickPose &pose : {standing(), walking(), tPose()}) {
        for (int k = 0; k < 200; ++k) {
            const SketchCamera camera = randomView(random);
            const double h = camera.figureHeight;
            const SynthesisedKeyframe drawn = synthesizer.draw(pose, camera);
            const std::vector<Bone> lines = bones(drawn.joints);
            const double lineTolerance = (style.wobble + style.jitter + style.overshoot) * h + 1;
            const double headRadius =
                0.06 * 1.15 * 1.15 * h + (style.wobble + style.jitter) * h + 1;
            for (const Stroke &stroke : drawn.strokes) {
                for (const StrokePoint &point : stroke.points) {
                    double nearest = (point.position - at(drawn.joints, S::Head)).norm() -
                                     headRadius + lineTolerance;
                    for (const Bone &bone : lines)
                        nearest = std::min(nearest, distanceTo(bone, point.position));
                    worst = std::max(worst, nearest / lineTolerance);
                    QVERIFY2(nearest <= lineTolerance,
                             qPrintable(u"%1 px off the figure"_qs.arg(nearest)));
                }
            }
        }
    }
    qInfo("worst point at %.2f of the tolerance", worst);
}

void TestSynthesizer::inkCoversTheBones()
{
    const DrawingStyle style;
    SketchSynthesizer synthesizer(21, style);
    std::mt19937 random(22);
    for (const StickPose &pose : {standing(), walking(), tPose()}) {
        for (int k = 0; k < 150; ++k) {
            const SketchCamera camera = randomView(random);
            const double h = camera.figureHeight;
            const SynthesisedKeyframe drawn = synthesizer.draw(pose, camera);
            const double reach = (style.wobble + style.jitter) * h + 0.8 * style.pointSpacing + 1;
            const double gap = style.gap * h + style.jitter * h + 1;
            const std::vector<Bone> lines = bones(drawn.joints);
            for (int b = 0; b < NeckBone; ++b) { // the neck line's length depends on the head
                const Bone &bone = lines[static_cast<size_t>(b)];
                const double length = (bone.b - bone.a).norm();
                if (length < 2 * gap + 2)
                    continue;
                const Vec2 direction = (bone.b - bone.a) / length;
                for (double s = gap; s <= length - gap; s += 2) {
                    const Vec2 q = bone.a + s * direction;
                    double nearest = 1e9;
                    for (const Stroke &stroke : drawn.strokes)
                        for (const StrokePoint &point : stroke.points)
                            nearest = std::min(nearest, (point.position - q).norm());
                    QVERIFY2(nearest <= reach,
                             qPrintable(u"bone %1 bare for %2 px at %3 of %4 px"_qs.arg(b)
                                            .arg(nearest)
                                            .arg(s)
                                            .arg(length)));
                }
            }
        }
    }
}

void TestSynthesizer::handIsImperfect()
{
    // The ink is not a tracing of the bones: it wobbles off them and stroke ends miss joints.
    const DrawingStyle style;
    SketchSynthesizer synthesizer(31, style);
    const SketchCamera camera = view(0);
    const double h = camera.figureHeight;
    int points = 0, offLine = 0;
    double missedJoint = 0;
    for (int k = 0; k < 50; ++k) {
        const SynthesisedKeyframe drawn = synthesizer.draw(tPose(), camera);
        const std::vector<Bone> lines = bones(drawn.joints);
        for (const Stroke &stroke : drawn.strokes) {
            for (const StrokePoint &point : stroke.points) {
                double nearest = 1e9;
                for (const Bone &bone : lines)
                    nearest = std::min(nearest, distanceTo(bone, point.position));
                ++points;
                offLine += nearest > 1;
            }
            for (const StrokePoint &end : {stroke.points.front(), stroke.points.back()}) {
                if ((end.position - at(drawn.joints, S::Head)).norm() < 0.1 * h)
                    continue; // head strokes end anywhere
                double nearest = 1e9;
                for (const Vec2 &joint : drawn.joints)
                    nearest = std::min(nearest, (end.position - joint).norm());
                missedJoint = std::max(missedJoint, nearest);
            }
        }
    }
    QVERIFY2(offLine > points / 10, qPrintable(u"%1 of %2"_qs.arg(offLine).arg(points)));
    QVERIFY(missedJoint > 0.5 * style.gap * h);
}

void TestSynthesizer::headStylesFollowTheirWeights()
{
    DrawingStyle style;
    style.headStyles = {0.4, 0.3, 0.2, 0.1};
    SketchSynthesizer synthesizer(41, style);
    const SketchCamera camera = view(0);
    const double h = camera.figureHeight, r = 0.06 * h;
    const int draws = 1000;
    std::array<int, 4> counts{};
    for (int k = 0; k < draws; ++k) {
        const SynthesisedKeyframe drawn = synthesizer.draw(tPose(), camera);
        ++counts[static_cast<size_t>(drawn.head)];
        // The head stroke: the longest that lies around the head centre.
        const Vec2 center = at(drawn.joints, S::Head);
        const Stroke *headStroke = nullptr;
        for (const Stroke &stroke : drawn.strokes) {
            const bool around =
                std::all_of(stroke.points.begin(), stroke.points.end(), [&](const StrokePoint &p) {
                    return (p.position - center).norm() < 0.1 * h;
                });
            if (around && (!headStroke || stroke.points.size() > headStroke->points.size()))
                headStroke = &stroke;
        }
        if (drawn.head == HeadStyle::None) {
            QVERIFY(!headStroke);
            continue;
        }
        QVERIFY(headStroke);
        // How far round the centre it turns, and how near it comes.
        double turned = 0, innermost = 1e9;
        for (size_t i = 0; i < headStroke->points.size(); ++i) {
            const Vec2 d = headStroke->points[i].position - center;
            innermost = std::min(innermost, d.norm());
            if (i > 0) {
                const Vec2 e = headStroke->points[i - 1].position - center;
                turned += std::atan2(e.x() * d.y() - e.y() * d.x(), e.dot(d));
            }
        }
        const double degrees = std::abs(turned) * 180 / kPi;
        switch (drawn.head) {
        case HeadStyle::Circle: // a full turn and a little overlap
            QVERIFY2(degrees > 355 && degrees < 420 && innermost > 0.5 * r,
                     qPrintable(QString::number(degrees)));
            break;
        case HeadStyle::OpenLoop:
            QVERIFY2(degrees > 265 && degrees < 335 && innermost > 0.5 * r,
                     qPrintable(QString::number(degrees)));
            break;
        case HeadStyle::Scribble:
            QVERIFY(innermost < 0.4 * r);
            break;
        case HeadStyle::None:
            break;
        }
    }
    for (size_t s = 0; s < 4; ++s) {
        const double frequency = static_cast<double>(counts[s]) / draws;
        QVERIFY2(std::abs(frequency - style.headStyles[s]) < 0.06,
                 qPrintable(u"style %1: %2"_qs.arg(s).arg(frequency)));
    }
    // Zero weights are never drawn.
    style.headStyles = {0, 1, 0, 0};
    SketchSynthesizer loops(42, style);
    for (int k = 0; k < 50; ++k)
        QVERIFY(loops.draw(tPose(), camera).head == HeadStyle::OpenLoop);
}

void TestSynthesizer::limbsAreSplitAndMerged()
{
    // Without noise every point lies on a bone, so each stroke's bones can be read off.
    const DrawingStyle style = noiseless();
    SketchSynthesizer synthesizer(51, style);
    const SketchCamera camera = view(0);
    const int draws = 1000;
    int armsMerged = 0, legsMerged = 0, trunkAndLeg = 0, trunkAndNeck = 0, armSplit = 0,
        legSplit = 0, armWhole = 0, legWhole = 0;
    for (int k = 0; k < draws; ++k) {
        const SynthesisedKeyframe drawn = synthesizer.draw(tPose(), camera);
        const std::vector<Bone> lines = bones(drawn.joints);
        const Vec2 head = at(drawn.joints, S::Head);
        bool arms = false, legs = false, trunkLeg = false, trunkNeck = false;
        int splits = 0;
        for (const Stroke &stroke : drawn.strokes) {
            if ((stroke.points.front().position - head).norm() < 0.1 * 300 &&
                (stroke.points[stroke.points.size() / 2].position - head).norm() < 0.1 * 300)
                continue; // the head
            std::set<int> covered;
            for (const StrokePoint &point : stroke.points) {
                bool onBone = false;
                for (size_t b = 0; b < lines.size(); ++b) {
                    double along = 0;
                    const double d = distanceTo(lines[b], point.position, &along);
                    onBone = onBone || d < 1e-6;
                    const double upTo = b == NeckBone ? 0.35 : 0.85;
                    if (d < 1e-6 && along > 0.1 && along < upTo)
                        covered.insert(static_cast<int>(b));
                }
                QVERIFY(onBone);
            }
            // A stroke through a joint bends there exactly.
            const auto passes = [&](S joint) {
                double nearest = 1e9;
                for (const StrokePoint &point : stroke.points)
                    nearest = std::min(nearest, (point.position - at(drawn.joints, joint)).norm());
                return nearest < 1e-6;
            };
            const auto has = [&](int b) { return covered.count(b) > 0; };
            if (has(LeftUpperArm) && has(RightUpperArm)) {
                arms = true;
                QVERIFY(passes(S::LeftElbow) && passes(S::Neck) && passes(S::RightElbow));
            }
            if (has(LeftThigh) && has(RightThigh)) {
                legs = true;
                QVERIFY(passes(S::LeftKnee) && passes(S::Pelvis) && passes(S::RightKnee));
            }
            if (has(Trunk) && (has(LeftThigh) || has(RightThigh))) {
                trunkLeg = true;
                QVERIFY(passes(S::Pelvis));
            }
            if (has(Trunk) && has(NeckBone)) {
                trunkNeck = true;
                QVERIFY(passes(S::Neck));
            }
            for (auto [upper, lower] :
                 {std::pair{LeftUpperArm, LeftForearm}, std::pair{RightUpperArm, RightForearm}}) {
                armSplit += has(lower) && !has(upper);
                splits += has(lower) && !has(upper);
                armWhole += has(lower) && has(upper) && covered.size() == 2;
            }
            for (auto [upper, lower] :
                 {std::pair{LeftThigh, LeftShin}, std::pair{RightThigh, RightShin}}) {
                legSplit += has(lower) && !has(upper);
                splits += has(lower) && !has(upper);
                legWhole += has(lower) && has(upper) && covered.size() == 2;
            }
        }
        // What the synthesiser says it drew (bench_sketch's table per drawing style) is what
        // its strokes show.
        QCOMPARE(drawn.armsAsOneLine, arms);
        QCOMPARE(drawn.legsAsOneStroke, legs);
        QCOMPARE(drawn.trunkWithLeg, trunkLeg);
        QCOMPARE(drawn.neckWithTrunk, trunkNeck);
        // Every stroke is accounted for: arms, legs and trunk, the limbs' second halves, a neck
        // line of its own, the head.
        const int strokes = (arms ? 1 : 2) + (legs || trunkLeg ? 2 : 3) + splits +
                            (drawn.neckLine && !drawn.neckWithTrunk) +
                            (drawn.head != HeadStyle::None);
        QCOMPARE(int(drawn.strokes.size()), strokes);
        QCOMPARE(drawn.limbsInTwoStrokes, splits);
        armsMerged += arms;
        legsMerged += legs;
        trunkAndLeg += trunkLeg;
        trunkAndNeck += trunkNeck;
    }
    const auto near = [&](int count, double expected) {
        return std::abs(static_cast<double>(count) / draws - expected) < 0.06;
    };
    const double merge = style.mergeChance, split = style.splitChance;
    QVERIFY2(near(armsMerged, merge), qPrintable(QString::number(armsMerged)));
    QVERIFY2(near(legsMerged, merge), qPrintable(QString::number(legsMerged)));
    QVERIFY2(near(trunkAndLeg, (1 - merge) * merge), qPrintable(QString::number(trunkAndLeg)));
    QVERIFY2(near(trunkAndNeck, merge * (1 - style.headStyles[3])),
             qPrintable(QString::number(trunkAndNeck)));
    // Per limb drawn on its own: split, or whole in one stroke.
    QVERIFY2(near(armSplit, 2 * (1 - merge) * split), qPrintable(QString::number(armSplit)));
    QVERIFY2(near(legSplit, 2 * (1 - merge) * split), qPrintable(QString::number(legSplit)));
    QVERIFY(armWhole > 0 && legWhole > 0);
}

void TestSynthesizer::strokeCountsVary()
{
    SketchSynthesizer synthesizer(61);
    std::mt19937 random(62);
    int fewest = 1000, most = 0;
    std::set<size_t> seen;
    for (int k = 0; k < 500; ++k) {
        const size_t count = synthesizer.draw(walking(), randomView(random)).strokes.size();
        fewest = std::min(fewest, static_cast<int>(count));
        most = std::max(most, static_cast<int>(count));
        seen.insert(count);
    }
    qInfo("stroke counts %d..%d", fewest, most);
    QVERIFY(fewest <= 5);
    QVERIFY(most >= 10);
    QVERIFY(seen.size() >= 6);
}

void TestSynthesizer::degeneratePosesStillDraw()
{
    StickPose point;
    point.fill(Eigen::Vector3d::Zero());
    // The left arm points straight at a front camera; the right leg at a side camera.
    StickPose reaching = standing();
    const Eigen::Vector3d neck = reaching[toIndex(S::Neck)];
    reaching[toIndex(S::LeftElbow)] = neck + Eigen::Vector3d(0, 0, 0.15);
    reaching[toIndex(S::LeftWrist)] = neck + Eigen::Vector3d(0, 0, 0.3);
    reaching[toIndex(S::RightKnee)] = Eigen::Vector3d(0.25, 0, 0);
    reaching[toIndex(S::RightAnkle)] = Eigen::Vector3d(0.5, 0, 0);

    const DrawingStyle style;
    SketchSynthesizer synthesizer(71, style);
    for (const StickPose &pose : {point, reaching}) {
        for (const SketchCamera &camera : {view(0), view(kPi / 2), view(0.7, 0.4)}) {
            for (int k = 0; k < 100; ++k) {
                const SynthesisedKeyframe drawn = synthesizer.draw(pose, camera);
                const QString why = malformed(drawn);
                QVERIFY2(why.isEmpty(), qPrintable(why));
                QVERIFY(drawn.strokes.size() >= 3);
                const double h = camera.figureHeight;
                const double tolerance = 0.06 * 1.15 * 1.15 * h +
                                         (style.wobble + style.jitter + style.overshoot) * h + 1;
                for (const Stroke &stroke : drawn.strokes) {
                    for (const StrokePoint &p : stroke.points) {
                        double nearest = (p.position - at(drawn.joints, S::Head)).norm();
                        for (const Bone &bone : bones(drawn.joints))
                            nearest = std::min(nearest, distanceTo(bone, p.position));
                        QVERIFY(nearest <= tolerance);
                    }
                }
            }
        }
    }
    // A figure of no size at all is a few dots.
    SketchSynthesizer tiny(72);
    const SynthesisedKeyframe dots = tiny.draw(point, view(0, 0, 0));
    const QString why = malformed(dots);
    QVERIFY2(why.isEmpty(), qPrintable(why));
}

// The second family draws smaller and off-centre figures, in perspective and with its own
// proportions, every bone apart or retraced more often than the default hand; the joints it
// reports are still the ones its ink goes through.
void TestSynthesizer::secondHandHasHabitsOfItsOwn()
{
    const DrawingStyle style = DrawingStyle::secondHand();
    SketchSynthesizer second(31, style), usual(31);
    std::mt19937 random(32);
    int smaller = 0, reshaped = 0, moreStrokes = 0, drawings = 0;
    for (const StickPose &pose : {standing(), walking(), tPose()}) {
        for (int k = 0; k < 100; ++k, ++drawings) {
            const SketchCamera camera = randomView(random);
            const SynthesisedKeyframe drawn = second.draw(pose, camera);
            const SynthesisedKeyframe plain = usual.draw(pose, camera);
            QVERIFY2(malformed(drawn).isEmpty(), qPrintable(malformed(drawn)));
            QVERIFY(drawn.figureHeight <= camera.figureHeight + 1e-9 &&
                    drawn.figureHeight >= style.smallest * camera.figureHeight - 1e-9);
            smaller += drawn.figureHeight < 0.8 * camera.figureHeight;
            moreStrokes += drawn.strokes.size() > plain.strokes.size();
            // Against the same view scaled and moved to the drawn size and place, the
            // figure's shape differs (perspective, proportions).
            const SketchJoints flat = SketchSynthesizer::project(pose, camera);
            const double scale = drawn.figureHeight / camera.figureHeight;
            double off = 0;
            for (int j = 0; j < kStickJointCount; ++j)
                off = std::max(off, ((drawn.joints[size_t(j)] - at(drawn.joints, S::Pelvis)) -
                                     scale * (flat[size_t(j)] - at(flat, S::Pelvis)))
                                        .norm());
            reshaped += off > 0.03 * drawn.figureHeight;
            // Every joint but the head (the centre of whatever head is drawn) has ink near it.
            const double h = drawn.figureHeight;
            const double reach =
                (style.gap + style.overshoot + style.wobble + style.jitter) * h + 2;
            for (int j = 0; j < kStickJointCount; ++j) {
                if (j == toIndex(S::Head))
                    continue;
                double nearest = 1e9;
                for (const Stroke &stroke : drawn.strokes)
                    for (const StrokePoint &point : stroke.points)
                        nearest =
                            std::min(nearest, (point.position - drawn.joints[size_t(j)]).norm());
                QVERIFY2(nearest <= reach,
                         qPrintable(u"joint %1 is %2 px from the ink"_qs.arg(j).arg(nearest)));
            }
        }
    }
    qInfo("of %d drawings: %d drawn under 0.8 of the camera's height, %d reshaped, %d with more "
          "strokes than the default hand's",
          drawings, smaller, reshaped, moreStrokes);
    QVERIFY(smaller > drawings / 4 && reshaped > drawings / 2 && moreStrokes > drawings / 5);
}

// Every kind of drawing that is not a whole figure is drawn like a pen draws; a figure drawn
// without limbs has no ink where they would be and keeps the rest.
void TestSynthesizer::nonFiguresAreDrawnAsAsked()
{
    using Kind = NonFigureSynthesizer::Kind;
    std::mt19937 random(41);
    for (int kind = 0; kind < NonFigureSynthesizer::kKinds; ++kind)
        for (int k = 0; k < 20; ++k) {
            const SketchCamera camera = randomView(random);
            NonFigureSynthesizer drawer(quint32(100 * kind + k));
            SynthesisedKeyframe drawn;
            drawn.strokes = drawer.draw(Kind(kind), tPose(), standing(), camera);
            QVERIFY2(malformed(drawn).isEmpty(), qPrintable(NonFigureSynthesizer::name(Kind(kind)) +
                                                            u": "_qs + malformed(drawn)));
            for (const Stroke &stroke : drawn.strokes)
                for (const StrokePoint &p : stroke.points)
                    QVERIFY((p.position - camera.center).norm() < camera.figureHeight);
        }
    // A T-pose drawn from the front without its legs, or without its left arm.
    const SketchCamera front = view(0, 0, 300);
    const SketchJoints joints = SketchSynthesizer::project(tPose(), front);
    auto inkNear = [](const std::vector<Stroke> &strokes, const Vec2 &at, double within) {
        for (const Stroke &stroke : strokes)
            for (const StrokePoint &p : stroke.points)
                if ((p.position - at).norm() < within)
                    return true;
        return false;
    };
    for (quint32 seed = 1; seed <= 20; ++seed) {
        const std::vector<Stroke> noLegs =
            NonFigureSynthesizer(seed).draw(Kind::NoLegs, tPose(), tPose(), front);
        QVERIFY(!inkNear(noLegs, at(joints, S::LeftAnkle), 40));
        QVERIFY(!inkNear(noLegs, at(joints, S::RightKnee), 30));
        QVERIFY(inkNear(noLegs, at(joints, S::LeftWrist), 15));
        const std::vector<Stroke> noLeftArm =
            NonFigureSynthesizer(seed).draw(Kind::NoLeftArm, tPose(), tPose(), front);
        QVERIFY(!inkNear(noLeftArm, at(joints, S::LeftWrist), 40));
        QVERIFY(inkNear(noLeftArm, at(joints, S::RightWrist), 15));
        QVERIFY(inkNear(noLeftArm, at(joints, S::LeftAnkle), 15));
    }
}

QTEST_GUILESS_MAIN(TestSynthesizer)
#include "test_synthesizer.moc"
