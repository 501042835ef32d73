#include "validation/confidence_interval.h"

#include <algorithm>
#include <boost/math/distributions/students_t.hpp>
#include <cmath>

namespace tradeoff {

bool Interval::contains(double v) const {
  const double tol = 1e-9 * std::max({1.0, std::abs(low), std::abs(high)});
  return v >= low - tol && v <= high + tol;
}

Interval wilson_interval(std::uint64_t successes, std::uint64_t n, double z) {
  const double k = static_cast<double>(successes), nn = static_cast<double>(n);
  const double z2 = z * z;
  const double centre = (k + 0.5 * z2) / (nn + z2);
  const double half = z * std::sqrt(k * (nn - k) / nn + 0.25 * z2) / (nn + z2);
  Interval iv;
  iv.estimate = k / nn;
  iv.low = std::max(0.0, centre - half);
  iv.high = std::min(1.0, centre + half);
  return iv;
}

Interval mean_interval(double mean, double sum_squared_deviations, std::uint64_t n) {
  Interval iv;
  iv.estimate = iv.low = iv.high = mean;
  if (n < 2) return iv;
  const double nn = static_cast<double>(n);
  const double s = std::sqrt(std::max(0.0, sum_squared_deviations) / (nn - 1.0));
  const boost::math::students_t dist(nn - 1.0);
  const double t = boost::math::quantile(boost::math::complement(dist, 0.025));
  const double half = t * s / std::sqrt(nn);
  iv.low = mean - half;
  iv.high = mean + half;
  return iv;
}

}  // namespace tradeoff
