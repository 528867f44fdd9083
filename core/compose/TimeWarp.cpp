#include "compose/TimeWarp.h"

#include "compose/TransitionQuality.h"
#include "motion/Resample.h"

#include <QCoreApplication>

#include <algorithm>
#include <cmath>
#include <limits>

namespace ms {

namespace {

struct Tr
{
    Q_DECLARE_TR_FUNCTIONS(TimeWarp)
};

// Each input step j (frame j to j + 1) that input frames from..to cover: visit(j, end,
// covered), where the covering ends and how much of the step it covers.
template <class Visit> void forEachStep(double from, double to, Visit visit)
{
    for (int j = int(std::floor(from)); j < to; ++j) {
        const double end = std::min(to, j + 1.0);
        if (const double covered = end - std::max(from, double(j)); covered > 0)
            visit(j, end, covered);
    }
}

// The output frames input frames from..to take when each step j plays at rate(j) input frames
// per output frame.
template <class Rate> double playingTime(double from, double to, Rate rate)
{
    double time = 0;
    forEachStep(from, to, [&](int j, double, double covered) { time += covered / rate(j); });
    return time;
}

} // namespace

Result<TimeMap> TimeMap::through(const std::vector<double> &keys, const std::vector<double> &times,
                                 int inputFrames, double slowest, double fastest,
                                 const std::vector<double> &stepLimits,
                                 const std::vector<int> &keyNumbers)
{
    using R = Result<TimeMap>;
    if (keys.empty() || keys.size() != times.size())
        return R::failure(
            Tr::tr("%1 keyframes need as many times, not %2").arg(keys.size()).arg(times.size()));
    if (inputFrames < 1)
        return R::failure(Tr::tr("there are no frames to retime"));
    if (!(slowest > 0) || !(fastest >= slowest))
        return R::failure(
            Tr::tr("the speeds allowed, %1x to %2x, are no range").arg(slowest).arg(fastest));
    if (!stepLimits.empty() && stepLimits.size() != size_t(inputFrames - 1))
        return R::failure(Tr::tr("%1 frames need %2 speed limits, not %3")
                              .arg(inputFrames)
                              .arg(inputFrames - 1)
                              .arg(stepLimits.size()));
    std::vector<double> limit(stepLimits.size());
    for (size_t j = 0; j < limit.size(); ++j) {
        if (std::isnan(stepLimits[j]))
            return R::failure(Tr::tr("the speed limit of frame %1 is no number").arg(j));
        limit[j] = std::clamp(stepLimits[j], slowest, fastest);
    }
    for (size_t i = 0; i < keys.size(); ++i) {
        if (!std::isfinite(keys[i]) || !std::isfinite(times[i]) || keys[i] < 0 ||
            keys[i] > inputFrames - 1 || times[i] < 0)
            return R::failure(Tr::tr("keyframe %1 is outside the clip (frame %2 at %3)")
                                  .arg(i + 1)
                                  .arg(keys[i])
                                  .arg(times[i]));
        if (i > 0 && (keys[i] <= keys[i - 1] || times[i] < times[i - 1]))
            return R::failure(
                Tr::tr("keyframe %1 does not come after keyframe %2").arg(i + 1).arg(i));
    }
    TimeMap map;
    map.m_u = {0};
    map.m_x = {0};
    // Step j played at `speed` where its limit allows.
    auto rate = [&limit](int j, double speed) { return std::min(limit[size_t(j)], speed); };
    // Plays input frames up to `to` so, a knot at each frame.
    auto playLimited = [&](double to, double speed) {
        forEachStep(map.m_x.back(), to, [&](int j, double end, double covered) {
            map.m_u.push_back(map.m_u.back() + covered / rate(j, speed));
            map.m_x.push_back(end);
        });
    };
    for (size_t i = 0; i < keys.size(); ++i) {
        const double from = map.m_x.back();
        const double dx = keys[i] - from;
        const double asked = times[i];
        double at = map.m_u.back();
        bool heldByJoints = false;
        if (dx > 0) {
            // The speed the stretch up to this key would need, within the bounds.
            const double du = asked - map.m_u.back();
            const double speed = du > 0 ? std::clamp(dx / du, slowest, fastest) : fastest;
            if (limit.empty()) {
                at += dx / speed;
                map.m_u.push_back(at);
                map.m_x.push_back(keys[i]);
            } else {
                // The fast moves play at their limits, the rest faster to make up the time:
                // the one speed s at which the stretch, each step at min(limit, s), takes du.
                auto time = [&](double s) {
                    return playingTime(from, keys[i], [&](int j) { return rate(j, s); });
                };
                double s = fastest;
                if (du > 0 && time(fastest) < du) {
                    double low = speed;
                    for (int n = 0; n < 60; ++n) {
                        const double mid = 0.5 * (low + s);
                        (time(mid) > du ? low : s) = mid;
                    }
                }
                heldByJoints = du > 0 && dx / du <= fastest;
                playLimited(keys[i], s);
                at = map.m_u.back();
            }
        }
        if (std::abs(at - asked) > 0.5) {
            const int number = i < keyNumbers.size() ? keyNumbers[i] : int(i) + 1;
            const int off = int(std::lround(std::abs(at - asked)));
            const QString when = at > asked
                                     ? Tr::tr("keyframe %1 plays %n frame(s) late", "", off)
                                     : Tr::tr("keyframe %1 plays %n frame(s) early", "", off);
            if (heldByJoints)
                map.m_notes << Tr::tr("%1: sooner, a joint would move faster than it ever does in "
                                      "its clip")
                                   .arg(when.arg(number));
            else
                map.m_notes << Tr::tr("%1: its clip would have to play faster than %2x or slower "
                                      "than %3x")
                                   .arg(when.arg(number))
                                   .arg(fastest)
                                   .arg(slowest);
        }
        map.m_keyTimes.push_back(at);
    }
    // After the last key the clip plays at its own speed (slower where its limits say so).
    if (inputFrames - 1 > map.m_x.back()) {
        if (!limit.empty()) {
            playLimited(inputFrames - 1, 1.0);
        } else {
            map.m_u.push_back(map.m_u.back() + (inputFrames - 1 - map.m_x.back()));
            map.m_x.push_back(inputFrames - 1);
        }
    }
    // Slopes of a monotone cubic (Fritsch–Butland): a weighted harmonic mean of the two
    // stretches' speeds inside, each end's own speed at the ends. Every speed is positive, so
    // the curve rises everywhere and never overshoots a key.
    const size_t n = map.m_u.size();
    map.m_slope.assign(n, 1.0);
    std::vector<double> h(n > 1 ? n - 1 : 0), delta(h.size());
    for (size_t j = 0; j + 1 < n; ++j) {
        h[j] = map.m_u[j + 1] - map.m_u[j];
        delta[j] = (map.m_x[j + 1] - map.m_x[j]) / h[j];
    }
    if (n > 1) {
        map.m_slope.front() = delta.front();
        map.m_slope.back() = delta.back();
    }
    for (size_t j = 1; j + 1 < n; ++j)
        map.m_slope[j] = 3 * (h[j - 1] + h[j]) /
                         ((2 * h[j] + h[j - 1]) / delta[j - 1] + (h[j] + 2 * h[j - 1]) / delta[j]);
    return map;
}

Result<TimeMap> TimeMap::fromFirstKey(const std::vector<double> &keys, std::vector<double> times,
                                      double head, int inputFrames,
                                      const std::vector<double> &stepLimits,
                                      const std::vector<int> &keyNumbers)
{
    if (!keys.empty() && keys.size() == times.size()) {
        // Played as captured, the head takes its own frames, or longer where it is limited.
        double own = keys.front();
        if (head < 0 && stepLimits.size() == size_t(inputFrames - 1) && keys.front() > 0)
            own = playingTime(0, std::min(keys.front(), double(inputFrames - 1)), [&](int j) {
                return std::clamp(stepLimits[size_t(j)], kSlowest, 1.0);
            });
        const double shift = (head >= 0 ? head : own) - times.front();
        for (double &t : times)
            t += shift;
    }
    return through(keys, times, inputFrames, kSlowest, kFastest, stepLimits, keyNumbers);
}

Result<TimeMap> TimeMap::belowPeak(const std::vector<double> &keys,
                                   const std::vector<double> &times, double head,
                                   const Motion &played, double peak, Motion *warped,
                                   const std::vector<int> &keyNumbers)
{
    constexpr int kRounds = 4;
    std::vector<double> limits = stepLimits(played, peak);
    Result<TimeMap> map = fromFirstKey(keys, times, head, played.frameCount(), limits, keyNumbers);
    for (int round = 0; map; ++round) {
        // A map too long to play is the caller's to refuse, before anything is made of it.
        if (double(map->outputFrames()) * played.jointCount() > double(Motion::kMaxSamples))
            break;
        Motion now = timeWarped(played, *map);
        bool tightened = false;
        if (round < kRounds) {
            const std::vector<double> steps = largestSteps(now);
            for (size_t u = 0; u < steps.size(); ++u) {
                if (steps[u] <= peak * (1 + kOverPeak))
                    continue;
                const double from = map->input(double(u)), to = map->input(double(u + 1));
                const double slower = (to - from) * peak / steps[u];
                for (int j = int(std::floor(from)); j < to && size_t(j) < limits.size(); ++j) {
                    if (slower < limits[size_t(j)] && limits[size_t(j)] > kSlowest) {
                        limits[size_t(j)] = slower;
                        tightened = true;
                    }
                }
            }
        }
        if (!tightened) {
            if (warped)
                *warped = std::move(now);
            break;
        }
        map = fromFirstKey(keys, times, head, played.frameCount(), limits, keyNumbers);
    }
    return map;
}

double TimeMap::input(double u) const
{
    if (m_u.size() < 2 || u <= 0)
        return 0;
    if (u >= m_u.back())
        return m_x.back();
    const size_t j = size_t(std::upper_bound(m_u.begin(), m_u.end(), u) - m_u.begin()) - 1;
    const double h = m_u[j + 1] - m_u[j];
    const double t = (u - m_u[j]) / h;
    const double t2 = t * t, t3 = t2 * t;
    const double x = (2 * t3 - 3 * t2 + 1) * m_x[j] + (t3 - 2 * t2 + t) * h * m_slope[j] +
                     (-2 * t3 + 3 * t2) * m_x[j + 1] + (t3 - t2) * h * m_slope[j + 1];
    return std::clamp(x, m_x.front(), m_x.back());
}

double TimeMap::output(double x) const
{
    if (m_u.size() < 2 || x <= 0)
        return 0;
    if (x >= m_x.back())
        return m_u.back();
    double low = 0, high = m_u.back();
    for (int i = 0; i < 60; ++i) {
        const double mid = 0.5 * (low + high);
        (input(mid) < x ? low : high) = mid;
    }
    return 0.5 * (low + high);
}

int TimeMap::outputFrames() const
{
    // Up to the frame that shows the input's last one (a last key at a fractional time ends
    // the map between frames: the frame after it is the clip's last).
    return int(std::ceil(m_u.back() - 1e-6)) + 1;
}

std::vector<double> stepLimits(const Motion &played, double peak)
{
    // Each step is held to the limit of the fastest within two of it: the curve eases from one
    // speed to the next over neighbouring steps, and would otherwise carry a faster speed into
    // the fast step.
    const std::vector<double> steps = largestSteps(played);
    std::vector<double> limits(steps.size());
    for (size_t j = 0; j < steps.size(); ++j) {
        double fastest = 0;
        for (size_t k = j > 2 ? j - 2 : 0; k < std::min(steps.size(), j + 3); ++k)
            fastest = std::max(fastest, steps[k]);
        limits[j] = fastest > 1e-12 ? peak / fastest : std::numeric_limits<double>::max();
    }
    return limits;
}

Motion timeWarped(const Motion &motion, const TimeMap &map)
{
    Motion out(motion.skeleton(), motion.fps(), map.outputFrames());
    out.setName(motion.name());
    for (int f = 0; f < out.frameCount(); ++f)
        sampleInto(motion, map.input(f), out, f);
    return out;
}

} // namespace ms
