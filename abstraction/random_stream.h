// Counter-based random numbers (Random123's Philox4x64-10 and its Box-Muller transform): every
// draw is a pure function of (seed, stream key, particle, step), so results are identical for
// any thread count and any scheduling. Nothing here keeps hidden state between calls.
#pragma once

#include <Random123/boxmuller.hpp>
#include <Random123/philox.h>
#include <Random123/uniform.hpp>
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

class RandomStream {
 public:
  using Philox = r123::Philox4x64;

  RandomStream(const StreamKey& key, StreamPurpose purpose)
      : key_{{key.seed, (static_cast<std::uint64_t>(key.action) << 8) |
                            static_cast<std::uint64_t>(purpose)}},
        word2_((static_cast<std::uint64_t>(key.j) << 32) | key.i) {}

  // Four independent standard normals for (particle, step).
  void normal4(std::uint64_t particle, std::uint64_t step, double out[4]) const {
    const Philox::ctr_type ctr = {{particle, step, word2_, 0}};
    const Philox::ctr_type r = Philox()(ctr, key_);
    const r123::double2 a = r123::boxmuller(r.v[0], r.v[1]);
    const r123::double2 b = r123::boxmuller(r.v[2], r.v[3]);
    out[0] = a.x;
    out[1] = a.y;
    out[2] = b.x;
    out[3] = b.y;
  }

  // One uniform in (0, 1] for (particle, step).
  double uniform(std::uint64_t particle, std::uint64_t step) const {
    const Philox::ctr_type ctr = {{particle, step, word2_, 0}};
    const Philox::ctr_type r = Philox()(ctr, key_);
    return r123::u01<double>(r.v[0]);
  }

 private:
  Philox::key_type key_;
  std::uint64_t word2_;
};

}  // namespace tradeoff
