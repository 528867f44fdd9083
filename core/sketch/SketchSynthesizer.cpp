#include "sketch/SketchSynthesizer.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace ms {

namespace {

using Vec2 = Eigen::Vector2d;
using S = StickJoint;

constexpr double kPi = std::numbers::pi;
// Of the figure height. Stick figures get a head a little larger than a real one.
constexpr double kHeadRadius = 0.06;
// Lines shorter than this (pixels) have no direction a pen could follow: they become dots.
constexpr double kDotLength = 0.5;
// Vertices closer than this are one: a zero-length bone inside a stroke has no direction.
constexpr double kSameVertex = 0.25;
// A line this long (of the figure height) wobbles fully; shorter ones proportionally less,
// or a tiny forearm seen end-on would be all wobble.
constexpr double kFullWobbleLength = 0.15;
// Bounds the work a pathological camera (a huge figureHeight) can cause.
constexpr int kMaxSamplesPerLine = 20000;

// A line the hand means to draw through joint positions, before its imperfections.
struct PlannedLine
{
    std::vector<Vec2> vertices;
    // Whether another stroke meets the first / last vertex: there the pen stops short or runs
    // past. An extremity (wrist, ankle) has nothing to aim at but itself.
    bool joinsAtStart = true;
    bool joinsAtEnd = true;

    void reverse()
    {
        std::reverse(vertices.begin(), vertices.end());
        std::swap(joinsAtStart, joinsAtEnd);
    }
};

struct Sample
{
    Vec2 position;
    double time; // ms
};

// The drawing hand: turns intended lines and curves into recorded pen strokes.
class Hand
{
public:
    Hand(std::mt19937 &random, const DrawingStyle &style, double figureHeight)
        : m_random(random), m_style(style), m_height(std::abs(figureHeight)),
          m_spacing(std::max(0.5, style.pointSpacing))
    {
    }

    double uniform(double lo = 0, double hi = 1)
    {
        return SketchSynthesizer::uniform(m_random, lo, hi);
    }
    bool chance(double p) { return uniform() < p; }
    int index(int n) { return std::min(n - 1, static_cast<int>(uniform() * n)); }
    double gaussian()
    {
        const double u = 1.0 - uniform(); // (0, 1]: the log stays finite
        return std::sqrt(-2.0 * std::log(u)) * std::cos(2 * kPi * uniform());
    }
    template <typename T> void shuffle(std::vector<T> &items)
    {
        for (int i = static_cast<int>(items.size()) - 1; i > 0; --i)
            std::swap(items[static_cast<size_t>(i)], items[static_cast<size_t>(index(i + 1))]);
    }

    Stroke line(const PlannedLine &plan)
    {
        std::vector<Vec2> points;
        for (const Vec2 &v : plan.vertices)
            if (points.empty() || (v - points.back()).norm() > kSameVertex)
                points.push_back(v);
        // A collapsed last bone still ends where it was meant to.
        if (points.size() > 1 && (plan.vertices.back() - points.back()).norm() > 0)
            points.back() = plan.vertices.back();
        double length = 0;
        for (size_t i = 1; i < points.size(); ++i)
            length += (points[i] - points[i - 1]).norm();
        if (points.size() < 2 || length < kDotLength)
            return dot(plan.vertices.front());

        // Where strokes meet, the pen stops short of the joint or runs past it. The gap never
        // eats more than a third of the bone, so a short bone keeps some ink.
        const auto adjustEnd = [&](Vec2 &end, const Vec2 &next) {
            const double boneLength = (next - end).norm();
            const Vec2 inward = (next - end) / boneLength;
            if (chance(0.5))
                end += inward * std::min(uniform() * m_style.gap * m_height, boneLength / 3);
            else
                end -= inward * uniform() * m_style.overshoot * m_height;
        };
        const Vec2 second = points[1], secondLast = points[points.size() - 2];
        if (plan.joinsAtStart)
            adjustEnd(points.front(), second);
        if (plan.joinsAtEnd)
            adjustEnd(points.back(), secondLast);
        return finish(trace(points));
    }

    Stroke circle(const Vec2 &center, double radius, double sweep, double stretch = 1)
    {
        const double start = uniform(0, 2 * kPi), turn = chance(0.5) ? 1 : -1;
        // A hand-drawn circle is a little oval, and does not come back to its own radius.
        const double oval = uniform(0, 0.07), ovalAngle = uniform(0, kPi);
        const double spiral = uniform(-0.06, 0.06);
        const double arc = radius * sweep;
        const int count =
            std::clamp(static_cast<int>(std::lround(arc / m_spacing)), 8, kMaxSamplesPerLine);
        const double duration = std::max(arc / speed(), 30.0), evenness = uniform(0.45, 0.75);
        std::vector<Sample> samples;
        for (int k = 0; k <= count; ++k) {
            const double t = static_cast<double>(k) / count, s = ease(t, evenness);
            const double angle = start + turn * sweep * s;
            const double r = radius * (1 + oval * std::cos(2 * (angle - ovalAngle)) + spiral * s);
            samples.push_back(
                {center + r * Vec2(std::cos(angle), stretch * std::sin(angle)), duration * t});
        }
        return finish(samples);
    }

    // Back-and-forth passes across the head disc, as one fills a head in.
    Stroke scribble(const Vec2 &center, double radius)
    {
        const double angle = uniform(0, kPi);
        const Vec2 along(std::cos(angle), std::sin(angle)), across(-along.y(), along.x());
        const double fill = 0.9 * radius;
        if (fill < kDotLength)
            return dot(center);
        const int passes = 6 + index(5);
        std::vector<Vec2> points;
        for (int k = 0; k < passes; ++k) {
            const double offset =
                fill * std::clamp(-0.8 + 1.6 * k / (passes - 1) + uniform(-0.08, 0.08), -0.9, 0.9);
            const double half =
                std::sqrt(std::max(0.0, fill * fill - offset * offset)) * uniform(0.8, 1.0);
            const double side = k % 2 == 0 ? 1 : -1;
            points.push_back(center + across * offset - side * half * along);
            points.push_back(center + across * offset + side * half * along);
        }
        return finish(trace(points));
    }

    Stroke dot(const Vec2 &at)
    {
        const int count = 3 + index(3);
        const double radius = uniform(0.2, 0.8), start = uniform(0, 2 * kPi);
        std::vector<Sample> samples;
        double time = 0;
        for (int k = 0; k < count; ++k) {
            const double angle = start + 2.3 * k;
            samples.push_back({at + radius * Vec2(std::cos(angle), std::sin(angle)), time});
            time += uniform(6, 10);
        }
        return finish(samples);
    }

private:
    // Pixels per millisecond: a pen at 300-800 px/s.
    double speed() { return uniform(0.3, 0.8); }

    // Progress along a movement over its time: slow at both ends, fastest in the middle
    // (minimum jerk), mixed with constant speed so the middle samples stay close together.
    static double ease(double t, double evenness)
    {
        const double jerk = t * t * t * (10 - 15 * t + 6 * t * t);
        return evenness * t + (1 - evenness) * jerk;
    }

    // Samples a polyline, each segment one movement that slows into the next vertex, with a
    // smooth sideways wobble that is zero at bends (the pen turns at the joint) but may leave
    // the stroke's two ends a little off the line's axis.
    std::vector<Sample> trace(const std::vector<Vec2> &points)
    {
        const double amplitude = m_style.wobble * m_height;
        const double pixelsPerMs = speed(), evenness = uniform(0.35, 0.65);
        const double startOffset = uniform(-0.35, 0.35), endOffset = uniform(-0.35, 0.35);
        std::vector<Sample> samples;
        double time = 0;
        const size_t last = points.size() - 2;
        for (size_t i = 0; i + 1 < points.size(); ++i) {
            const Vec2 a = points[i], b = points[i + 1];
            const double length = (b - a).norm();
            if (length <= 0)
                continue;
            const Vec2 direction = (b - a) / length, normal(-direction.y(), direction.x());
            const double scale =
                amplitude * std::min(1.0, length / (kFullWobbleLength * m_height + 1e-9));
            // Low sine harmonics pinned at both ends: a bow, an S and a ripple. With the end
            // offsets their weights add up to at most 1, so the wobble stays within amplitude.
            const double bow = uniform(-0.35, 0.35), s = uniform(-0.2, 0.2),
                         ripple = uniform(-0.1, 0.1);
            const double e0 = i == 0 ? startOffset : 0, e1 = i == last ? endOffset : 0;
            const auto at = [&](double u) -> Vec2 {
                const double w = e0 * (1 - u) + e1 * u + bow * std::sin(kPi * u) +
                                 s * std::sin(2 * kPi * u) + ripple * std::sin(3 * kPi * u);
                return a + direction * (length * u) + normal * (scale * w);
            };
            const int count = std::clamp(static_cast<int>(std::lround(length / m_spacing)), 1,
                                         kMaxSamplesPerLine);
            const double step = std::max(length / pixelsPerMs / count, 1.0);
            if (samples.empty())
                samples.push_back({at(0), 0});
            for (int k = 1; k <= count; ++k) {
                time += step;
                samples.push_back({at(ease(static_cast<double>(k) / count, evenness)), time});
            }
        }
        if (samples.empty()) // only zero-length segments: the pen touched down once
            samples.push_back({points.front(), 0});
        return samples;
    }

    // Adds the hand's tremor (small, but correlated from point to point, not white noise) and
    // the pen's pressure, which rises at the start of a stroke and lifts at its end.
    Stroke finish(const std::vector<Sample> &samples)
    {
        const double limit = m_style.jitter * m_height;
        const double base = uniform(0.5, 0.85), drift = uniform(-0.08, 0.08);
        const double duration = samples.empty() ? 0 : samples.back().time;
        Stroke stroke;
        stroke.points.reserve(samples.size());
        Vec2 tremor(0, 0);
        for (const Sample &sample : samples) {
            tremor = 0.8 * tremor + 0.3 * limit * Vec2(gaussian(), gaussian());
            if (tremor.norm() > limit)
                tremor *= limit / tremor.norm();
            const double t = duration > 0 ? sample.time / duration : 0.5;
            StrokePoint point;
            point.position = sample.position + tremor;
            point.time = sample.time;
            point.pressure =
                std::clamp(base * (0.65 + 0.35 * std::sin(kPi * t)) + drift * t, 0.3, 1.0);
            stroke.points.push_back(point);
        }
        return stroke;
    }

    std::mt19937 &m_random;
    const DrawingStyle &m_style;
    double m_height;
    double m_spacing;
};

HeadStyle pickHead(Hand &hand, const std::array<double, 4> &weights)
{
    double total = 0;
    for (double w : weights)
        total += std::max(0.0, w);
    if (!(total > 0))
        return HeadStyle::Circle;
    double pick = hand.uniform(0, total);
    for (int k = 0; k < 4; ++k) {
        pick -= std::max(0.0, weights[static_cast<size_t>(k)]);
        if (pick < 0)
            return static_cast<HeadStyle>(k);
    }
    return HeadStyle::Circle; // rounding left pick at exactly 0
}

} // namespace

SketchSynthesizer::SketchSynthesizer(quint32 seed, DrawingStyle style)
    : m_style(style), m_random(seed)
{
}

namespace {

// As SketchSynthesizer::project, seen from `distance` figure heights away (0: from afar, an
// orthographic view): what is nearer the eye is drawn larger.
SketchJoints projected(const StickPose &bodyPose, const SketchCamera &camera, double distance)
{
    const double cy = std::cos(camera.yaw), sy = std::sin(camera.yaw);
    const double cp = std::cos(camera.pitch), sp = std::sin(camera.pitch);
    // The camera sits at d = (sy cp, sp, cy cp) looking back at the figure; right = up x d
    // keeps the image un-mirrored, and up is world up tilted towards the viewer by the pitch.
    const Eigen::Vector3d right(cy, 0, -sy);
    const Eigen::Vector3d up(-sy * sp, cp, -cy * sp);
    const Eigen::Vector3d pelvis = bodyPose[toIndex(S::Pelvis)];
    SketchJoints joints;
    StickPose drawn = bodyPose;
    const Eigen::Vector3d neck = bodyPose[toIndex(S::Neck)];
    const Eigen::Vector3d towardsHead = bodyPose[toIndex(S::Head)] - neck;
    if (towardsHead.norm() > 1e-9)
        drawn[toIndex(S::Head)] = neck + towardsHead.normalized() * kDrawnHeadDistance;
    const Eigen::Vector3d towardsEye = right.cross(up);
    for (int k = 0; k < kStickJointCount; ++k) {
        const Eigen::Vector3d p = drawn[static_cast<size_t>(k)] - pelvis;
        const double near =
            distance > 0 ? distance / std::max(0.2 * distance, distance - p.dot(towardsEye)) : 1.0;
        joints[static_cast<size_t>(k)] =
            camera.center + near * camera.figureHeight * Vec2(p.dot(right), -p.dot(up));
    }
    joints[toIndex(S::LeftShoulder)] = joints[toIndex(S::RightShoulder)] = joints[toIndex(S::Neck)];
    joints[toIndex(S::LeftHip)] = joints[toIndex(S::RightHip)] = joints[toIndex(S::Pelvis)];
    return joints;
}

// Each bone's drawn length scaled, from the pelvis out: arms, legs, trunk and neck by their own
// factor, as a hand that draws long legs or short arms does.
void reproportion(SketchJoints &joints, double arms, double legs, double trunk, double neck)
{
    const auto at = [&](S j) -> Vec2 & { return joints[toIndex(j)]; };
    const SketchJoints was = joints;
    const auto from = [&](S j) { return was[toIndex(j)]; };
    at(S::Neck) = from(S::Pelvis) + trunk * (from(S::Neck) - from(S::Pelvis));
    at(S::Head) = at(S::Neck) + neck * (from(S::Head) - from(S::Neck));
    for (const auto &[elbow, wrist] :
         {std::pair{S::LeftElbow, S::LeftWrist}, std::pair{S::RightElbow, S::RightWrist}}) {
        at(elbow) = at(S::Neck) + arms * (from(elbow) - from(S::Neck));
        at(wrist) = at(elbow) + arms * (from(wrist) - from(elbow));
    }
    for (const auto &[knee, ankle] :
         {std::pair{S::LeftKnee, S::LeftAnkle}, std::pair{S::RightKnee, S::RightAnkle}}) {
        at(knee) = from(S::Pelvis) + legs * (from(knee) - from(S::Pelvis));
        at(ankle) = at(knee) + legs * (from(ankle) - from(knee));
    }
    joints[toIndex(S::LeftShoulder)] = joints[toIndex(S::RightShoulder)] = at(S::Neck);
}

} // namespace

DrawingStyle DrawingStyle::secondHand()
{
    DrawingStyle s;
    s.jitter = 0.004;
    s.wobble = 0.022;
    s.gap = 0.02;
    s.overshoot = 0.06;
    s.splitChance = 0.15;
    s.mergeChance = 0.2;
    s.headStyles = {0.6, 0.15, 0.05, 0.2};
    s.pointSpacing = 2.5;
    s.proportionSpread = 0.15;
    s.perspective = 4;
    s.smallest = 0.4;
    s.offCentre = 0.2;
    s.boneStrokeChance = 0.3;
    s.retraceChance = 0.12;
    s.ovalHeadChance = 0.35;
    s.boxHeadChance = 0.15;
    s.curvedLimbChance = 0.25;
    return s;
}

double SketchSynthesizer::uniform(std::mt19937 &random, double lo, double hi)
{
    return lo + (hi - lo) * (static_cast<double>(random()) / 4294967296.0);
}

SketchJoints SketchSynthesizer::project(const StickPose &bodyPose, const SketchCamera &camera)
{
    return projected(bodyPose, camera, 0);
}

Stroke SketchSynthesizer::drawLine(const std::vector<Eigen::Vector2d> &vertices, double size)
{
    Hand hand(m_random, m_style, size);
    if (vertices.size() < 2)
        return hand.dot(vertices.empty() ? Vec2(0, 0) : vertices.front());
    return hand.line({vertices, false, false});
}

Trail SketchSynthesizer::drawTrail(StickJoint joint, const std::vector<Eigen::Vector3d> &path,
                                   const SketchCamera &camera, const SynthesisedKeyframe &figure)
{
    // Where the figure was put and how large (draw() may place it smaller or off centre).
    StickPose points;
    points.fill(Eigen::Vector3d::Zero());
    const SketchJoints plain = projected(points, camera, 0);
    const Vec2 pelvis = figure.joints[toIndex(S::Pelvis)];
    const double scale =
        camera.figureHeight != 0 ? figure.figureHeight / std::abs(camera.figureHeight) : 1;
    Trail trail;
    trail.joint = joint;
    PlannedLine line{{}, false, false};
    for (const Eigen::Vector3d &p : path) {
        points[toIndex(S::Neck)] = p; // any joint but the head (which projected() moves)
        const Vec2 at = projected(points, camera, 0)[toIndex(S::Neck)];
        line.vertices.push_back(pelvis + scale * (at - plain[toIndex(S::Pelvis)]));
    }
    if (line.vertices.size() < 2)
        return trail;
    Hand hand(m_random, m_style, figure.figureHeight);
    for (const StrokePoint &point : hand.line(line).points)
        trail.points.push_back(point.position);
    return trail;
}

Stroke SketchSynthesizer::drawLoop(const Eigen::Vector2d &centre, double radius, double size)
{
    Hand hand(m_random, m_style, size);
    return hand.circle(centre, radius, 2 * kPi + hand.uniform(10, 40) * kPi / 180);
}

SynthesisedKeyframe SketchSynthesizer::draw(const StickPose &bodyPose, const SketchCamera &camera,
                                            LimbsLeftOut leftOut)
{
    SynthesisedKeyframe out;
    // Habits of placement and proportion draw on the random source only when the style has
    // them, so that a hand without them draws what it always drew.
    const auto uniform = [this](double lo, double hi) {
        return SketchSynthesizer::uniform(m_random, lo, hi);
    };
    SketchCamera placed = camera;
    if (m_style.smallest < 1)
        placed.figureHeight *= uniform(std::max(0.05, m_style.smallest), 1);
    if (m_style.offCentre > 0) {
        const double reach = m_style.offCentre * std::abs(camera.figureHeight);
        placed.center += Vec2(uniform(-reach, reach), uniform(-reach, reach));
    }
    out.joints = projected(bodyPose, placed, m_style.perspective);
    if (m_style.proportionSpread > 0) {
        const double spread = m_style.proportionSpread;
        const double arms = 1 + uniform(-spread, spread), legs = 1 + uniform(-spread, spread);
        const double trunk = 1 + uniform(-spread, spread), neck = 1 + uniform(-spread, spread);
        reproportion(out.joints, arms, legs, trunk, neck);
    }
    out.figureHeight = std::abs(placed.figureHeight);
    const auto j = [&](S joint) { return out.joints[toIndex(joint)]; };
    const double height = out.figureHeight;
    Hand hand(m_random, m_style, height);

    out.head = pickHead(hand, m_style.headStyles);
    const double radius = kHeadRadius * height * hand.uniform(0.85, 1.15);
    // Nobody centres a head circle exactly on the neck's line.
    const double slip = 0.3 * m_style.wobble * height, slipAngle = hand.uniform(0, 2 * kPi);
    const Vec2 headCenter = j(S::Head) + slip * Vec2(std::cos(slipAngle), std::sin(slipAngle));
    const Vec2 towardsNeck = j(S::Neck) - headCenter;
    out.neckLine =
        out.head != HeadStyle::None && towardsNeck.norm() > radius + std::max(1.0, 0.015 * height);
    const Vec2 neckEdge =
        out.neckLine ? Vec2(headCenter + towardsNeck.normalized() * radius) : j(S::Neck);

    std::vector<PlannedLine> lines;
    // A hand that draws every bone apart neither merges limbs nor draws one in one stroke.
    const bool everyBoneApart =
        m_style.boneStrokeChance > 0 && hand.chance(m_style.boneStrokeChance);
    const double split = everyBoneApart ? 1 : m_style.splitChance;
    const double merge = everyBoneApart ? 0 : m_style.mergeChance;
    // From the limb's root (Neck or Pelvis) through the elbow/knee to the extremity: one
    // stroke, or two broken at the middle joint, or one curve that rounds the middle joint off
    // (through it, with no corner there).
    const auto limb = [&](const Vec2 &root, S middle, S end) -> std::vector<PlannedLine> {
        if (hand.chance(split)) {
            ++out.limbsInTwoStrokes;
            return {{{root, j(middle)}, true, true}, {{j(middle), j(end)}, true, false}};
        }
        if (m_style.curvedLimbChance > 0 && hand.chance(m_style.curvedLimbChance)) {
            const Vec2 control = 2 * j(middle) - 0.5 * (root + j(end));
            PlannedLine curve{{}, true, false};
            for (int k = 0; k <= 8; ++k) {
                const double t = k / 8.0;
                curve.vertices.push_back((1 - t) * (1 - t) * root + 2 * t * (1 - t) * control +
                                         t * t * j(end));
            }
            return {curve};
        }
        return {{{root, j(middle), j(end)}, true, false}};
    };
    const auto append = [&](const std::vector<PlannedLine> &more) {
        lines.insert(lines.end(), more.begin(), more.end());
    };

    const bool bothArms = !leftOut.leftArm && !leftOut.rightArm;
    if (bothArms && (out.armsAsOneLine = hand.chance(merge))) {
        lines.push_back(
            {{j(S::LeftWrist), j(S::LeftElbow), j(S::Neck), j(S::RightElbow), j(S::RightWrist)},
             false,
             false});
    } else {
        if (!leftOut.leftArm)
            append(limb(j(S::Neck), S::LeftElbow, S::LeftWrist));
        if (!leftOut.rightArm)
            append(limb(j(S::Neck), S::RightElbow, S::RightWrist));
    }

    // Every line that carries the trunk starts at the neck, so the neck line can be put in
    // front of it.
    const PlannedLine trunk{{j(S::Neck), j(S::Pelvis)}, true, true};
    size_t trunkLine = 0;
    const bool bothLegs = !leftOut.leftLeg && !leftOut.rightLeg;
    if (!bothLegs) {
        // One leg or none: the trunk on its own, the leg there is from the pelvis.
        trunkLine = lines.size();
        lines.push_back(trunk);
        if (!leftOut.leftLeg)
            append(limb(j(S::Pelvis), S::LeftKnee, S::LeftAnkle));
        if (!leftOut.rightLeg)
            append(limb(j(S::Pelvis), S::RightKnee, S::RightAnkle));
    } else if ((out.legsAsOneStroke = hand.chance(merge))) {
        lines.push_back(
            {{j(S::LeftAnkle), j(S::LeftKnee), j(S::Pelvis), j(S::RightKnee), j(S::RightAnkle)},
             false,
             false});
        trunkLine = lines.size();
        lines.push_back(trunk);
    } else {
        std::vector<PlannedLine> legs[2] = {limb(j(S::Pelvis), S::LeftKnee, S::LeftAnkle),
                                            limb(j(S::Pelvis), S::RightKnee, S::RightAnkle)};
        if ((out.trunkWithLeg = hand.chance(merge))) {
            const int side = hand.index(2);
            auto &upper = legs[side].front().vertices;
            upper.insert(upper.begin(), j(S::Neck));
            trunkLine = lines.size() + (side == 1 ? legs[0].size() : 0);
        } else {
            trunkLine = lines.size();
            lines.push_back(trunk);
        }
        append(legs[0]);
        append(legs[1]);
    }
    if (out.neckLine) {
        if ((out.neckWithTrunk = hand.chance(merge))) {
            auto &up = lines[trunkLine].vertices;
            up.insert(up.begin(), neckEdge);
        } else {
            lines.push_back({{j(S::Neck), neckEdge}, true, true});
        }
    }

    for (PlannedLine &line : lines) {
        if (hand.chance(0.5))
            line.reverse();
        out.strokes.push_back(hand.line(line));
        // A sketchy line: the stroke gone over again a little to one side.
        if (m_style.retraceChance > 0 && hand.chance(m_style.retraceChance)) {
            const Vec2 along = line.vertices.back() - line.vertices.front();
            if (along.norm() > 1e-9) {
                const Vec2 aside =
                    Vec2(-along.y(), along.x()).normalized() * hand.uniform(-0.012, 0.012) * height;
                PlannedLine again = line;
                for (Vec2 &v : again.vertices)
                    v += aside;
                out.strokes.push_back(hand.line(again));
            }
        }
    }
    const double shape = m_style.ovalHeadChance + m_style.boxHeadChance > 0 ? hand.uniform() : 1;
    switch (out.head) {
    case HeadStyle::Circle:
        if (shape < m_style.ovalHeadChance) {
            out.strokes.push_back(hand.circle(headCenter, 0.85 * radius,
                                              2 * kPi + hand.uniform(10, 40) * kPi / 180,
                                              hand.uniform(1.25, 1.6)));
        } else if (shape < m_style.ovalHeadChance + m_style.boxHeadChance) {
            const double turn = hand.uniform(-0.2, 0.2), half = 0.9 * radius;
            PlannedLine box{{}, false, false};
            for (int corner = 0; corner <= 4; ++corner) {
                const double angle = turn + kPi / 4 + corner * kPi / 2;
                box.vertices.push_back(headCenter + std::sqrt(2.0) * half *
                                                        Vec2(std::cos(angle), std::sin(angle)));
            }
            out.strokes.push_back(hand.line(box));
        } else {
            out.strokes.push_back(
                hand.circle(headCenter, radius, 2 * kPi + hand.uniform(10, 40) * kPi / 180));
        }
        break;
    case HeadStyle::OpenLoop:
        out.strokes.push_back(hand.circle(headCenter, radius, hand.uniform(280, 320) * kPi / 180));
        break;
    case HeadStyle::Scribble:
        out.strokes.push_back(hand.scribble(headCenter, radius));
        break;
    case HeadStyle::None:
        break;
    }
    hand.shuffle(out.strokes);
    return out;
}

} // namespace ms
