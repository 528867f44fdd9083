// Compiled only for x86-64 with GCC or Clang (core/CMakeLists.txt), and called only when the
// CPU reports AVX2 and FMA (FeatureDistance::bestKernel). The target attribute keeps every
// other function of the program at the baseline instruction set.

#include "search/FeatureDistance.h"

#include <immintrin.h>

namespace ms {

namespace {

#define MS_AVX2 __attribute__((target("avx2,fma")))

struct Pose
{
    __m256 p0, p1, p2;
};

// One row's weighted |pose - row|, left as 8 partial sums.
MS_AVX2 inline __m256 partial(const Pose &pose, const __m256 *w, const float *row)
{
    const __m256 sign = _mm256_set1_ps(-0.0f);
    const __m256 d0 = _mm256_andnot_ps(sign, _mm256_sub_ps(pose.p0, _mm256_loadu_ps(row)));
    const __m256 d1 = _mm256_andnot_ps(sign, _mm256_sub_ps(pose.p1, _mm256_loadu_ps(row + 8)));
    const __m256 d2 = _mm256_andnot_ps(
        sign, _mm256_sub_ps(pose.p2, _mm256_loadu_ps(row + FeatureDistance::kTailOffset)));
    return _mm256_fmadd_ps(w[2], d2, _mm256_fmadd_ps(w[1], d1, _mm256_mul_ps(w[0], d0)));
}

// Eight rows' partial sums reduced at once: three rounds of pairwise additions, then the two
// 128-bit halves, give the eight totals in order.
MS_AVX2 inline __m256 totals(const __m256 *a)
{
    const __m256 t0 = _mm256_hadd_ps(a[0], a[1]), t1 = _mm256_hadd_ps(a[2], a[3]);
    const __m256 t2 = _mm256_hadd_ps(a[4], a[5]), t3 = _mm256_hadd_ps(a[6], a[7]);
    const __m256 u0 = _mm256_hadd_ps(t0, t1), u1 = _mm256_hadd_ps(t2, t3);
    return _mm256_add_ps(_mm256_permute2f128_ps(u0, u1, 0x20),
                         _mm256_permute2f128_ps(u0, u1, 0x31));
}

MS_AVX2 inline float total(__m256 a)
{
    const __m128 s = _mm_add_ps(_mm256_castps256_ps128(a), _mm256_extractf128_ps(a, 1));
    const __m128 t = _mm_add_ps(s, _mm_movehl_ps(s, s));
    return _mm_cvtss_f32(_mm_add_ss(t, _mm_shuffle_ps(t, t, 1)));
}

} // namespace

MS_AVX2 void avx2Distances(const float *poses, const float *weights, int poseCount,
                           const float *rows, int rowCount, float *out, size_t stride)
{
    constexpr int rowSize = kFeatureCount;
    for (int h = 0; h < poseCount; ++h) {
        const float *ws = weights + size_t(h) * FeatureDistance::kStride;
        const __m256 w[3] = {_mm256_loadu_ps(ws), _mm256_loadu_ps(ws + 8),
                             _mm256_loadu_ps(ws + 16)};
        const float *p = poses + size_t(h) * FeatureDistance::kStride;
        const Pose pose{_mm256_loadu_ps(p), _mm256_loadu_ps(p + 8), _mm256_loadu_ps(p + 16)};
        float *o = out + size_t(h) * stride;
        int j = 0;
        for (; j + 8 <= rowCount; j += 8) {
            const float *block = rows + size_t(j) * rowSize;
            __m256 a[8];
            for (int k = 0; k < 8; ++k)
                a[k] = partial(pose, w, block + k * rowSize);
            _mm256_storeu_ps(o + j, totals(a));
        }
        for (; j < rowCount; ++j)
            o[j] = total(partial(pose, w, rows + size_t(j) * rowSize));
    }
}

} // namespace ms
