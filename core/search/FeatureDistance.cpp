#include "search/FeatureDistance.h"

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <limits>

namespace ms {

static_assert(FeatureDistance::kTailOffset + 8 == kFeatureCount,
              "the last packet ends with the row");

FeatureDistance::FeatureDistance(const std::vector<std::vector<FeatureVector>> &hypotheses,
                                 const std::vector<float> &weights, Kernel kernel)
    : m_queryLength(int(hypotheses.size())), m_kernel(kernel)
{
    if (kernel == Kernel::Avx2 && bestKernel() != Kernel::Avx2)
        m_kernel = Kernel::Portable; // asked for on a CPU (or build) without it
    auto laidOut = [](const float *features, float *out) {
        std::copy(features, features + 16, out);
        std::copy(features + kTailOffset, features + kFeatureCount, out + 16);
    };
    double allWeights = 0;
    for (int k = 0; k < kFeatureCount; ++k)
        allWeights += weights[size_t(k)];
    for (const std::vector<FeatureVector> &keyframe : hypotheses) {
        m_oneHypothesisEach = m_oneHypothesisEach && keyframe.size() == 1;
        m_firstHypothesis.push_back(int(m_poses.size() / kStride));
        for (const FeatureVector &h : keyframe) {
            // A feature a partial figure does not draw (NaN) weighs nothing, and the others
            // weigh more, so that its distances stay those of a whole pose.
            FeatureVector pose = h, w{};
            double present = 0;
            for (int k = 0; k < kFeatureCount; ++k) {
                if (std::isnan(pose[k])) {
                    pose[k] = 0;
                    continue;
                }
                w[k] = weights[size_t(k)];
                present += w[k];
            }
            const float gain = present > 0 ? float(allWeights / present) : 0.0f;
            for (float &v : w)
                v = v * gain / float(kFeatureCount);
            m_poses.resize(m_poses.size() + kStride);
            m_weights.resize(m_weights.size() + kStride);
            laidOut(pose.data(), &m_poses[m_poses.size() - kStride]);
            float *laidWeights = &m_weights[m_weights.size() - kStride];
            laidOut(w.data(), laidWeights);
            std::fill(laidWeights + 16, laidWeights + 16 + (16 - kTailOffset), 0.0f); // 13-15 once
        }
    }
    m_firstHypothesis.push_back(int(m_poses.size() / kStride));
}

void FeatureDistance::matrix(const float *rows, int rowCount, float *out, size_t stride,
                             std::vector<float> &scratch) const
{
    // With one pose per query keyframe (query by example) the kernel writes the result
    // directly; sketches' hypotheses go through scratch and keep each keyframe's best.
    const int poseCount = int(m_poses.size() / kStride);
    float *perPose = out;
    if (!m_oneHypothesisEach) {
        scratch.resize(size_t(poseCount) * stride);
        perPose = scratch.data();
    }
#if defined(MOTIONSKETCH_HAVE_AVX2_KERNEL)
    if (m_kernel == Kernel::Avx2)
        avx2Distances(m_poses.data(), m_weights.data(), poseCount, rows, rowCount, perPose, stride);
    else
#endif
        portable(m_poses.data(), m_weights.data(), poseCount, rows, rowCount, perPose, stride);
    if (m_oneHypothesisEach)
        return;
    for (int i = 0; i < m_queryLength; ++i) {
        float *o = out + size_t(i) * stride;
        const int first = m_firstHypothesis[i], last = m_firstHypothesis[i + 1];
        if (first == last)
            std::fill(o, o + rowCount, std::numeric_limits<float>::infinity());
        else
            std::copy(perPose + size_t(first) * stride, perPose + size_t(first) * stride + rowCount,
                      o);
        for (int h = first + 1; h < last; ++h) {
            const float *p = perPose + size_t(h) * stride;
            for (int j = 0; j < rowCount; ++j)
                o[j] = std::min(o[j], p[j]);
        }
    }
}

float FeatureDistance::distance(int i, const float *row) const
{
    float best = std::numeric_limits<float>::infinity();
    for (int h = m_firstHypothesis[i]; h < m_firstHypothesis[i + 1]; ++h) {
        float d = 0;
        portable(m_poses.data() + size_t(h) * kStride, m_weights.data() + size_t(h) * kStride, 1,
                 row, 1, &d, 1);
        best = std::min(best, d);
    }
    return best;
}

void FeatureDistance::portable(const float *poses, const float *weights, int poseCount,
                               const float *rows, int rowCount, float *out, size_t stride)
{
    // Eigen's fixed-size packets vectorise for whatever the baseline target has (SSE2, NEON).
    using Packet = Eigen::Array<float, 16, 1>;
    using Tail = Eigen::Array<float, 8, 1>;
    for (int h = 0; h < poseCount; ++h) {
        const Eigen::Map<const Packet> w0(weights + size_t(h) * kStride);
        const Eigen::Map<const Tail> w1(weights + size_t(h) * kStride + 16);
        const float *p = poses + size_t(h) * kStride;
        const Eigen::Map<const Packet> p0(p);
        const Eigen::Map<const Tail> p1(p + 16);
        for (int j = 0; j < rowCount; ++j) {
            const float *row = rows + size_t(j) * kFeatureCount;
            out[size_t(h) * stride + j] =
                (w0 * (p0 - Eigen::Map<const Packet>(row)).abs()).sum() +
                (w1 * (p1 - Eigen::Map<const Tail>(row + kTailOffset)).abs()).sum();
        }
    }
}

FeatureDistance::Kernel FeatureDistance::bestKernel()
{
#if defined(MOTIONSKETCH_HAVE_AVX2_KERNEL)
    static const bool avx2 = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
    if (avx2)
        return Kernel::Avx2;
#endif
    return Kernel::Portable;
}

const char *FeatureDistance::kernelName(Kernel kernel)
{
    return kernel == Kernel::Avx2 ? "avx2" : "portable";
}

} // namespace ms
