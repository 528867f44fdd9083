#include "compose/FootHold.h"

#include "compose/FootContact.h"
#include "compose/LegIk.h"
#include "motion/ForwardKinematics.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace ms {

using Eigen::Vector3d;

void FootHold::hold(Motion &bent, const Motion &clip, const HumanoidMap &map,
                    const std::function<double(int)> &weight, int first, int last)
{
    const std::array<std::vector<bool>, 2> planted = FootContact::plantedFeet(clip);
    if (planted[0].empty() || last < first)
        return;
    const int frames = clip.frameCount();
    const int fade = std::max(2, int(std::lround(kEdgeSeconds * clip.fps())));
    const int release = std::max(2, int(std::lround(kReleaseSeconds * clip.fps())));
    const std::array<LegJoints, 2> legs = legsOf(map);
    const std::array<Vector3d, 2> bends = kneeBendsOf(clip, legs);
    auto smooth = [](double t) {
        t = std::clamp(t, 0.0, 1.0);
        return t * t * (3 - 2 * t);
    };
    const int span = last - first + 1;
    std::vector<std::array<Vector3d, 2>> loose(size_t(span), {Vector3d::Zero(), Vector3d::Zero()});
    for (int f = first; f <= last; ++f) {
        const std::vector<Vector3d> p = worldPositions(bent, f);
        for (size_t side = 0; side < 2; ++side)
            loose[size_t(f - first)][side] = p[size_t(legs[side].ankle)];
    }
    // Each foot's planted runs within the warp, each holding the foot where the bent motion
    // has it at the run's heaviest frame (the key itself when the run holds one).
    struct Run
    {
        int from, to;
        Vector3d pin;
    };
    std::array<std::vector<Run>, 2> runs;
    for (size_t side = 0; side < 2; ++side) {
        const std::vector<bool> &down = planted[side];
        for (int a = first; a <= last;) {
            if (!down[size_t(a)]) {
                ++a;
                continue;
            }
            int b = a;
            while (b + 1 <= last && down[size_t(b + 1)])
                ++b;
            int at = a;
            double heaviest = weight(a);
            for (int f = a + 1; f <= b; ++f)
                if (const double w = weight(f); w > heaviest) {
                    at = f;
                    heaviest = w;
                }
            runs[side].push_back({a, b, loose[size_t(at - first)][side]});
            a = b + 1;
        }
    }
    // The body's shift along the floor: the grounded feet's mean drift from their pins; where
    // no foot is on the ground (a jump), turning from what it was when the last one left to
    // what it is when the next lands.
    std::vector<Vector3d> shift(size_t(span), Vector3d::Zero());
    std::vector<int> grounded(size_t(span), 0);
    for (size_t side = 0; side < 2; ++side)
        for (const Run &run : runs[side])
            for (int f = run.from; f <= run.to; ++f) {
                shift[size_t(f - first)] += run.pin - loose[size_t(f - first)][side];
                ++grounded[size_t(f - first)];
            }
    int previous = -1; // the last grounded frame seen
    for (int i = 0; i < span; ++i) {
        if (grounded[size_t(i)] == 0)
            continue;
        shift[size_t(i)] /= grounded[size_t(i)];
        shift[size_t(i)].y() = 0;
        for (int k = previous + 1; k < i; ++k)
            shift[size_t(k)] = previous < 0 ? shift[size_t(i)]
                                            : shift[size_t(previous)] +
                                                  (shift[size_t(i)] - shift[size_t(previous)]) *
                                                      (double(k - previous) / (i - previous));
        previous = i;
    }
    for (int k = previous + 1; previous >= 0 && k < span; ++k)
        shift[size_t(k)] = shift[size_t(previous)];
    // Smoothed, and faded out at the warp's ends as the holds are, so the body keeps the
    // clip's own motion where the warp ends.
    const double sigma = std::max(1.0, kShiftSmoothingSeconds * clip.fps());
    const int radius = int(std::ceil(3 * sigma));
    auto edgeOf = [&](int f) {
        return std::min(first > 0 ? f - first : frames, last < frames - 1 ? last - f : frames);
    };
    std::vector<Vector3d> moved(size_t(span), Vector3d::Zero());
    for (int f = first; f <= last; ++f) {
        Vector3d sum = Vector3d::Zero();
        double total = 0;
        for (int g = std::max(first, f - radius); g <= std::min(last, f + radius); ++g) {
            const double w = std::exp(-0.5 * (g - f) * (g - f) / (sigma * sigma));
            sum += w * shift[size_t(g - first)];
            total += w;
        }
        moved[size_t(f - first)] = smooth(double(edgeOf(f) + 1) / (radius + 1)) * sum / total;
    }
    // Where each foot goes: on the ground its pin; in the air it moves with the body as the
    // clip moves it, carrying a correction that turns smoothly from the one it left the ground
    // with to the one it lands with (the swing absorbs the difference, nothing pops), let go
    // over kReleaseSeconds where no hold comes before or after. The hold fades in and out at
    // the warp's ends, where the warp itself fades to nothing.
    std::array<std::vector<Vector3d>, 2> targets;
    for (size_t side = 0; side < 2; ++side) {
        const std::vector<Run> &mine = runs[side];
        if (mine.empty())
            continue; // a foot never on the ground goes with the body
        targets[side].resize(size_t(span));
        auto carried = [&](int f) {
            return loose[size_t(f - first)][side] + moved[size_t(f - first)];
        };
        size_t next = 0; // the first run that ends at f or later
        for (int f = first; f <= last; ++f) {
            while (next < mine.size() && mine[next].to < f)
                ++next;
            Vector3d target = carried(f);
            if (next < mine.size() && mine[next].from <= f) {
                target = mine[next].pin;
            } else if (next == 0) {
                const double away = mine[0].from - f;
                target +=
                    (1 - smooth(away / (release + 1))) * (mine[0].pin - carried(mine[0].from));
            } else if (next == mine.size()) {
                const double away = f - mine.back().to;
                target += (1 - smooth(away / (release + 1))) *
                          (mine.back().pin - carried(mine.back().to));
            } else {
                const Run &left = mine[next - 1], &right = mine[next];
                const double t = smooth(double(f - left.to) / (right.from - left.to));
                target +=
                    (1 - t) * (left.pin - carried(left.to)) + t * (right.pin - carried(right.from));
            }
            const double keep = smooth(double(edgeOf(f) + 1) / fade);
            targets[side][size_t(f - first)] = keep * target + (1 - keep) * carried(f);
        }
    }
    for (int f = first; f <= last; ++f) {
        bent.rootTranslation(f) += moved[size_t(f - first)];
        for (size_t side = 0; side < 2; ++side)
            if (!runs[side].empty())
                reachWithLeg(bent, f, legs[side], targets[side][size_t(f - first)], bends[side]);
    }
}

} // namespace ms
