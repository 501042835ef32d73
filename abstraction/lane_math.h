// cos and sin of the headings, in single precision, over the particle kernel's lanes. In the
// kernel's AVX2 and AVX-512 builds they are SLEEF's deterministic functions (finz: FMA, the same
// bits whatever the vector width), so both builds give identical particles; the baseline build
// lets GCC call libmvec. Box-Muller's vector math is in law_kernel.cpp. Included only by the
// kernel's files, whose every function has internal linkage.
#pragma once

#include <cmath>
#include <cstddef>

#if defined(__AVX2__) && defined(__FMA__)
#include <immintrin.h>
#include <sleef.h>
#define TRADEOFF_LANE_MATH_SLEEF 1
#endif

#ifndef TRADEOFF_KERNEL_NS
#error "lane_math.h belongs to the particle kernel's builds (TRADEOFF_KERNEL_NS)"
#endif

namespace tradeoff {
namespace TRADEOFF_KERNEL_NS {
namespace {

// cos and sin of double-precision angles (the headings), computed in single precision: 16 lanes
// per AVX-512 vector instead of 8, and 3.5 float ulps (about 2e-7) is far below any effect the
// heading's noise has; n is a multiple of the lane block (16 floats on AVX-512, 8 on AVX2).
inline void sincos_lanes_single(std::size_t n, const double* __restrict x, double* __restrict c,
                                double* __restrict s) {
#if defined(__AVX512F__)
  for (std::size_t l = 0; l < n; l += 16) {
    const __m512 a = _mm512_insertf32x8(_mm512_castps256_ps512(_mm512_cvtpd_ps(_mm512_loadu_pd(x + l))),
                                        _mm512_cvtpd_ps(_mm512_loadu_pd(x + l + 8)), 1);
    const Sleef___m512_2 r = Sleef_finz_sincosf16_u35avx512f(a);
    _mm512_storeu_pd(s + l, _mm512_cvtps_pd(_mm512_castps512_ps256(r.x)));
    _mm512_storeu_pd(s + l + 8, _mm512_cvtps_pd(_mm512_extractf32x8_ps(r.x, 1)));
    _mm512_storeu_pd(c + l, _mm512_cvtps_pd(_mm512_castps512_ps256(r.y)));
    _mm512_storeu_pd(c + l + 8, _mm512_cvtps_pd(_mm512_extractf32x8_ps(r.y, 1)));
  }
#elif defined(TRADEOFF_LANE_MATH_SLEEF)
  for (std::size_t l = 0; l < n; l += 8) {
    const __m256 a = _mm256_set_m128(_mm256_cvtpd_ps(_mm256_loadu_pd(x + l + 4)), _mm256_cvtpd_ps(_mm256_loadu_pd(x + l)));
    const Sleef___m256_2 r = Sleef_finz_sincosf8_u35avx2(a);
    _mm256_storeu_pd(s + l, _mm256_cvtps_pd(_mm256_castps256_ps128(r.x)));
    _mm256_storeu_pd(s + l + 4, _mm256_cvtps_pd(_mm256_extractf128_ps(r.x, 1)));
    _mm256_storeu_pd(c + l, _mm256_cvtps_pd(_mm256_castps256_ps128(r.y)));
    _mm256_storeu_pd(c + l + 4, _mm256_cvtps_pd(_mm256_extractf128_ps(r.y, 1)));
  }
#else
  for (std::size_t l = 0; l < n; ++l) {
    const float a = static_cast<float>(x[l]);
    c[l] = std::cos(a);
    s[l] = std::cos(a - 1.57079632679489661923f);
  }
#endif
}

}  // namespace
}  // namespace TRADEOFF_KERNEL_NS
}  // namespace tradeoff
