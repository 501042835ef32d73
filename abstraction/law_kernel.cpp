// The particle kernel, compiled once per instruction set (see abstraction/CMakeLists.txt) into
// its own namespace; abstraction/law_simulator.cpp picks one at runtime. Particles run in
// "lanes": contiguous structure-of-arrays copies of the running particles, padded to a multiple
// of kLaneBlock, so that the per-step loops (random numbers, Box-Muller, dynamics, filter update)
// vectorize. A particle's arithmetic never depends on its lane, and its random numbers are keyed
// by its slot, so results are the same whatever the lane layout, compaction or thread count.
// Compiled with -ffast-math; the headings' cos and sin are in abstraction/lane_math.h, Box-Muller's
// vector math in box_muller_lanes.
// Everything here but run_law_tile has internal linkage, and every inline function it uses must
// be inlined: an out-of-line copy would be shared with files built for a lesser instruction set
// (the test kernel_objects_share_no_code checks it).

// The AVX2 build (not the AVX-512 one) draws Philox differently; see philox_lanes.
#if defined(__AVX2__) && !defined(__AVX512F__)
#define TRADEOFF_KERNEL_PHILOX_128 1
#endif

// Philox's 32x32 -> 64-bit multiply as Random123 lets a platform supply it: the high half from
// this function and the low half as a plain 32-bit product. Same values as the library's default
// (one 64-bit product split in two), but on AVX2 GCC vectorizes it without the widening shuffles.
// Must precede every include that reaches Random123/philox.h.
#if defined(TRADEOFF_KERNEL_PHILOX_128)
#include <cstdint>
static inline std::uint32_t tradeoff_philox_mulhi32(std::uint32_t a, std::uint32_t b) {
  return static_cast<std::uint32_t>((static_cast<std::uint64_t>(a) * b) >> 32);
}
#define R123_USE_64BIT 0
#define R123_USE_MULHILO32_MULHI_INTRIN 1
#define R123_MULHILO32_MULHI_INTRIN tradeoff_philox_mulhi32
#endif

#include "abstraction/law_kernel.h"

#include <algorithm>
#include <cmath>

#include "abstraction/covariance_lanes.h"
#include "abstraction/kalman_filter.h"
#include "abstraction/lane_math.h"

namespace tradeoff {
namespace TRADEOFF_KERNEL_NS {
namespace {

// A block is one vector of floats (Box-Muller's width): the smaller the block, the fewer idle
// lanes a triggered law's tail of a few running particles carries through every step.
#if defined(__AVX512F__)
constexpr std::size_t kLaneBlock = 16;
#else
constexpr std::size_t kLaneBlock = 8;
#endif
struct Lanes {
  std::size_t count = 0;  // padded size
  std::array<std::vector<double>, kMaxStateDim> x, xh;
  std::array<std::vector<float>, kMaxStateDim> noise;  // standard normals (single precision, as drawn)
  std::array<std::vector<float>, kCovEntries> p;  // per-particle covariance (empty when shared)
  std::vector<unsigned char> stop;                 // the trigger's verdict per lane
  std::vector<double> running;          // 1.0 while the particle runs this law, else 0.0
  std::vector<std::uint32_t> slot;      // particle slot in the belief (keys the random streams)
  std::vector<std::uint32_t> steps;     // steps run in this law
  std::vector<std::uint8_t> collided;
  std::array<std::vector<std::uint32_t>, 4> raw;  // Philox output words
  // cos and sin of the true heading x[3] and of the estimate's xh[3] (unicycle and rover).
  std::vector<double> cos_x, sin_x, cos_e, sin_e;
  std::array<std::vector<float>, 6> scratch;  // Box-Muller's intermediate arrays
  std::vector<std::int32_t> cell;              // raster cell of each lane (collide_lanes)
  std::vector<std::uint8_t> cell_class;        // and that cell's class

  // flatten: every vector operation inlined here, none left as shared code (see the top).
  __attribute__((flatten)) void resize(std::size_t n, bool per_particle_covariance) {
    count = n;
    for (auto& e : p) e.assign(per_particle_covariance ? n : 0, 0.0f);
    stop.assign(n, 0);
    for (int d = 0; d < kMaxStateDim; ++d) {
      x[d].assign(n, 0.0);
      xh[d].assign(n, 0.0);
      noise[d].assign(n, 0.0f);
    }
    running.assign(n, 0.0);
    slot.assign(n, 0);
    steps.assign(n, 0);
    collided.assign(n, 0);
    for (auto& r : raw) r.assign(n, 0);
    for (auto* v : {&cos_x, &sin_x, &cos_e, &sin_e}) v->assign(n, 0.0);
    for (auto& v : scratch) v.assign(n, 0.0f);
    cell.assign(n, 0);
    cell_class.assign(n, 0);
  }
};

std::size_t padded(std::size_t n) { return (n + kLaneBlock - 1) / kLaneBlock * kLaneBlock; }

// Box-Muller of the word pairs (a[l], b[l]) into two standard normals per lane, in single
// precision (docs/semantics.md, "Random numbers"): u1 = (a' + 1/4) / 2^31 with a' the top 31 bits
// of a, angle = 2 pi (b' + 1/2) / 2^24 with b' the top 24 bits of b, z = sqrt(-2 ln u1) (cos,
// sin)(angle). The words are converted as signed integers, which every vector unit converts alike
// (correctly rounded). A float's 24 bits are far finer than any use of a normal here needs, and
// the tail still reaches 6.8 standard deviations; log, sin and cos run 16 lanes per vector.
void box_muller_lanes(Lanes& L, const std::uint32_t* __restrict a, const std::uint32_t* __restrict b,
                      float* __restrict z0, float* __restrict z1) {
  constexpr float kTwoPiOver2To24 = 6.283185307179586476925286766559f / 16777216.0f;
  constexpr float kScale = 1.0f / 2147483648.0f;
  const std::size_t n = L.count;
#if defined(__AVX512F__) || defined(TRADEOFF_LANE_MATH_SLEEF)
  // One pass per vector, written with intrinsics so that every operation (no contraction into
  // FMA) is the same on AVX2 and AVX-512.
  (void)L;
#if defined(__AVX512F__)
  const __m512 quarter = _mm512_set1_ps(0.25f), half = _mm512_set1_ps(0.5f), scale = _mm512_set1_ps(kScale);
  const __m512 two_pi = _mm512_set1_ps(kTwoPiOver2To24), minus_two = _mm512_set1_ps(-2.0f);
  for (std::size_t l = 0; l < n; l += 16) {
    const __m512i wa = _mm512_loadu_si512(a + l), wb = _mm512_loadu_si512(b + l);
    const __m512 u = _mm512_mul_ps(_mm512_add_ps(_mm512_cvtepi32_ps(_mm512_srli_epi32(wa, 1)), quarter), scale);
    const __m512 angle = _mm512_mul_ps(_mm512_add_ps(_mm512_cvtepi32_ps(_mm512_srli_epi32(wb, 8)), half), two_pi);
    const __m512 r = _mm512_sqrt_ps(_mm512_mul_ps(Sleef_finz_logf16_u35avx512f(u), minus_two));
    const Sleef___m512_2 sc = Sleef_finz_sincosf16_u35avx512f(angle);  // sine first
    _mm512_storeu_ps(z0 + l, _mm512_mul_ps(r, sc.y));
    _mm512_storeu_ps(z1 + l, _mm512_mul_ps(r, sc.x));
  }
#else
  const __m256 quarter = _mm256_set1_ps(0.25f), half = _mm256_set1_ps(0.5f), scale = _mm256_set1_ps(kScale);
  const __m256 two_pi = _mm256_set1_ps(kTwoPiOver2To24), minus_two = _mm256_set1_ps(-2.0f);
  for (std::size_t l = 0; l < n; l += 8) {
    const __m256i wa = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(a + l));
    const __m256i wb = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(b + l));
    const __m256 u = _mm256_mul_ps(_mm256_add_ps(_mm256_cvtepi32_ps(_mm256_srli_epi32(wa, 1)), quarter), scale);
    const __m256 angle = _mm256_mul_ps(_mm256_add_ps(_mm256_cvtepi32_ps(_mm256_srli_epi32(wb, 8)), half), two_pi);
    const __m256 r = _mm256_sqrt_ps(_mm256_mul_ps(Sleef_finz_logf8_u35avx2(u), minus_two));
    const Sleef___m256_2 sc = Sleef_finz_sincosf8_u35avx2(angle);
    _mm256_storeu_ps(z0 + l, _mm256_mul_ps(r, sc.y));
    _mm256_storeu_ps(z1 + l, _mm256_mul_ps(r, sc.x));
  }
#endif
#else
  float* __restrict u = L.scratch[0].data();
  float* __restrict angle = L.scratch[1].data();
  float* __restrict log_u = L.scratch[2].data();
  float* __restrict c = L.scratch[3].data();
  float* __restrict s = L.scratch[4].data();
  for (std::size_t l = 0; l < n; ++l) {
    u[l] = (static_cast<float>(static_cast<std::int32_t>(a[l] >> 1)) + 0.25f) * kScale;  // in (0, 1]
    angle[l] = (static_cast<float>(static_cast<std::int32_t>(b[l] >> 8)) + 0.5f) * kTwoPiOver2To24;
  }
  // The baseline build: GCC vectorizes these loops through libmvec. The sine is a shifted
  // cosine, since GCC would fuse sin and cos into a sincos that libmvec cannot vectorize.
  for (std::size_t l = 0; l < n; ++l) log_u[l] = std::log(u[l]);
  for (std::size_t l = 0; l < n; ++l) {
    c[l] = std::cos(angle[l]);
    s[l] = std::cos(angle[l] - 1.57079632679489661923f);
  }
  for (std::size_t l = 0; l < n; ++l) log_u[l] *= -2.0f;
  float* __restrict r = L.scratch[5].data();
  for (std::size_t l = 0; l < n; ++l) r[l] = std::sqrt(log_u[l]);
  for (std::size_t l = 0; l < n; ++l) {
    z0[l] = r[l] * c[l];
    z1[l] = r[l] * s[l];
  }
#endif
}

// The Philox words for (slot[l] + offset, step) of `stream`, all lanes at once. On AVX2 in
// 128-bit vectors: the 32-bit multiplies' high halves come from vpmuludq on even and odd words,
// and in 256-bit vectors the shuffles that put them back together cross the register's halves,
// which made this loop about 1.5 times slower. The C function, not RandomStream::Philox: it has
// internal linkage, so this file's build of it is never shared (see the top).
// noinline: inlined into its caller it would take the caller's vector width.
#if defined(TRADEOFF_KERNEL_PHILOX_128)
__attribute__((noinline, target("prefer-vector-width=128")))
#endif
void philox_lanes(std::size_t n, const RandomStream& stream, std::uint32_t step, std::uint32_t offset,
                  const std::uint32_t* __restrict slot, std::uint32_t* __restrict r0, std::uint32_t* __restrict r1,
                  std::uint32_t* __restrict r2, std::uint32_t* __restrict r3) {
  const RandomStream::Philox::key_type key = stream.key();
  const std::uint32_t w2 = stream.word2(), w3 = stream.word3();
  for (std::size_t l = 0; l < n; ++l) {
    const RandomStream::Philox::ctr_type ctr = {{slot[l] + offset, step, w2, w3}};
    const RandomStream::Philox::ctr_type r = philox4x32_R(RandomStream::Philox::rounds, ctr, key);
    r0[l] = r.v[0];
    r1[l] = r.v[1];
    r2[l] = r.v[2];
    r3[l] = r.v[3];
  }
}

// noise[d][l] = standard normals for (slot[l] + offset, step) of `stream`, all lanes at once;
// only noise[0..1] when `dim` is 2 (the other two would be multiplied by zero).
void draw_normals(Lanes& L, const RandomStream& stream, std::uint32_t step, std::uint32_t offset, int dim) {
  std::uint32_t* r0 = L.raw[0].data();
  std::uint32_t* r1 = L.raw[1].data();
  std::uint32_t* r2 = L.raw[2].data();
  std::uint32_t* r3 = L.raw[3].data();
  philox_lanes(L.count, stream, step, offset, L.slot.data(), r0, r1, r2, r3);
  box_muller_lanes(L, r0, r1, L.noise[0].data(), L.noise[1].data());
  if (dim > 2) box_muller_lanes(L, r2, r3, L.noise[2].data(), L.noise[3].data());
}

// CollisionMap::collides for every running lane: the cell index of every lane in vector
// registers (-1 outside the raster, which collides), then the exact test for lanes in mixed
// cells. Marks the colliding lanes stopped and returns how many collided.
std::size_t collide_lanes(Lanes& L, const CollisionMap& coll) {
  const CollisionMap::Raster r = coll.raster();
  const std::size_t n = L.count;
  const double* __restrict x = L.x[0].data();
  const double* __restrict y = L.x[1].data();
  // 32-bit cell indices (the raster has at most 2^22 cells): AVX2 converts doubles to 32-bit
  // integers in vectors but has no conversion to 64-bit ones, which left this loop scalar.
  static_assert(CollisionMap::kMaxCells < (std::size_t{1} << 31), "cell indices must fit 32 bits");
  std::int32_t* __restrict cell = L.cell.data();
  const double nx = r.nx, ny = r.ny;
  const std::int32_t last_x = r.nx - 1, last_y = r.ny - 1, row = r.nx;
  for (std::size_t l = 0; l < n; ++l) {
    const double fx = (x[l] - r.x0) * r.inv_cell, fy = (y[l] - r.y0) * r.inv_cell;
    const bool inside = fx >= 0.0 && fy >= 0.0 && fx <= nx && fy <= ny;  // false for NaN
    const std::int32_t ix = std::min(static_cast<std::int32_t>(inside ? fx : 0.0), last_x);
    const std::int32_t iy = std::min(static_cast<std::int32_t>(inside ? fy : 0.0), last_y);
    cell[l] = inside ? iy * row + ix : -1;
  }
  // The cell's class per lane (a byte load each), then the verdict for blocked cells in one
  // vectorizable pass; only lanes in mixed cells take the exact test, in a second pass.
  const std::uint8_t* __restrict cells = r.cells;
  std::uint8_t* __restrict cls = L.cell_class.data();
  for (std::size_t l = 0; l < n; ++l) cls[l] = cell[l] < 0 ? CollisionMap::kBlockedCell : cells[cell[l]];
  double* __restrict running = L.running.data();
  std::uint8_t* __restrict lane_collided = L.collided.data();
  std::size_t collided = 0, mixed = 0;
  // Bitwise, not short-circuit, operators: a branch per lane kept this loop scalar.
  for (std::size_t l = 0; l < n; ++l) {
    const std::uint8_t c = cls[l];
    const double r = running[l];
    const std::uint8_t runs = r != 0.0;
    const std::uint8_t hit = runs & (c == CollisionMap::kBlockedCell);
    mixed += runs & (c == CollisionMap::kMixedCell);
    lane_collided[l] |= hit;
    running[l] = hit ? 0.0 : r;
    collided += hit;
  }
  if (mixed > 0)
    for (std::size_t l = 0; l < n; ++l)
      if (running[l] != 0.0 && cls[l] == CollisionMap::kMixedCell && coll.clearance(x[l], y[l]) < 0.0) {
        lane_collided[l] = 1;
        running[l] = 0.0;
        ++collided;
      }
  return collided;
}

// One integration step of the true closed loop for every lane (masked by `running`).
// The loops take their arrays as restrict parameters: that is what lets GCC vectorize them.
__attribute__((noinline)) void step_linear(std::size_t n, double* __restrict x0, double* __restrict x1,
                                           double* __restrict e0, double* __restrict e1,
                                           const float* __restrict z0, const float* __restrict z1,
                                           const double* __restrict run, const RobotDynamics& dyn_in,
                                           double wx, double wy) {
  constexpr RobotModel M = RobotModel::linear2d;
  const RobotDynamics dyn = dyn_in;  // a local copy: its parameters cannot alias the lanes
  const double noise = dyn.process_noise_scale();
  const double zero[4] = {0, 0, 0, 0};
  for (std::size_t l = 0; l < n; ++l) {
    double xs[2] = {x0[l], x1[l]}, xe[2] = {e0[l], e1[l]}, u[2];
    const double xi[2] = {z0[l], z1[l]};
    dyn.control_t<M>(xe, wx, wy, u);
    dyn.step_t<M>(xs, u, xi, noise);
    dyn.step_t<M>(xe, u, zero, 0.0);
    const double m = run[l];
    x0[l] += m * (xs[0] - x0[l]);
    x1[l] += m * (xs[1] - x1[l]);
    e0[l] += m * (xe[0] - e0[l]);
    e1[l] += m * (xe[1] - e1[l]);
  }
}

template <RobotModel M>
__attribute__((noinline)) void step_unicycle(std::size_t n, double* __restrict x0, double* __restrict x1,
                                             double* __restrict x2, double* __restrict x3,
                                             double* __restrict e0, double* __restrict e1,
                                             double* __restrict e2, double* __restrict e3,
                                             const float* __restrict z0, const float* __restrict z1,
                                             const float* __restrict z2, const float* __restrict z3,
                                             const double* __restrict cx, const double* __restrict sx,
                                             const double* __restrict ce, const double* __restrict se,
                                             const double* __restrict run, const RobotDynamics& dyn_in,
                                             double wx, double wy) {
  const RobotDynamics dyn = dyn_in;
  const double noise = dyn.process_noise_scale();
  const double zero[4] = {0, 0, 0, 0};
  for (std::size_t l = 0; l < n; ++l) {
    double xs[4] = {x0[l], x1[l], x2[l], x3[l]}, xe[4] = {e0[l], e1[l], e2[l], e3[l]}, u[4];
    const double xi[4] = {z0[l], z1[l], z2[l], z3[l]};
    dyn.control_cs<M>(xe, ce[l], se[l], wx, wy, u);
    dyn.step_cs<M>(xs, cx[l], sx[l], u, xi, noise);
    dyn.step_cs<M>(xe, ce[l], se[l], u, zero, 0.0);
    const double m = run[l];
    x0[l] += m * (xs[0] - x0[l]);
    x1[l] += m * (xs[1] - x1[l]);
    x2[l] += m * (xs[2] - x2[l]);
    x3[l] += m * (xs[3] - x3[l]);
    e0[l] += m * (xe[0] - e0[l]);
    e1[l] += m * (xe[1] - e1[l]);
    e2[l] += m * (xe[2] - e2[l]);
    e3[l] += m * (xe[3] - e3[l]);
  }
}

// cos_e and sin_e must hold cos and sin of the estimate's heading (run_law_tile computes them at the
// start of each step, before the covariance prediction) when the model has one.
void step_lanes(Lanes& L, const RobotDynamics& dyn, double wx, double wy) {
  if (dyn.model() != RobotModel::linear2d) sincos_lanes_single(L.count, L.x[3].data(), L.cos_x.data(), L.sin_x.data());
  switch (dyn.model()) {
    case RobotModel::linear2d:
      return step_linear(L.count, L.x[0].data(), L.x[1].data(), L.xh[0].data(), L.xh[1].data(),
                         L.noise[0].data(), L.noise[1].data(), L.running.data(), dyn, wx, wy);
    case RobotModel::unicycle:
      return step_unicycle<RobotModel::unicycle>(
          L.count, L.x[0].data(), L.x[1].data(), L.x[2].data(), L.x[3].data(), L.xh[0].data(),
          L.xh[1].data(), L.xh[2].data(), L.xh[3].data(), L.noise[0].data(), L.noise[1].data(),
          L.noise[2].data(), L.noise[3].data(), L.cos_x.data(), L.sin_x.data(), L.cos_e.data(), L.sin_e.data(),
          L.running.data(), dyn, wx, wy);
    case RobotModel::rover:
      return step_unicycle<RobotModel::rover>(
          L.count, L.x[0].data(), L.x[1].data(), L.x[2].data(), L.x[3].data(), L.xh[0].data(),
          L.xh[1].data(), L.xh[2].data(), L.xh[3].data(), L.noise[0].data(), L.noise[1].data(),
          L.noise[2].data(), L.noise[3].data(), L.cos_x.data(), L.sin_x.data(), L.cos_e.data(), L.sin_e.data(),
          L.running.data(), dyn, wx, wy);
  }
}

// x_hat += K (x + sigma_k * xi - x_hat) for every running lane, sigma_k the std of component k
// (0 where it is not measured: K's column there is zero).
template <int D>
__attribute__((noinline)) void measure(std::size_t n, double* const* __restrict e_in,
                                       const double* const* __restrict x_in,
                                       const float* const* __restrict z_in,
                                       const double* __restrict run, const double (&k)[4][4],
                                       const double (&sigma)[4]) {
  double* __restrict e0 = e_in[0];
  double* __restrict e1 = e_in[1];
  double* __restrict e2 = e_in[D > 2 ? 2 : 0];
  double* __restrict e3 = e_in[D > 2 ? 3 : 0];
  const double* __restrict x0 = x_in[0];
  const double* __restrict x1 = x_in[1];
  const double* __restrict x2 = x_in[D > 2 ? 2 : 0];
  const double* __restrict x3 = x_in[D > 2 ? 3 : 0];
  const float* __restrict z0 = z_in[0];
  const float* __restrict z1 = z_in[1];
  const float* __restrict z2 = z_in[D > 2 ? 2 : 0];
  const float* __restrict z3 = z_in[D > 2 ? 3 : 0];
  double kk[4][4];
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) kk[r][c] = k[r][c];
  const double s0 = sigma[0], s1 = sigma[1], s2 = sigma[2], s3 = sigma[3];
  for (std::size_t l = 0; l < n; ++l) {
    const double m = run[l];
    const double i0 = x0[l] + s0 * z0[l] - e0[l], i1 = x1[l] + s1 * z1[l] - e1[l];
    if constexpr (D == 2) {
      e0[l] += m * (kk[0][0] * i0 + kk[0][1] * i1);
      e1[l] += m * (kk[1][0] * i0 + kk[1][1] * i1);
    } else {
      const double i2 = x2[l] + s2 * z2[l] - e2[l], i3 = x3[l] + s3 * z3[l] - e3[l];
      e0[l] += m * (kk[0][0] * i0 + kk[0][1] * i1 + kk[0][2] * i2 + kk[0][3] * i3);
      e1[l] += m * (kk[1][0] * i0 + kk[1][1] * i1 + kk[1][2] * i2 + kk[1][3] * i3);
      e2[l] += m * (kk[2][0] * i0 + kk[2][1] * i1 + kk[2][2] * i2 + kk[2][3] * i3);
      e3[l] += m * (kk[3][0] * i0 + kk[3][1] * i1 + kk[3][2] * i2 + kk[3][3] * i3);
    }
  }
}

// The same measurement with each lane's own covariance and gain (the extended filter, dim 4).
void measure_lanes_own_covariance(Lanes& L, float* const* p, const MeasurementModel& sensor) {
  double* e[4] = {L.xh[0].data(), L.xh[1].data(), L.xh[2].data(), L.xh[3].data()};
  const double* x[4] = {L.x[0].data(), L.x[1].data(), L.x[2].data(), L.x[3].data()};
  const float* z[4] = {L.noise[0].data(), L.noise[1].data(), L.noise[2].data(), L.noise[3].data()};
  update_covariance_lanes(L.count, e, x, z, p, L.running.data(), sensor);
}

void measure_lanes(Lanes& L, int dim, const Cov& K, const MeasurementModel& sensor) {
  double k[4][4] = {};
  for (int r = 0; r < dim; ++r)
    for (int c = 0; c < dim; ++c) k[r][c] = K(r, c);
  double sigma[4] = {};
  for (int c = 0; c < dim; ++c)
    sigma[c] = sensor.measured[static_cast<std::size_t>(c)] ? sensor.sigma[static_cast<std::size_t>(c)] : 0.0;
  double* e[4] = {L.xh[0].data(), L.xh[1].data(), L.xh[2].data(), L.xh[3].data()};
  const double* x[4] = {L.x[0].data(), L.x[1].data(), L.x[2].data(), L.x[3].data()};
  const float* z[4] = {L.noise[0].data(), L.noise[1].data(), L.noise[2].data(), L.noise[3].data()};
  if (dim == 2)
    measure<2>(L.count, e, x, z, L.running.data(), k, sigma);
  else
    measure<4>(L.count, e, x, z, L.running.data(), k, sigma);
}

}  // namespace

std::uint64_t run_law_tile(const LawSimulator& sim, BeliefParticles& b, const LawPhase& phase,
                           const RandomStream& process_noise, const RandomStream& measurement_noise,
                           std::uint64_t& step_counter, std::vector<std::uint32_t>& active,
                           ParticleLedger& ledger, std::uint64_t* timeouts, StepObserver* observer,
                           NominalPath& nominal_path) {
  const RobotDynamics& dyn = sim.dynamics();
  const CollisionMap& coll = sim.collision();
  const SensorTiming& sensors = sim.sensors();
  const double eps_mean_m = sim.eps_mean_m(), eps_var = sim.eps_var();
  const int timeout_steps = sim.timeout_steps();
  const int dim = dyn.dim();
  const bool own_p = b.per_particle_covariance();
  const int cov_entries = own_p ? kCovEntries : 0;
  const bool triggered = phase.on_after_steps >= 0;
  const Cov Qd = dyn.process_covariance();
  double f_linear[2][2] = {};  // the linear robot's F, the same at every state
  if (dim == 2) {
    const Cov F = dyn.transition_jacobian(b.nominal.data());
    for (int r = 0; r < 2; ++r)
      for (int c = 0; c < 2; ++c) f_linear[r][c] = F(r, c);
  }
  const double eps2 = eps_mean_m * eps_mean_m;
  std::uint64_t particle_steps = 0;

  // Copy the running particles into lanes; padding lanes never run.
  Lanes L;
  L.resize(padded(active.size()), own_p);
  std::size_t live = active.size();
  for (std::size_t l = 0; l < live; ++l) {
    const std::uint32_t p = active[l];
    L.slot[l] = p;
    L.running[l] = 1.0;
    for (int d = 0; d < dim; ++d) {
      L.x[d][l] = b.x[d][p];
      L.xh[d][l] = b.xh[d][p];
    }
    for (int k = 0; k < cov_entries; ++k) L.p[k][l] = static_cast<float>(b.p[k][p]);
  }
  // Padding lanes hold a harmless copy of lane 0 so that no NaN can arise in them.
  for (std::size_t l = live; l < L.count; ++l) {
    for (int d = 0; d < dim; ++d) {
      L.x[d][l] = live ? L.x[d][0] : 0.0;
      L.xh[d][l] = live ? L.xh[d][0] : 0.0;
    }
    for (int k = 0; k < cov_entries; ++k) L.p[k][l] = live ? L.p[k][0] : 0.0f;
  }

  auto retire = [&](std::size_t l) {  // hand a lane's particle back to the belief and ledger
    const std::uint32_t p = L.slot[l];
    for (int d = 0; d < dim; ++d) {
      b.x[d][p] = L.x[d][l];
      b.xh[d][p] = L.xh[d][l];
    }
    for (int k = 0; k < cov_entries; ++k) b.p[k][p] = L.p[k][l];
    const std::uint32_t s = L.steps[l];
    ledger.steps_total[p] += s;
    if (triggered) {
      const std::uint32_t before = static_cast<std::uint32_t>(phase.on_after_steps);
      const std::uint32_t off_part = std::min(s, before);
      if (phase.booting) ledger.steps_boot[p] += off_part;
      ledger.steps_on[p] += s - off_part;
    } else if (phase.booting) {
      ledger.steps_boot[p] += s;
    }
    if (L.collided[l]) ledger.collided[p] = 1;
  };

  std::size_t running = live;
  for (int t = 0;; ++t) {
    if (!triggered && t >= phase.fixed_steps) break;
    if (running == 0) break;
    if (triggered && t >= timeout_steps) {
      if (timeouts) *timeouts += running;
      for (std::size_t l = 0; l < live; ++l)
        if (L.running[l] > 0.0) ++ledger.timeouts[L.slot[l]];
      break;
    }
    const bool loc_on = triggered && t >= phase.on_after_steps;
    // The localization's first measurement comes one full period after the boot completes, also
    // when the boot completes exactly at the law's start (on_after_steps = 0 with booting: the
    // earlier laws of the sbo lasted exactly T_boot). An on-law (on from its start, not booting)
    // keeps the clock it was handed: the localization was already on.
    if (triggered && t == phase.on_after_steps && (t > 0 || phase.booting)) b.steps_since_measurement = 0;

    // The estimate's heading before it moves serves the covariance's prediction, the controller
    // and the estimate's own prediction. The covariance's prediction is linearized at each
    // particle's estimate, or (shared) once along the nominal.
    if (dim == 4) sincos_lanes_single(L.count, L.xh[3].data(), L.cos_e.data(), L.sin_e.data());
    float* pl[kCovEntries] = {};
    for (int k = 0; k < cov_entries; ++k) pl[k] = L.p[k].data();
    if (own_p && dim == 2)
      predict_covariance_lanes_linear(L.count, pl, L.running.data(), f_linear, Qd(0, 0));
    else if (own_p)
      predict_covariance_lanes(L.count, L.xh[2].data(), L.cos_e.data(), L.sin_e.data(), pl, L.running.data(),
                               dyn.dt_s(), Qd(0, 0));
    else
      covariance_predict(b.P, dyn.transition_jacobian(b.nominal.data()), Qd);
    if (static_cast<std::size_t>(t) < nominal_path.after_step.size()) {
      b.nominal = nominal_path.after_step[static_cast<std::size_t>(t)];
    } else {
      double u[kMaxStateDim];
      dyn.control(b.nominal.data(), phase.wx, phase.wy, u);
      dyn.predict(b.nominal.data(), u);
      nominal_path.after_step.push_back(b.nominal);
    }

    for (std::size_t l = 0; l < L.count; ++l) L.steps[l] += L.running[l] > 0.0 ? 1 : 0;
    particle_steps += running;
    draw_normals(L, process_noise, static_cast<std::uint32_t>(step_counter), b.stream_offset, dim);
    step_lanes(L, dyn, phase.wx, phase.wy);
    if (observer)
      for (std::size_t l = 0; l < L.count; ++l)
        if (L.running[l] > 0.0) observer->on_step(L.slot[l], L.x[0][l], L.x[1][l], loc_on, phase.booting);
    running -= collide_lanes(L, coll);

    // Measurement z = H x + v at the active sensor's rate, with its H and R.
    const MeasurementModel& sensor = loc_on ? sensors.localization : sensors.odometry;
    const int period = sensor.period_steps;
    bool measured = false;
    if (++b.steps_since_measurement >= period) {
      b.steps_since_measurement = 0;
      measured = true;
      draw_normals(L, measurement_noise, static_cast<std::uint32_t>(step_counter), b.stream_offset, dim);
      if (own_p) {
        measure_lanes_own_covariance(L, pl, sensor);
      } else {
        const Cov K = covariance_update(b.P, sensor);
        measure_lanes(L, dim, K, sensor);
      }
    }

    // Trigger of eq. (termrule) once localization is on, checked when the estimate is new.
    if (own_p && loc_on && measured && phase.q_target != nullptr) {
      running -= trigger_lanes(L.count, L.xh[0].data(), L.xh[1].data(), pl, L.running.data(),
                               *phase.q_target, sensors.localization, eps_var, phase.wx, phase.wy, eps2,
                               L.stop.data());
      for (std::size_t l = 0; l < L.count; ++l)
        if (L.stop[l]) L.running[l] = 0.0;
    } else if (!own_p && loc_on && measured && phase.q_target != nullptr &&
               measured_block_deviation(b.P, *phase.q_target, sensors.localization) < eps_var) {
      for (std::size_t l = 0; l < L.count; ++l) {
        if (L.running[l] == 0.0) continue;
        const double ex = L.xh[0][l] - phase.wx, ey = L.xh[1][l] - phase.wy;
        if (ex * ex + ey * ey < eps2) {
          L.running[l] = 0.0;
          --running;
        }
      }
    }
    ++step_counter;

    // Compact as soon as a whole block of lanes has stopped: retire the stopped ones, keep the
    // order. Triggered laws stop their particles one by one, and every lane still in the tile
    // costs a full step; moving a few hundred doubles is far cheaper.
    if (running > 0 && padded(running) < L.count) {
      std::size_t keep = 0;
      for (std::size_t l = 0; l < live; ++l) {
        if (L.running[l] == 0.0) {
          retire(l);
          continue;
        }
        if (keep != l) {
          L.slot[keep] = L.slot[l];
          L.steps[keep] = L.steps[l];
          L.collided[keep] = L.collided[l];
          for (int d = 0; d < dim; ++d) {
            L.x[d][keep] = L.x[d][l];
            L.xh[d][keep] = L.xh[d][l];
          }
          for (int k = 0; k < cov_entries; ++k) L.p[k][keep] = L.p[k][l];
        }
        L.running[keep] = 1.0;
        ++keep;
      }
      live = keep;
      const std::size_t n = padded(live);
      for (std::size_t l = live; l < n; ++l) {
        L.running[l] = 0.0;
        L.collided[l] = 0;
        for (int d = 0; d < dim; ++d) {
          L.x[d][l] = L.x[d][0];
          L.xh[d][l] = L.xh[d][0];
        }
        for (int k = 0; k < cov_entries; ++k) L.p[k][l] = L.p[k][0];
      }
      L.count = n;
    }
  }

  // Everything still in a lane goes back; `active` keeps the particles still running (for a
  // time-triggered law: the survivors), in slot order.
  active.clear();
  for (std::size_t l = 0; l < live; ++l) {
    retire(l);
    if (L.running[l] > 0.0 && !triggered) active.push_back(L.slot[l]);
  }
  return particle_steps;
}

}  // namespace TRADEOFF_KERNEL_NS
}  // namespace tradeoff
