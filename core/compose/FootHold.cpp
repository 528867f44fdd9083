#include "compose/FootHold.h"

#include "compose/FootContact.h"
#include "compose/LegIk.h"
#include "compose/TransitionQuality.h"
#include "motion/ForwardKinematics.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace ms {

using Eigen::Vector3d;

void FootHold::hold(Motion &bent, const Motion &clip, const HumanoidMap &map,
                    const std::vector<int> &keys, const std::function<double(int)> &weight,
                    int first, int last)
{
    hold(bent, clip, map, keys, weight, first, last, kneeBendsOf(clip, legsOf(map)),
         largestStep(clip));
}

void FootHold::hold(Motion &bent, const Motion &clip, const HumanoidMap &map,
                    const std::vector<int> &keys, const std::function<double(int)> &weight,
                    int first, int last, const std::array<Vector3d, 2> &bends, double peak)
{
    const std::array<std::vector<bool>, 2> planted = FootContact::plantedFeet(clip);
    if (planted[0].empty() || last < first)
        return;
    const int frames = clip.frameCount();
    const int fade = std::max(2, int(std::lround(kEdgeSeconds * clip.fps())));
    const int release = std::max(2, int(std::lround(kReleaseSeconds * clip.fps())));
    const std::array<LegJoints, 2> legs = legsOf(map);
    // The frames a smoothstep needs to move a foot `distance` no faster than kFadeSpeedShare of
    // the clip's fastest joint (its steepest step is 1.5 times the mean).
    auto framesFor = [peak](double distance) {
        return peak > 0 ? 1.5 * distance / (kFadeSpeedShare * peak) : 0.0;
    };
    auto smooth = [](double t) {
        t = std::clamp(t, 0.0, 1.0);
        return t * t * (3 - 2 * t);
    };
    const int span = last - first + 1;
    std::vector<std::array<Vector3d, 2>> loose(size_t(span), {Vector3d::Zero(), Vector3d::Zero()});
    std::vector<std::array<Vector3d, 2>> hips = loose;
    for (int f = first; f <= last; ++f) {
        const std::vector<Vector3d> p = worldPositions(bent, f);
        for (size_t side = 0; side < 2; ++side) {
            loose[size_t(f - first)][side] = p[size_t(legs[side].ankle)];
            hips[size_t(f - first)][side] = p[size_t(legs[side].hip)];
        }
    }
    // Each foot's planted runs within the warp. A run holds its foot where the bent motion has
    // it at the run's keys, gliding from one key's place to the next between them (two drawn
    // stances of one planted foot can differ); a run with no key holds it where the bent motion
    // has it at the run's heaviest frame.
    struct Run
    {
        int from, to;
        std::vector<std::pair<int, Vector3d>> pins; // frame, place; by frame
        Vector3d at(int f, const std::function<double(double)> &ease) const
        {
            if (f <= pins.front().first)
                return pins.front().second;
            for (size_t i = 1; i < pins.size(); ++i)
                if (f < pins[i].first) {
                    const auto &[f0, p0] = pins[i - 1];
                    const auto &[f1, p1] = pins[i];
                    return p0 + ease(double(f - f0) / (f1 - f0)) * (p1 - p0);
                }
            return pins.back().second;
        }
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
            Run run{a, b, {}};
            for (const int key : keys)
                if (key >= a && key <= b)
                    run.pins.push_back({key, loose[size_t(key - first)][side]});
            if (run.pins.empty()) {
                int at = a;
                double heaviest = weight(a);
                for (int f = a + 1; f <= b; ++f)
                    if (const double w = weight(f); w > heaviest) {
                        at = f;
                        heaviest = w;
                    }
                run.pins.push_back({at, loose[size_t(at - first)][side]});
            }
            runs[side].push_back(std::move(run));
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
                shift[size_t(f - first)] += run.at(f, smooth) - loose[size_t(f - first)][side];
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
    // The keys are the drawn poses: there the body keeps its legs as bent. Near each key the
    // shift turns to the grounded feet's own drift there (none, when they are pinned at it).
    std::vector<std::pair<int, int>> near; // key, reach
    for (size_t i = 0; i < keys.size(); ++i) {
        if (keys[i] < first || keys[i] > last)
            continue;
        int reach = radius;
        if (i > 0)
            reach = std::min(reach, (keys[i] - keys[i - 1]) / 2);
        if (i + 1 < keys.size())
            reach = std::min(reach, (keys[i + 1] - keys[i]) / 2);
        near.push_back({keys[i], std::max(1, reach)});
    }
    auto nearness = [&](int f) {
        for (const auto &[key, reach] : near)
            if (std::abs(f - key) < reach)
                return std::pair<int, double>(key, smooth(1 - double(std::abs(f - key)) / reach));
        return std::pair<int, double>(-1, 0.0);
    };
    {
        std::vector<Vector3d> atKeys(size_t(span), Vector3d::Zero());
        for (int f = first; f <= last; ++f)
            if (const auto [key, b] = nearness(f); key >= 0 && grounded[size_t(key - first)] > 0)
                atKeys[size_t(f - first)] =
                    b * (shift[size_t(key - first)] - moved[size_t(key - first)]);
        for (int i = 0; i < span; ++i)
            moved[size_t(i)] += atKeys[size_t(i)];
    }
    // Where the bend has a foot once the body is shifted.
    auto carried = [&](size_t side, int f) {
        return Vector3d(loose[size_t(f - first)][side] + moved[size_t(f - first)]);
    };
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
        size_t next = 0; // the first run that ends at f or later
        for (int f = first; f <= last; ++f) {
            while (next < mine.size() && mine[next].to < f)
                ++next;
            Vector3d target = carried(side, f);
            if (next < mine.size() && mine[next].from <= f) {
                target = mine[next].at(f, smooth);
            } else if (next == 0) {
                const double away = mine[0].from - f;
                target += (1 - smooth(away / (release + 1))) *
                          (mine[0].at(mine[0].from, smooth) - carried(side, mine[0].from));
            } else if (next == mine.size()) {
                const double away = f - mine.back().to;
                target += (1 - smooth(away / (release + 1))) *
                          (mine.back().at(mine.back().to, smooth) - carried(side, mine.back().to));
            } else {
                const Run &left = mine[next - 1], &right = mine[next];
                const double t = smooth(double(f - left.to) / (right.from - left.to));
                target += (1 - t) * (left.at(left.to, smooth) - carried(side, left.to)) +
                          t * (right.at(right.from, smooth) - carried(side, right.from));
            }
            targets[side][size_t(f - first)] = target;
        }
        // The hold fades in and out at the warp's ends, slowly enough that the foot moves no
        // faster than a share of the clip's fastest joint on its way to or from its hold.
        // (As long as the largest correction within the fade needs: found in a few rounds, as
        // a longer fade takes in more frames.)
        auto fadeFrom = [&](int edge, int step) {
            double length = fade;
            for (int round = 0; round < 3; ++round) {
                double need = fade;
                for (int f = edge; f >= first && f <= last && std::abs(f - edge) < length;
                     f += step)
                    need = std::max(
                        need,
                        framesFor((targets[side][size_t(f - first)] - carried(side, f)).norm()));
                length = need;
            }
            return length;
        };
        const double fadeIn = fadeFrom(first, 1), fadeOut = fadeFrom(last, -1);
        for (int f = first; f <= last; ++f) {
            Vector3d &target = targets[side][size_t(f - first)];
            const double in = first > 0 ? smooth(double(f - first + 1) / fadeIn) : 1.0;
            const double out = last < frames - 1 ? smooth(double(last - f + 1) / fadeOut) : 1.0;
            const double keep = std::min(in, out);
            target = keep * target + (1 - keep) * carried(side, f);
        }
    }
    // About each key a foot the hold would move against the bend (one in the air, carrying a
    // correction) goes where the bend has it, turning there from its hold over the shift's reach
    // or half the way to the next key, whichever is shorter, and longer where the clip's speed
    // needs it (then it may follow the bend from one key to the next). A foot pinned at the key
    // is there already.
    for (size_t side = 0; side < 2; ++side) {
        if (runs[side].empty())
            continue;
        std::vector<std::pair<int, double>> releases; // key, reach
        for (const auto &[key, reach] : near) {
            const double away = (targets[side][size_t(key - first)] - carried(side, key)).norm();
            if (away > 1e-9)
                releases.push_back({key, std::max(double(reach), framesFor(away))});
        }
        for (int f = first; f <= last && !releases.empty(); ++f) {
            double free = 0;
            for (const auto &[key, reach] : releases)
                free = std::max(free, smooth(1 - std::abs(f - key) / reach));
            Vector3d &target = targets[side][size_t(f - first)];
            target += free * (carried(side, f) - target);
        }
    }
    // A hold never takes a foot further than a share of the leg from where the bend has it:
    // where the bend moves a planted foot far (a drawn kick or step the clip does not make),
    // holding it would fold the leg up under the body or stretch it out of reach, and the knee
    // would snap. The foot slides instead, the correction easing off smoothly past the share.
    const std::vector<Vector3d> rest = clip.skeleton().restPositions();
    for (size_t side = 0; side < 2; ++side) {
        if (runs[side].empty())
            continue;
        const double leg = (rest[size_t(legs[side].knee)] - rest[size_t(legs[side].hip)]).norm() +
                           (rest[size_t(legs[side].ankle)] - rest[size_t(legs[side].knee)]).norm();
        const double free = kFreeCorrection * leg, most = kMostCorrection * leg;
        // A leg folded up (the foot near the hip, as bent or as held) has no reach to hold a
        // foot with: the least move of the foot would swing the knee round. The hold lets go of
        // it, as slowly as the body passing over its foot allows: the least share kept within
        // kFoldSmoothingSeconds, averaged over as long.
        std::vector<double> kept(size_t(span), 1.0);
        for (int f = first; f <= last; ++f) {
            const Vector3d bentThere = carried(side, f);
            Vector3d &target = targets[side][size_t(f - first)];
            const double away = (target - bentThere).norm();
            if (away > free)
                target = bentThere +
                         (target - bentThere) *
                             (free + (most - free) * std::tanh((away - free) / (most - free))) /
                             away;
            const Vector3d hip = hips[size_t(f - first)][side] + moved[size_t(f - first)];
            const double open = std::min((bentThere - hip).norm(), (target - hip).norm()) / leg;
            kept[size_t(f - first)] = smooth((open - kFolded) / (2 * kFolded));
        }
        const int window = std::max(1, int(std::lround(kFoldSmoothingSeconds * clip.fps())));
        std::vector<double> least(size_t(span), 1.0);
        for (int i = 0; i < span; ++i)
            for (int j = std::max(0, i - window); j <= std::min(span - 1, i + window); ++j)
                least[size_t(i)] = std::min(least[size_t(i)], kept[size_t(j)]);
        for (int i = 0; i < span; ++i) {
            double sum = 0;
            int count = 0;
            for (int j = std::max(0, i - window); j <= std::min(span - 1, i + window); ++j, ++count)
                sum += least[size_t(j)];
            const Vector3d bentThere = carried(side, first + i);
            targets[side][size_t(i)] =
                bentThere + (sum / count) * (targets[side][size_t(i)] - bentThere);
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
