// Counter-based random numbers (Random123's Philox4x32-7 and a Box-Muller transform): every
// draw is a pure function of (seed, stream key, particle, step), so results are identical for
// any thread count and any scheduling. Nothing here keeps hidden state between calls.
#pragma once

#include <Random123/philox.h>

#include <cmath>
#include <cstdint>

namespace tradeoff {

// What a stream is drawn for; part of the counter so different uses never overlap.
enum class StreamPurpose : std::uint32_t {
  process = 1,      // process noise w
  measurement = 2,  // sensor noise v
  belief = 3,       // sampling the true state of B~_i
  resample = 4,     // the one uniform of systematic resampling
  validation = 5,   // closed-loop validation runs
  action = 6,       // drawing an action from a randomized schedule
};

// The stream of one (seed, j, i, action) of DESIGN.md; `action` is a small code.
struct StreamKey {
  std::uint64_t seed;
  std::uint32_t j;
  std::uint32_t i;
  std::uint32_t action;
};

// Box-Muller transform of two 32-bit uniforms into two standard normals, in double precision,
// for the draws outside the particle kernel (a belief's true states); the kernel's lanes use the
// single-precision transform of abstraction/law_kernel.cpp. The sine is a shifted cosine.
inline void box_muller(std::uint32_t a, std::uint32_t b, double& z0, double& z1) {
  constexpr double kTwoPi = 6.283185307179586476925286766559;
  constexpr double kHalfPi = 1.5707963267948966192313216916398;
  constexpr double kScale = 1.0 / 4294967296.0;
  const double u1 = (static_cast<double>(a) + 0.5) * kScale;  // in (0, 1): log is finite
  const double angle = kTwoPi * (static_cast<double>(b) + 0.5) * kScale;
  const double r = std::sqrt(-2.0 * std::log(u1));
  z0 = r * std::cos(angle);
  z1 = r * std::cos(angle - kHalfPi);
}

class RandomStream {
 public:
  // Seven rounds: the Random123 paper reports Philox4x32-7 passing TestU01's BigCrush, and the
  // particle kernel spends a large share of its time here.
  using Philox = r123::Philox4x32_R<7>;

  RandomStream(const StreamKey& key, StreamPurpose purpose)
      : key_{{static_cast<std::uint32_t>(key.seed), static_cast<std::uint32_t>(key.seed >> 32)}},
        word2_((key.i & 0xffffu) | (key.j << 16)),
        word3_((key.action & 0xffu) | ((static_cast<std::uint32_t>(purpose) & 0xffu) << 8) |
               ((key.j >> 16) << 16)) {}

  // The four raw 32-bit words for (particle, step); i must be below 2^16.
  Philox::ctr_type raw(std::uint32_t particle, std::uint32_t step) const {
    const Philox::ctr_type ctr = {{particle, step, word2_, word3_}};
    return Philox()(ctr, key_);
  }

  // Four independent standard normals for (particle, step).
  void normal4(std::uint32_t particle, std::uint32_t step, double out[4]) const {
    const Philox::ctr_type r = raw(particle, step);
    box_muller(r.v[0], r.v[1], out[0], out[1]);
    box_muller(r.v[2], r.v[3], out[2], out[3]);
  }

  // One uniform in (0, 1) for (particle, step).
  double uniform(std::uint32_t particle, std::uint32_t step) const {
    return (static_cast<double>(raw(particle, step).v[0]) + 0.5) / 4294967296.0;
  }

  const Philox::key_type& key() const { return key_; }
  std::uint32_t word2() const { return word2_; }
  std::uint32_t word3() const { return word3_; }

 private:
  Philox::key_type key_;
  std::uint32_t word2_;
  std::uint32_t word3_;
};

}  // namespace tradeoff
