#include "compose/TimeWarp.h"

#include "motion/Resample.h"

#include <QCoreApplication>

#include <algorithm>
#include <cmath>

namespace ms {

namespace {

struct Tr
{
    Q_DECLARE_TR_FUNCTIONS(TimeWarp)
};

} // namespace

Result<TimeMap> TimeMap::through(const std::vector<double> &keys, const std::vector<double> &times,
                                 int inputFrames, double slowest, double fastest)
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
    for (size_t i = 0; i < keys.size(); ++i) {
        const double dx = keys[i] - map.m_x.back();
        const double asked = times[i];
        double at = map.m_u.back();
        if (dx > 0) {
            // The speed the stretch up to this key would need, within the bounds.
            const double du = asked - map.m_u.back();
            const double speed = du > 0 ? std::clamp(dx / du, slowest, fastest) : fastest;
            at += dx / speed;
            map.m_u.push_back(at);
            map.m_x.push_back(keys[i]);
        }
        if (std::abs(at - asked) > 0.5)
            map.m_notes << Tr::tr("keyframe %1 plays at frame %2, not %3: its clip would have to "
                                  "play faster than %4x or slower than %5x")
                               .arg(i + 1)
                               .arg(std::lround(at))
                               .arg(std::lround(asked))
                               .arg(fastest)
                               .arg(slowest);
        map.m_keyTimes.push_back(at);
    }
    // After the last key the clip plays at its own speed.
    if (inputFrames - 1 > map.m_x.back()) {
        map.m_u.push_back(map.m_u.back() + (inputFrames - 1 - map.m_x.back()));
        map.m_x.push_back(inputFrames - 1);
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
                                      double head, int inputFrames)
{
    if (!keys.empty() && keys.size() == times.size()) {
        const double shift = (head >= 0 ? head : keys.front()) - times.front();
        for (double &t : times)
            t += shift;
    }
    return through(keys, times, inputFrames);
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

Motion timeWarped(const Motion &motion, const TimeMap &map)
{
    Motion out(motion.skeleton(), motion.fps(), map.outputFrames());
    out.setName(motion.name());
    for (int f = 0; f < out.frameCount(); ++f)
        sampleInto(motion, map.input(f), out, f);
    return out;
}

} // namespace ms
