#pragma once

#include "analysis/PoseFeatures.h"

#include <vector>

namespace ms {

// The search's inner loop: the weighted L1 distance of a query keyframe (the best of its pose
// hypotheses) to the normalised feature rows of a motion. Every search computes it for every
// keyframe of the database and every query keyframe, so it has a kernel per instruction set,
// chosen once for the machine it runs on (AVX2 + FMA where the CPU has them, else portable
// code the compiler vectorises for the baseline x86-64 or ARM target).
class FeatureDistance
{
public:
    enum class Kernel { Portable, Avx2 };

    // hypotheses[i]: query keyframe i's normalised poses; weights: one per feature, applied as
    // sum(w * |h - row|) / kFeatureCount. A NaN feature (a limb a partial figure leaves out)
    // is left out, and the hypothesis's other weights scaled up to the same sum.
    FeatureDistance(const std::vector<std::vector<FeatureVector>> &hypotheses,
                    const std::vector<float> &weights, Kernel kernel = bestKernel());

    int queryLength() const { return m_queryLength; }
    Kernel kernel() const { return m_kernel; }

    // out[i * stride + j] = distance of query keyframe i to rows[j], j < rowCount (rows:
    // rowCount x kFeatureCount floats, stride >= rowCount). Computing every query keyframe
    // over many rows at once keeps the vector lanes full; scratch is reused between calls.
    void matrix(const float *rows, int rowCount, float *out, size_t stride,
                std::vector<float> &scratch) const;
    // The same for one query keyframe and one row.
    float distance(int i, const float *row) const;

    static Kernel bestKernel();
    static const char *kernelName(Kernel kernel);

    // Hypotheses and weights laid out for the kernels: features 0-15, then 13-20 again, so
    // that a row of 21 floats is read as two 8-float packets and one more starting at 13,
    // every load inside the row; the weights of the repeated 13-15 are zero.
    static constexpr int kStride = 24;
    static constexpr int kTailOffset = 13;

private:
    int m_queryLength = 0;
    Kernel m_kernel = Kernel::Portable;
    static void portable(const float *poses, const float *weights, int poseCount, const float *rows,
                         int rowCount, float *out, size_t stride);

    std::vector<int> m_firstHypothesis; // per query keyframe, into m_poses (one more at the end)
    bool m_oneHypothesisEach = true;
    std::vector<float> m_poses;   // kStride per hypothesis
    std::vector<float> m_weights; // kStride per hypothesis, already divided by kFeatureCount
};

// The AVX2 kernel, in its own translation unit so that only it is compiled for AVX2:
// out[p * stride + j] = distance of pose p (weighed by its own kStride weights) to rows[j].
void avx2Distances(const float *poses, const float *weights, int poseCount, const float *rows,
                   int rowCount, float *out, size_t stride);

} // namespace ms
