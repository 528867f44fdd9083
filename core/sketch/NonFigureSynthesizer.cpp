#include "sketch/NonFigureSynthesizer.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace ms {

using Vec2 = Eigen::Vector2d;

namespace {

constexpr double kPi = std::numbers::pi;

// Capital letters as a hand prints them, stroke by stroke, in a unit box (x right, y down).
const std::vector<std::vector<std::vector<Vec2>>> &alphabet()
{
    static const std::vector<std::vector<std::vector<Vec2>>> letters = {
        {{{0, 1}, {0.5, 0}, {1, 1}}, {{0.25, 0.55}, {0.75, 0.55}}},            // A
        {{{1, 0}, {0, 0}, {0, 1}, {1, 1}}, {{0, 0.5}, {0.7, 0.5}}},            // E
        {{{1, 0}, {0, 0}, {0, 1}}, {{0, 0.5}, {0.7, 0.5}}},                    // F
        {{{0, 0}, {0, 1}}, {{1, 0}, {1, 1}}, {{0, 0.5}, {1, 0.5}}},            // H
        {{{0, 0}, {0, 1}}, {{1, 0}, {0, 0.55}, {1, 1}}},                       // K
        {{{0, 0}, {0, 1}, {0.8, 1}}},                                          // L
        {{{0, 1}, {0, 0}, {0.5, 0.6}, {1, 0}, {1, 1}}},                        // M
        {{{0, 1}, {0, 0}, {1, 1}, {1, 0}}},                                    // N
        {{{0, 0}, {1, 0}}, {{0.5, 0}, {0.5, 1}}},                              // T
        {{{0, 0}, {0.5, 1}, {1, 0}}},                                          // V
        {{{0, 0}, {0.25, 1}, {0.5, 0.4}, {0.75, 1}, {1, 0}}},                  // W
        {{{0, 0}, {1, 1}}, {{1, 0}, {0, 1}}},                                  // X
        {{{0, 0}, {0.5, 0.5}, {1, 0}}, {{0.5, 0.5}, {0.5, 1}}},                // Y
        {{{0, 0}, {1, 0}, {0, 1}, {1, 1}}},                                    // Z
        {{{0.5, 0}, {0.5, 1}}, {{0.2, 0}, {0.8, 0}}, {{0.2, 1}, {0.8, 1}}},    // I
        {{{0, 1}, {0, 0}, {0.8, 0}, {1, 0.25}, {0.8, 0.5}, {0, 0.5}}},         // P
        {{{0, 1}, {0, 0}, {0.8, 0}, {1, 0.25}, {0.8, 0.5}, {0, 0.5}, {1, 1}}}, // R
    };
    return letters;
}

} // namespace

QString NonFigureSynthesizer::name(Kind kind)
{
    switch (kind) {
    case Kind::NoLegs:
        return u"a figure without its legs"_qs;
    case Kind::NoLeftArm:
        return u"a figure without its left arm"_qs;
    case Kind::NoRightArm:
        return u"a figure without its right arm"_qs;
    case Kind::NoArms:
        return u"a figure without its arms"_qs;
    case Kind::HeadOnALine:
        return u"a head on a line"_qs;
    case Kind::House:
        return u"a house"_qs;
    case Kind::Letters:
        return u"letters"_qs;
    case Kind::Arrow:
        return u"an arrow"_qs;
    case Kind::Zigzag:
        return u"a zigzag and a stroke"_qs;
    case Kind::Scribble:
        return u"a scribble"_qs;
    case Kind::RandomLines:
        return u"random lines"_qs;
    case Kind::TwoFigures:
        return u"two figures"_qs;
    }
    return {};
}

bool NonFigureSynthesizer::isPartial(Kind kind)
{
    return leftOut(kind).any();
}

LimbsLeftOut NonFigureSynthesizer::leftOut(Kind kind)
{
    LimbsLeftOut out;
    out.leftLeg = out.rightLeg = kind == Kind::NoLegs;
    out.leftArm = kind == Kind::NoLeftArm || kind == Kind::NoArms;
    out.rightArm = kind == Kind::NoRightArm || kind == Kind::NoArms;
    return out;
}

NonFigureSynthesizer::NonFigureSynthesizer(quint32 seed, DrawingStyle style)
    : m_hand(seed, style), m_random(seed ^ 0x5bd1e995u)
{
}

double NonFigureSynthesizer::uniform(double lo, double hi)
{
    return SketchSynthesizer::uniform(m_random, lo, hi);
}

Vec2 NonFigureSynthesizer::around(const Vec2 &centre, double size)
{
    return centre + Vec2(uniform(-size, size), uniform(-size, size));
}

std::vector<Stroke> NonFigureSynthesizer::letters(const Vec2 &centre, double size)
{
    const auto &abc = alphabet();
    const int count = 2 + int(uniform(0, 3));
    const double height = size * uniform(0.15, 0.35), width = 0.7 * height, pitch = width * 1.35;
    const Vec2 start = centre - Vec2(0.5 * pitch * (count - 1) + 0.5 * width, 0.5 * height);
    std::vector<Stroke> out;
    for (int i = 0; i < count; ++i) {
        const auto &letter = abc[size_t(uniform(0, double(abc.size()))) % abc.size()];
        const Vec2 corner = start + Vec2(i * pitch, uniform(-0.05, 0.05) * height);
        for (const std::vector<Vec2> &line : letter) {
            std::vector<Vec2> points;
            for (const Vec2 &p : line)
                points.push_back(corner + Vec2(p.x() * width, p.y() * height));
            out.push_back(m_hand.drawLine(points, size));
        }
    }
    return out;
}

std::vector<Stroke> NonFigureSynthesizer::draw(Kind kind, const StickPose &pose,
                                               const StickPose &other, const SketchCamera &camera)
{
    const double h = std::abs(camera.figureHeight);
    const Vec2 c = camera.center;
    std::vector<Stroke> out;
    auto line = [&](std::vector<Vec2> points) { out.push_back(m_hand.drawLine(points, h)); };
    switch (kind) {
    case Kind::NoLegs:
    case Kind::NoLeftArm:
    case Kind::NoRightArm:
    case Kind::NoArms:
        return m_hand.draw(pose, camera, leftOut(kind)).strokes;
    case Kind::HeadOnALine: {
        const double r = h * uniform(0.05, 0.09);
        const Vec2 head = c - Vec2(0, h * uniform(0.2, 0.4));
        out.push_back(m_hand.drawLoop(head, r, h));
        const Vec2 neck = head + Vec2(0, r * uniform(1.0, 1.3));
        const double tilt = uniform(-0.25, 0.25);
        line({neck, neck + h * uniform(0.35, 0.8) * Vec2(std::sin(tilt), std::cos(tilt))});
        break;
    }
    case Kind::House: {
        const double w = h * uniform(0.45, 0.8), high = h * uniform(0.35, 0.6);
        const Vec2 base = c + Vec2(0, 0.35 * high);
        const Vec2 bl = base - Vec2(w / 2, 0), br = base + Vec2(w / 2, 0);
        const Vec2 tl = bl - Vec2(0, high), tr = br - Vec2(0, high);
        const Vec2 top = (tl + tr) / 2 - Vec2(0, high * uniform(0.4, 0.8));
        if (uniform(0, 1) < 0.5) {
            line({tl, bl, br, tr, tl});
        } else {
            line({tl, bl});
            line({bl, br});
            line({br, tr});
            line({tr, tl});
        }
        if (uniform(0, 1) < 0.5)
            line({tl, top, tr});
        else {
            line({tl, top});
            line({top, tr});
        }
        if (uniform(0, 1) < 0.6) { // a door
            const double dw = w * uniform(0.15, 0.25), dh = high * uniform(0.4, 0.6);
            const Vec2 d = base + Vec2(w * uniform(-0.25, 0.25), 0);
            line({d - Vec2(dw / 2, 0), d - Vec2(dw / 2, dh), d + Vec2(dw / 2, -dh),
                  d + Vec2(dw / 2, 0)});
        }
        break;
    }
    case Kind::Letters:
        return letters(c, h);
    case Kind::Arrow: {
        const double angle = uniform(0, 2 * kPi), length = h * uniform(0.4, 0.9);
        const Vec2 along(std::cos(angle), std::sin(angle));
        const Vec2 tail = c - 0.5 * length * along, tip = c + 0.5 * length * along;
        const double barb = length * uniform(0.15, 0.3), spread = uniform(0.4, 0.7);
        auto turned = [&](double a) {
            return Vec2(std::cos(angle + kPi + a), std::sin(angle + kPi + a));
        };
        if (uniform(0, 1) < 0.5) {
            line({tail, tip});
            line({tip + barb * turned(spread), tip, tip + barb * turned(-spread)});
        } else {
            line({tail, tip, tip + barb * turned(spread)});
            line({tip, tip + barb * turned(-spread)});
        }
        break;
    }
    case Kind::Zigzag: {
        const int teeth = 4 + int(uniform(0, 7));
        const double w = h * uniform(0.4, 0.9), amplitude = h * uniform(0.08, 0.3);
        std::vector<Vec2> points;
        for (int k = 0; k <= teeth; ++k)
            points.push_back(c + Vec2(-w / 2 + w * k / teeth, (k % 2 ? 1 : -1) * amplitude / 2));
        line(points);
        line({around(c, 0.4 * h), around(c, 0.4 * h)});
        break;
    }
    case Kind::Scribble: {
        const int strokes = 1 + int(uniform(0, 3));
        for (int s = 0; s < strokes; ++s) {
            Vec2 at = around(c, 0.3 * h);
            double heading = uniform(0, 2 * kPi);
            std::vector<Vec2> points{at};
            const int steps = 10 + int(uniform(0, 30));
            for (int k = 0; k < steps; ++k) {
                heading += uniform(-1.2, 1.2);
                at += 0.05 * h * Vec2(std::cos(heading), std::sin(heading));
                // Kept within the drawing's box.
                at = c +
                     (at - c).cwiseMax(Vec2(-0.5 * h, -0.5 * h)).cwiseMin(Vec2(0.5 * h, 0.5 * h));
                points.push_back(at);
            }
            line(points);
        }
        break;
    }
    case Kind::RandomLines: {
        const int count = 3 + int(uniform(0, 5));
        for (int k = 0; k < count; ++k)
            line({around(c, 0.45 * h), around(c, 0.45 * h)});
        break;
    }
    case Kind::TwoFigures: {
        SketchCamera left = camera, right = camera;
        left.figureHeight = right.figureHeight = 0.55 * camera.figureHeight;
        const double apart = 0.3 * h * uniform(0.8, 1.2);
        left.center = c - Vec2(apart, 0);
        right.center = c + Vec2(apart, 0);
        out = m_hand.draw(pose, left).strokes;
        for (Stroke &s : m_hand.draw(other, right).strokes)
            out.push_back(std::move(s));
        break;
    }
    }
    return out;
}

} // namespace ms
