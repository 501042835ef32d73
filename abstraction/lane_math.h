// cos and sin (double, for the headings; float, for Box-Muller), log and sqrt (float) over the
// particle kernel's lanes. In the kernel's AVX2 and AVX-512 builds they are SLEEF's deterministic
// functions (finz: FMA, the same bits whatever the vector width) and the vector units' own square
// root, so both builds give identical particles; the baseline build lets GCC call libmvec. Included only by the kernel's files, whose every function has internal linkage.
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

// c[l] = cos x[l] and s[l] = sin x[l] for l < n; n is a multiple of 16 (the lanes are padded).
inline void sincos_lanes(std::size_t n, const double* __restrict x, double* __restrict c,
                         double* __restrict s) {
#if defined(__AVX512F__)
  for (std::size_t l = 0; l < n; l += 8) {
    const Sleef___m512d_2 r = Sleef_finz_sincosd8_u35avx512f(_mm512_loadu_pd(x + l));
    _mm512_storeu_pd(s + l, r.x);  // SLEEF's sincos returns the sine first
    _mm512_storeu_pd(c + l, r.y);
  }
#elif defined(TRADEOFF_LANE_MATH_SLEEF)
  for (std::size_t l = 0; l < n; l += 4) {
    const Sleef___m256d_2 r = Sleef_finz_sincosd4_u35avx2(_mm256_loadu_pd(x + l));
    _mm256_storeu_pd(s + l, r.x);
    _mm256_storeu_pd(c + l, r.y);
  }
#else
  // The sine as a shifted cosine: GCC fuses sin+cos into sincos, which libmvec cannot vectorize.
  for (std::size_t l = 0; l < n; ++l) {
    c[l] = std::cos(x[l]);
    s[l] = std::cos(x[l] - 1.5707963267948966192313216916398);
  }
#endif
}

// cos and sin in single precision, for Box-Muller's normals; n is a multiple of 16.
inline void sincos_lanes(std::size_t n, const float* __restrict x, float* __restrict c, float* __restrict s) {
#if defined(__AVX512F__)
  for (std::size_t l = 0; l < n; l += 16) {
    const Sleef___m512_2 r = Sleef_finz_sincosf16_u35avx512f(_mm512_loadu_ps(x + l));
    _mm512_storeu_ps(s + l, r.x);
    _mm512_storeu_ps(c + l, r.y);
  }
#elif defined(TRADEOFF_LANE_MATH_SLEEF)
  for (std::size_t l = 0; l < n; l += 8) {
    const Sleef___m256_2 r = Sleef_finz_sincosf8_u35avx2(_mm256_loadu_ps(x + l));
    _mm256_storeu_ps(s + l, r.x);
    _mm256_storeu_ps(c + l, r.y);
  }
#else
  for (std::size_t l = 0; l < n; ++l) {
    c[l] = std::cos(x[l]);
    s[l] = std::cos(x[l] - 1.57079632679489661923f);
  }
#endif
}

// y[l] = log x[l] in single precision; n a multiple of 16.
inline void log_lanes(std::size_t n, const float* __restrict x, float* __restrict y) {
#if defined(__AVX512F__)
  for (std::size_t l = 0; l < n; l += 16) _mm512_storeu_ps(y + l, Sleef_finz_logf16_u10avx512f(_mm512_loadu_ps(x + l)));
#elif defined(TRADEOFF_LANE_MATH_SLEEF)
  for (std::size_t l = 0; l < n; l += 8) _mm256_storeu_ps(y + l, Sleef_finz_logf8_u10avx2(_mm256_loadu_ps(x + l)));
#else
  for (std::size_t l = 0; l < n; ++l) y[l] = std::log(x[l]);
#endif
}

// y[l] = sqrt x[l] in single precision, correctly rounded in every build. Written with the
// vector units' own square root because under fast-math GCC would vectorize sqrtf through the
// reciprocal-square-root estimate, whose precision differs between AVX2 and AVX-512.
inline void sqrt_lanes(std::size_t n, const float* __restrict x, float* __restrict y) {
#if defined(__AVX512F__)
  for (std::size_t l = 0; l < n; l += 16) _mm512_storeu_ps(y + l, _mm512_sqrt_ps(_mm512_loadu_ps(x + l)));
#elif defined(TRADEOFF_LANE_MATH_SLEEF)
  for (std::size_t l = 0; l < n; l += 8) _mm256_storeu_ps(y + l, _mm256_sqrt_ps(_mm256_loadu_ps(x + l)));
#else
  for (std::size_t l = 0; l < n; ++l) y[l] = std::sqrt(x[l]);
#endif
}

}  // namespace
}  // namespace TRADEOFF_KERNEL_NS
}  // namespace tradeoff
