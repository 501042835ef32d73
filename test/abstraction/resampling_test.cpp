#include "abstraction/resampling.h"

#include <gtest/gtest.h>

namespace tradeoff {
namespace {

TEST(SystematicResampling, KeepsTheParticleCountAndSpreadsCopiesEvenly) {
  for (std::size_t k : {1u, 3u, 7u, 100u, 999u})
    for (double u : {0.0, 0.3, 0.999}) {
      const auto idx = systematic_indices(k, 1000, u);
      ASSERT_EQ(idx.size(), 1000u);
      std::vector<int> copies(k, 0);
      for (auto i : idx) {
        ASSERT_LT(i, k);
        copies[i]++;
      }
      // Systematic resampling with equal weights gives every survivor floor or ceil of N/k.
      for (int c : copies) {
        EXPECT_GE(c, static_cast<int>(1000 / k));
        EXPECT_LE(c, static_cast<int>((1000 + k - 1) / k));
      }
    }
}

TEST(SystematicResampling, IsUnbiasedOverTheUniform) {
  // The expected number of copies of each survivor, averaged over u in (0, 1), is N/k exactly.
  const std::size_t k = 7, n = 20;
  std::vector<double> mean(k, 0.0);
  const int grid = 7000;
  for (int g = 0; g < grid; ++g) {
    const auto idx = systematic_indices(k, n, (g + 0.5) / grid);
    for (auto i : idx) mean[i] += 1.0 / grid;
  }
  for (double m : mean) EXPECT_NEAR(m, static_cast<double>(n) / k, 1e-3);
}

TEST(SystematicResampling, CopiesTheSurvivorsStates) {
  BeliefParticles b;
  b.resize(2, 4);
  for (int p = 0; p < 4; ++p) {
    b.x[0][p] = p;
    b.xh[1][p] = 10 + p;
  }
  resample(b, {1, 3}, 6, 0.5);
  ASSERT_EQ(b.size(), 6u);
  for (std::size_t m = 0; m < 6; ++m) {
    EXPECT_TRUE(b.x[0][m] == 1 || b.x[0][m] == 3);
    EXPECT_EQ(b.xh[1][m], 10 + b.x[0][m]);
  }
}

// A particle's own covariance travels with it.
TEST(SystematicResampling, CopiesPerParticleCovariances) {
  BeliefParticles b;
  b.resize(4, 5);
  b.set_per_particle_covariance(Cov::Zero(4, 4));
  for (int p = 0; p < 5; ++p) {
    b.x[0][p] = p;
    for (int e = 0; e < kCovEntries; ++e) b.p[e][p] = 100 * p + e;
  }
  resample(b, {0, 2, 4}, 7, 0.3);
  ASSERT_EQ(b.size(), 7u);
  for (int e = 0; e < kCovEntries; ++e) ASSERT_EQ(b.p[e].size(), 7u);
  for (std::size_t m = 0; m < 7; ++m) {
    EXPECT_TRUE(b.x[0][m] == 0 || b.x[0][m] == 2 || b.x[0][m] == 4);
    for (int e = 0; e < kCovEntries; ++e) EXPECT_EQ(b.p[e][m], 100 * b.x[0][m] + e);
  }
}

}  // namespace
}  // namespace tradeoff
