#include "analysis/KeyframeExtractor.h"

#include <algorithm>
#include <cmath>

namespace ms {

std::vector<double> jointSpeed(const std::vector<StickPose> &poses, double fps,
                               double smoothingSeconds)
{
    const int n = int(poses.size());
    std::vector<double> speed(n, 0.0);
    if (n < 2)
        return speed;
    for (int f = 0; f < n; ++f) {
        const int a = std::max(0, f - 1), b = std::min(n - 1, f + 1);
        double sum = 0;
        for (int j = 0; j < kStickJointCount; ++j)
            sum += (poses[b][j] - poses[a][j]).norm();
        speed[f] = sum * fps / (b - a);
    }
    const double sigma = smoothingSeconds * fps;
    if (sigma < 0.3)
        return speed;
    // No wider than the clip: a kernel past both ends weighs nothing more, and a frame rate
    // beyond any capture (a file's claim) would overflow the count.
    const int radius = int(std::min(std::ceil(3 * sigma), double(n)));
    std::vector<double> kernel(2 * radius + 1);
    for (int k = -radius; k <= radius; ++k)
        kernel[k + radius] = std::exp(-0.5 * k * k / (sigma * sigma));
    std::vector<double> smooth(n);
    for (int f = 0; f < n; ++f) {
        double sum = 0, weight = 0;
        for (int k = -radius; k <= radius; ++k) {
            const int g = f + k;
            if (g < 0 || g >= n)
                continue;
            sum += kernel[k + radius] * speed[g];
            weight += kernel[k + radius];
        }
        smooth[f] = sum / weight;
    }
    return smooth;
}

std::vector<int> extractKeyframes(const std::vector<StickPose> &poses, double fps,
                                  const KeyframeParameters &parameters)
{
    const int n = int(poses.size());
    if (n == 0)
        return {};
    if (n == 1)
        return {0};
    const std::vector<double> speed = jointSpeed(poses, fps, parameters.smoothingSeconds);
    // In frames, and no more than the clip has (as above).
    auto frames = [n](double seconds, double rate) {
        return int(std::clamp(std::round(seconds * rate), 0.0, double(n)));
    };
    const int minGap = std::max(1, frames(parameters.minSpacing, fps));
    const int maxGap = std::max(minGap, frames(parameters.maxSpacing, fps));

    // Candidates in order of importance: speed minima, slowest first, then extreme poses,
    // farthest from the clip's mean pose first.
    struct Candidate
    {
        int frame;
        double priority; // lower is more important
    };
    std::vector<Candidate> minima, extremes;
    for (int f = 1; f + 1 < n; ++f)
        if (speed[f] <= speed[f - 1] && speed[f] < speed[f + 1])
            minima.push_back({f, speed[f]});
    if (parameters.extremePoses) {
        StickPose mean;
        mean.fill(Eigen::Vector3d::Zero());
        for (const StickPose &p : poses)
            for (int j = 0; j < kStickJointCount; ++j)
                mean[j] += p[j] / n;
        std::vector<double> distance(n);
        for (int f = 0; f < n; ++f) {
            distance[f] = 0;
            for (int j = 0; j < kStickJointCount; ++j)
                distance[f] += (poses[f][j] - mean[j]).norm();
        }
        for (int f = 1; f + 1 < n; ++f)
            if (distance[f] >= distance[f - 1] && distance[f] > distance[f + 1])
                extremes.push_back({f, -distance[f]});
    }
    auto byPriority = [](const Candidate &a, const Candidate &b) {
        return a.priority < b.priority;
    };
    std::sort(minima.begin(), minima.end(), byPriority);
    std::sort(extremes.begin(), extremes.end(), byPriority);

    std::vector<int> keys{0, n - 1};
    auto farFromAll = [&](int frame) {
        for (int k : keys)
            if (std::abs(k - frame) < minGap)
                return false;
        return true;
    };
    for (const std::vector<Candidate> *list : {&minima, &extremes})
        for (const Candidate &c : *list)
            if (farFromAll(c.frame))
                keys.push_back(c.frame);
    std::sort(keys.begin(), keys.end());
    keys.erase(std::unique(keys.begin(), keys.end()), keys.end());

    // Fill gaps longer than the maximum spacing at their slowest frame (or their middle).
    for (size_t i = 0; i + 1 < keys.size();) {
        const int a = keys[i], b = keys[i + 1];
        if (b - a <= maxGap) {
            ++i;
            continue;
        }
        int best = (a + b) / 2;
        for (int f = a + minGap; f <= b - minGap; ++f)
            if (speed[f] < speed[best])
                best = f;
        if (best - a < minGap || b - best < minGap)
            best = (a + b) / 2;
        keys.insert(keys.begin() + i + 1, best);
    }
    return keys;
}

} // namespace ms
