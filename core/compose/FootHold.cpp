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
    const LegJoints legs[2] = {{map.joint(StickJoint::LeftHip), map.joint(StickJoint::LeftKnee),
                                map.joint(StickJoint::LeftAnkle)},
                               {map.joint(StickJoint::RightHip), map.joint(StickJoint::RightKnee),
                                map.joint(StickJoint::RightAnkle)}};
    const Vector3d bends[2] = {kneeBendOf(clip, legs[0]), kneeBendOf(clip, legs[1])};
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
    // Per frame and foot: where it is held and how firmly (0..1, less only at the warp's ends,
    // where the warp itself fades to nothing; not where it runs off the clip's end). On the
    // ground a foot stays on its pin; in the air it moves as the clip moves it, carrying a
    // correction that turns smoothly from the one it had when it left the ground to the one it
    // needs where it lands, so the swing absorbs the difference and nothing pops.
    std::array<std::vector<double>, 2> held;
    std::array<std::vector<Vector3d>, 2> pinned;
    for (size_t side = 0; side < 2; ++side) {
        held[side].assign(size_t(span), 0.0);
        pinned[side].assign(size_t(span), Vector3d::Zero());
        struct Run
        {
            int from, to;
            Vector3d pin, landing, leaving; // the corrections where it lands and leaves
        };
        std::vector<Run> runs;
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
            const Vector3d pin = loose[size_t(at - first)][side];
            runs.push_back({a, b, pin, pin - loose[size_t(a - first)][side],
                            pin - loose[size_t(b - first)][side]});
            a = b + 1;
        }
        if (runs.empty())
            continue;
        size_t next = 0; // the first run that ends at f or later
        for (int f = first; f <= last; ++f) {
            while (next < runs.size() && runs[next].to < f)
                ++next;
            const Vector3d &here = loose[size_t(f - first)][side];
            Vector3d target;
            if (next < runs.size() && runs[next].from <= f) {
                target = runs[next].pin;
            } else if (next == 0) {
                const double away = runs[0].from - f;
                target = here + (1 - smooth(away / (release + 1))) * runs[0].landing;
            } else if (next == runs.size()) {
                const double away = f - runs.back().to;
                target = here + (1 - smooth(away / (release + 1))) * runs.back().leaving;
            } else {
                const Run &left = runs[next - 1], &right = runs[next];
                const double t = double(f - left.to) / (right.from - left.to);
                target = here + (1 - smooth(t)) * left.leaving + smooth(t) * right.landing;
            }
            const int edge =
                std::min(first > 0 ? f - first : frames, last < frames - 1 ? last - f : frames);
            held[side][size_t(f - first)] = smooth(double(edge + 1) / fade);
            pinned[side][size_t(f - first)] = target;
        }
    }
    // The body's shift along the floor: the held feet's mean drift from their pins.
    std::vector<Vector3d> shift(size_t(span), Vector3d::Zero());
    for (size_t i = 0; i < size_t(span); ++i) {
        double total = 0;
        for (size_t side = 0; side < 2; ++side) {
            if (held[side][i] <= 0)
                continue;
            shift[i] += held[side][i] * (pinned[side][i] - loose[i][side]);
            total += held[side][i];
        }
        shift[i] /= std::max(1.0, total);
        shift[i].y() = 0;
    }
    // Smoothed, and faded out at the warp's ends as the holds are, so the body keeps the
    // clip's own bent where the warp ends.
    const double sigma = std::max(1.0, kShiftSmoothingSeconds * clip.fps());
    const int radius = int(std::ceil(3 * sigma));
    for (int f = first; f <= last; ++f) {
        Vector3d sum = Vector3d::Zero();
        double total = 0;
        for (int g = std::max(first, f - radius); g <= std::min(last, f + radius); ++g) {
            const double w = std::exp(-0.5 * (g - f) * (g - f) / (sigma * sigma));
            sum += w * shift[size_t(g - first)];
            total += w;
        }
        const int edge =
            std::min(first > 0 ? f - first : frames, last < frames - 1 ? last - f : frames);
        const Vector3d moved = smooth(double(edge + 1) / (radius + 1)) * sum / total;
        bent.rootTranslation(f) += moved;
        for (size_t side = 0; side < 2; ++side) {
            const double keep = held[side][size_t(f - first)];
            if (keep <= 0)
                continue;
            const Vector3d now = loose[size_t(f - first)][side] + moved;
            const Vector3d target = keep * pinned[side][size_t(f - first)] + (1 - keep) * now;
            reachWithLeg(bent, f, legs[side], target, bends[side]);
        }
    }
}

} // namespace ms
