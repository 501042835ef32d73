#include "validation/confidence_interval.h"

#include <cmath>
#include <gtest/gtest.h>

namespace tradeoff {
namespace {

// Wilson interval of 5 successes in 10: centre (5 + z^2/2) / (10 + z^2) = 0.5, half-width
// z sqrt(2.5 + z^2/4) / (10 + z^2) = 0.26340 (the textbook [0.2366, 0.7634]).
TEST(WilsonInterval, MatchesTheHandComputedValue) {
  const Interval iv = wilson_interval(5, 10);
  const double z = kZ95, z2 = z * z;
  const double half = z * std::sqrt(2.5 + z2 / 4) / (10 + z2);
  EXPECT_DOUBLE_EQ(iv.estimate, 0.5);
  EXPECT_NEAR(iv.low, 0.5 - half, 1e-15);
  EXPECT_NEAR(iv.high, 0.5 + half, 1e-15);
  EXPECT_NEAR(iv.low, 0.2366, 5e-5);
  EXPECT_NEAR(iv.high, 0.7634, 5e-5);
}

// At k = 0 the interval is [0, z^2 / (n + z^2)], not the degenerate normal interval [0, 0].
TEST(WilsonInterval, StaysOpenAtZeroAndOne) {
  const Interval zero = wilson_interval(0, 100);
  EXPECT_EQ(zero.low, 0.0);
  EXPECT_NEAR(zero.high, kZ95 * kZ95 / (100 + kZ95 * kZ95), 1e-15);
  const Interval all = wilson_interval(100, 100);
  EXPECT_EQ(all.high, 1.0);
  EXPECT_NEAR(all.low, 1.0 - zero.high, 1e-15);
  EXPECT_TRUE(all.contains(1.0));
  EXPECT_FALSE(all.contains(0.9));
}

// t_{0.975, 9} = 2.2621571628; s = 1, n = 10: half-width 2.2621571628 / sqrt(10).
TEST(MeanInterval, UsesStudentsTQuantile) {
  const Interval iv = mean_interval(3.0, 9.0, 10);  // sum of squared deviations 9 -> s = 1
  EXPECT_NEAR(iv.half_width(), 2.2621571628 / std::sqrt(10.0), 1e-9);
  EXPECT_DOUBLE_EQ(iv.estimate, 3.0);
  // For large n it approaches the normal interval.
  const Interval big = mean_interval(0.0, 99999.0, 100000);
  EXPECT_NEAR(big.half_width(), kZ95 / std::sqrt(100000.0), 1e-7);
}

TEST(MeanInterval, HasZeroWidthForConstantSamplesAndContainsOnlyTheValue) {
  const Interval iv = mean_interval(42.5, 0.0, 1000);
  EXPECT_EQ(iv.half_width(), 0.0);
  EXPECT_TRUE(iv.contains(42.5));
  EXPECT_TRUE(iv.contains(42.5 + 1e-12));  // rounding tolerance
  EXPECT_FALSE(iv.contains(42.6));
}

}  // namespace
}  // namespace tradeoff
