#include "demo/DemoPerformances.h"

#include "demo/Puppet.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>

namespace ms {

namespace {

using V = PuppetPose::Value;
constexpr double kFps = 30;
constexpr double kPi = std::numbers::pi;

// How a style changes a performance: the size of its movements (relative to standing), its
// tempo (a duration factor) and the trunk's extra forward lean.
struct Style
{
    double amplitude = 1, duration = 1, lean = 0;
};

Style styleNamed(const QString &name, const QString &action)
{
    if (name == u"energetic")
        return {1.25, 0.8, -2};
    // A tired run is still a run (a jog, not a walk), a tired kick still a kick.
    if (name == u"tired")
        return action == u"run" ? Style{0.9, 1.1, 8} : Style{0.8, 1.3, 10};
    return {};
}

PuppetPose styled(const PuppetPose &pose, const Style &style)
{
    static const PuppetPose rest = PuppetPose::standing();
    PuppetPose p =
        PuppetPose::combination({{1 - style.amplitude, &rest}, {style.amplitude, &pose}});
    p[V::Lean] += style.lean;
    p[V::Lift] = std::max(0.0, p[V::Lift]);
    return p;
}

// Sets value v for both sides: v is the left one, the right one sits at the same offset from
// the right limb's first value.
void both(PuppetPose &p, V left, double value)
{
    p.values[left] = value;
    const int offset = left >= V::LeftThighFlex ? V::RightThighFlex - V::LeftThighFlex
                                                : V::RightArmFlex - V::LeftArmFlex;
    p.values[left + offset] = value;
}

struct Key
{
    double time;
    PuppetPose pose;
};

// Key poses sampled with Catmull-Rom splines: smooth through every key, as an animator's
// spline curves are.
PuppetPose sampled(const std::vector<Key> &keys, double t)
{
    if (t <= keys.front().time)
        return keys.front().pose;
    if (t >= keys.back().time)
        return keys.back().pose;
    size_t k = 0;
    while (keys[k + 1].time < t)
        ++k;
    const PuppetPose &p1 = keys[k].pose, &p2 = keys[k + 1].pose;
    const PuppetPose &p0 = k > 0 ? keys[k - 1].pose : p1;
    const PuppetPose &p3 = k + 2 < keys.size() ? keys[k + 2].pose : p2;
    const double u = (t - keys[k].time) / (keys[k + 1].time - keys[k].time);
    const double u2 = u * u, u3 = u2 * u;
    return PuppetPose::combination({{0.5 * (-u + 2 * u2 - u3), &p0},
                                    {0.5 * (2 - 5 * u2 + 3 * u3), &p1},
                                    {0.5 * (u + 4 * u2 - 3 * u3), &p2},
                                    {0.5 * (-u2 + u3), &p3}});
}

PuppetPose guard()
{
    PuppetPose p = PuppetPose::standing();
    both(p, V::LeftArmFlex, 35);
    both(p, V::LeftArmAbd, 22);
    both(p, V::LeftForearmFlex, 150);
    both(p, V::LeftForearmAbd, 8);
    p[V::LeftThighFlex] = 14; // left foot forward, the right back
    p[V::LeftShinFlex] = 4;
    p[V::RightThighFlex] = -10;
    p[V::RightShinFlex] = -18;
    p[V::Lean] = 6;
    p[V::Twist] = -12;
    return p;
}

PuppetPose walking(double phase)
{
    PuppetPose p = PuppetPose::standing();
    for (int s = 0; s < 2; ++s) {
        const double ph = phase + s * kPi;
        const int leg = s == 0 ? V::LeftThighFlex : V::RightThighFlex;
        const int arm = s == 0 ? V::LeftArmFlex : V::RightArmFlex;
        const double thigh = 3 + 27 * std::sin(ph);
        // The knee folds while the leg swings forward (cos > 0) and is nearly straight in
        // stance.
        const double knee = 5 + 55 * std::pow(std::max(0.0, std::cos(ph - 0.2)), 2);
        p.values[leg] = thigh;
        p.values[leg + 2] = thigh - knee;
        p[s == 0 ? V::LeftToesUp : V::RightToesUp] = 14 * std::sin(ph + 0.4);
        // The arm swings against its leg, the elbow bending as it comes forward.
        p.values[arm] = -30 * std::sin(ph);
        p.values[arm + 2] = p.values[arm] + 14 + 22 * std::max(0.0, -std::sin(ph));
    }
    p[V::Lean] = 4;
    p[V::Twist] = 7 * std::sin(phase);
    p[V::SideLean] = 2 * std::cos(phase);
    return p;
}

PuppetPose running(double phase)
{
    PuppetPose p = PuppetPose::standing();
    for (int s = 0; s < 2; ++s) {
        const double ph = phase + s * kPi;
        const int leg = s == 0 ? V::LeftThighFlex : V::RightThighFlex;
        const int arm = s == 0 ? V::LeftArmFlex : V::RightArmFlex;
        const double thigh = 10 + 38 * std::sin(ph);
        const double knee = 18 + 85 * std::pow(std::max(0.0, std::cos(ph - 0.3)), 1.5);
        p.values[leg] = thigh;
        p.values[leg + 2] = thigh - knee;
        p[s == 0 ? V::LeftToesUp : V::RightToesUp] = 10 * std::sin(ph + 0.4) - 8;
        p.values[arm] = 10 - 38 * std::sin(ph);
        p.values[arm + 1] = 14;
        p.values[arm + 2] = p.values[arm] + 88;
    }
    p[V::Lean] = 11;
    p[V::Twist] = 12 * std::sin(phase);
    p[V::Lift] = 5 * std::max(0.0, -std::cos(2 * phase));
    return p;
}

std::vector<Key> jumpKeys()
{
    const PuppetPose stand = PuppetPose::standing();
    PuppetPose crouch = stand, takeoff = stand, apex = stand, landing = stand, recover = stand;
    both(crouch, V::LeftThighFlex, 58);
    both(crouch, V::LeftShinFlex, -45);
    both(crouch, V::LeftArmFlex, -40);
    both(crouch, V::LeftForearmFlex, -28);
    crouch[V::Lean] = 38;
    both(takeoff, V::LeftThighFlex, 0);
    both(takeoff, V::LeftShinFlex, 0);
    both(takeoff, V::LeftArmFlex, 165);
    both(takeoff, V::LeftForearmFlex, 172);
    takeoff[V::LeftToesUp] = takeoff[V::RightToesUp] = -35;
    takeoff[V::Lean] = 4;
    both(apex, V::LeftThighFlex, 38);
    both(apex, V::LeftShinFlex, -14);
    both(apex, V::LeftArmFlex, 125);
    both(apex, V::LeftForearmFlex, 135);
    apex[V::Lift] = 38;
    apex[V::LeftToesUp] = apex[V::RightToesUp] = -20;
    both(landing, V::LeftThighFlex, 48);
    both(landing, V::LeftShinFlex, -38);
    both(landing, V::LeftArmFlex, 60);
    both(landing, V::LeftForearmFlex, 72);
    landing[V::Lean] = 28;
    both(recover, V::LeftThighFlex, 14);
    both(recover, V::LeftShinFlex, -10);
    both(recover, V::LeftArmFlex, 16);
    recover[V::Lean] = 8;
    return {{0, stand},      {0.5, crouch},  {0.75, takeoff}, {1.05, apex},
            {1.35, landing}, {1.8, recover}, {2.4, stand}};
}

std::vector<Key> punchKeys()
{
    const PuppetPose stand = PuppetPose::standing(), g = guard();
    PuppetPose punch = g;
    punch[V::RightArmFlex] = 88;
    punch[V::RightArmAbd] = 4;
    punch[V::RightForearmFlex] = 90;
    punch[V::RightForearmAbd] = 0;
    punch[V::Twist] = 24;
    punch[V::Lean] = 12;
    punch[V::RightToesUp] = -15;
    return {{0, stand}, {0.45, g},     {0.68, punch}, {0.95, g},
            {1.2, g},   {1.42, punch}, {1.7, g},      {2.2, stand}};
}

std::vector<Key> kickKeys()
{
    const PuppetPose stand = PuppetPose::standing();
    // Arms out for balance rather than a boxer's guard: a kick is read from its legs.
    PuppetPose ready = guard(), chamber, kick, down;
    both(ready, V::LeftArmFlex, 25);
    both(ready, V::LeftArmAbd, 38);
    both(ready, V::LeftForearmFlex, 70);
    both(ready, V::LeftForearmAbd, 30);
    ready[V::Twist] = 0;
    ready[V::RightThighFlex] = 3;
    ready[V::RightShinFlex] = -4;
    chamber = ready;
    chamber[V::RightThighFlex] = 85;
    chamber[V::RightShinFlex] = 0;
    chamber[V::LeftShinFlex] = -8;
    chamber[V::Lean] = -8;
    kick = chamber;
    kick[V::RightThighFlex] = 92;
    kick[V::RightShinFlex] = 88;
    kick[V::RightToesUp] = -25;
    kick[V::Lean] = -14;
    down = ready;
    return {{0, stand},      {0.4, ready}, {0.68, chamber}, {0.88, kick},
            {1.08, chamber}, {1.38, down}, {1.9, stand}};
}

std::vector<Key> waveKeys()
{
    const PuppetPose stand = PuppetPose::standing();
    PuppetPose up = stand;
    up[V::RightArmFlex] = 12;
    up[V::RightArmAbd] = 95;
    up[V::RightForearmFlex] = 170;
    up[V::SideLean] = 3;
    std::vector<Key> keys{{0, stand}, {0.5, up}};
    for (int k = 0; k < 5; ++k) {
        PuppetPose wave = up;
        wave[V::RightForearmAbd] = k % 2 ? -18 : 32;
        keys.push_back({0.75 + 0.25 * k, wave});
    }
    PuppetPose lowering = stand;
    lowering[V::RightArmAbd] = 45;
    lowering[V::RightForearmFlex] = 60;
    keys.push_back({2.3, lowering});
    keys.push_back({2.7, stand});
    return keys;
}

std::vector<Key> bowKeys()
{
    const PuppetPose stand = PuppetPose::standing();
    PuppetPose bow = stand;
    bow[V::Lean] = 62;
    bow[V::Nod] = 15;
    both(bow, V::LeftThighFlex, -4);
    both(bow, V::LeftShinFlex, -5);
    return {{0, stand}, {0.4, stand}, {1.0, bow}, {1.7, bow}, {2.4, stand}};
}

std::vector<Key> squatKeys()
{
    const PuppetPose stand = PuppetPose::standing();
    PuppetPose down = stand;
    both(down, V::LeftThighFlex, 95);
    both(down, V::LeftThighAbd, 12);
    both(down, V::LeftShinFlex, -15);
    both(down, V::LeftArmFlex, 85);
    both(down, V::LeftForearmFlex, 85);
    down[V::Lean] = 40;
    return {{0, stand},  {0.7, down}, {1.2, down}, {1.9, stand},
            {2.6, down}, {3.1, down}, {3.8, stand}};
}

// A performance in place (the pelvis above one ground point) from keys.
Motion keyed(const Puppet &puppet, const std::vector<Key> &keys, const Style &style, double yaw)
{
    const double duration = keys.back().time * style.duration;
    const int frames = int(std::lround(duration * kFps)) + 1;
    Motion m(puppet.skeleton(), kFps, frames);
    for (int f = 0; f < frames; ++f) {
        PuppetPose p = styled(sampled(keys, f / kFps / style.duration), style);
        p[V::Yaw] = yaw;
        puppet.pose(p, 0, 0, m, f);
    }
    return m;
}

// A gait: the pelvis travels so that the foot on the ground stays where it is planted.
Motion cycled(const Puppet &puppet, const std::function<PuppetPose(double)> &gait, double period,
              double seconds, const Style &style, double yaw)
{
    const double cycle = period * style.duration;
    const int frames = int(std::lround(seconds * style.duration * kFps)) + 1;
    Motion m(puppet.skeleton(), kFps, frames);
    // The planted foot is the one whose thigh swings back (the gaits put the left thigh at
    // sin(phase)), not the lower one: at heel strike the reaching leg is lower.
    Eigen::Vector3d pelvis = Eigen::Vector3d::Zero(), previousFoot[2];
    for (int f = 0; f < frames; ++f) {
        const double phase = 2 * kPi * f / kFps / cycle;
        PuppetPose p = styled(gait(phase), style);
        p[V::Yaw] = yaw;
        const int stance = std::cos(phase) < 0 ? 0 : 1, swing = 1 - stance;
        // The swinging foot clears the ground: it lifts off at once (toe-off), clears most in
        // mid-swing and comes down only at heel strike; its knee folds further until its sole
        // is that far above the planted one's.
        const double ph = phase + swing * kPi;
        const double clearance = 2.5 * std::max(0.0, std::cos(ph)) + std::max(0.0, -std::sin(ph));
        const V swingShin = swing == 0 ? V::LeftShinFlex : V::RightShinFlex;
        for (int k = 0; k < 30 && puppet.soleBelowPelvis(p, swing) >
                                      puppet.soleBelowPelvis(p, stance) - clearance;
             ++k)
            p[swingShin] -= 2;
        const Eigen::Vector3d foot[2] = {puppet.footRelativeToPelvis(p, 0),
                                         puppet.footRelativeToPelvis(p, 1)};
        if (f > 0) {
            Eigen::Vector3d step = previousFoot[stance] - foot[stance];
            step.y() = 0;
            pelvis += step;
        }
        previousFoot[0] = foot[0];
        previousFoot[1] = foot[1];
        puppet.pose(p, pelvis.x(), pelvis.z(), m, f);
    }
    return m;
}

} // namespace

QStringList DemoPerformances::actions()
{
    return {u"walk"_qs, u"run"_qs,  u"jump"_qs, u"punch"_qs,
            u"kick"_qs, u"wave"_qs, u"bow"_qs,  u"squat"_qs};
}

QStringList DemoPerformances::styles()
{
    return {u"normal"_qs, u"energetic"_qs, u"tired"_qs};
}

Motion DemoPerformances::perform(const QString &action, const QString &styleName)
{
    const int a = int(actions().indexOf(action)), s = int(styles().indexOf(styleName));
    if (a < 0 || s < 0)
        return {};
    static const Puppet puppet;
    const Style style = styleNamed(styleName, action);
    // Every clip faces its own way (and walks and runs that way).
    const double yaw = std::fmod(47.0 * (3 * a + s) + 20, 360.0);
    Motion m;
    if (action == u"walk")
        m = cycled(puppet, walking, 1.1, 4.4, style, yaw);
    else if (action == u"run")
        m = cycled(puppet, running, 0.72, 3.6, style, yaw);
    else if (action == u"jump")
        m = keyed(puppet, jumpKeys(), style, yaw);
    else if (action == u"punch")
        m = keyed(puppet, punchKeys(), style, yaw);
    else if (action == u"kick")
        m = keyed(puppet, kickKeys(), style, yaw);
    else if (action == u"wave")
        m = keyed(puppet, waveKeys(), style, yaw);
    else if (action == u"bow")
        m = keyed(puppet, bowKeys(), style, yaw);
    else
        m = keyed(puppet, squatKeys(), style, yaw);
    m.setName(action + u'_' + styleName);
    return m;
}

std::vector<DemoClip> DemoPerformances::all()
{
    std::vector<DemoClip> clips;
    for (const QString &action : actions())
        for (const QString &style : styles())
            clips.push_back({action, style, perform(action, style)});
    return clips;
}

} // namespace ms
