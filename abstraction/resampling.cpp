#include "abstraction/resampling.h"

#include <stdexcept>

namespace tradeoff {

std::vector<std::uint32_t> systematic_indices(std::size_t k, std::size_t n, double u) {
  if (k == 0) throw std::invalid_argument("systematic_indices: no survivors");
  if (!(u >= 0.0 && u <= 1.0)) throw std::invalid_argument("systematic_indices: u outside [0, 1]");
  std::vector<std::uint32_t> idx(n);
  // Integer arithmetic for (m + u) k / N keeps the result exact and platform independent.
  const double uk = u * static_cast<double>(k);
  for (std::size_t m = 0; m < n; ++m) {
    const double pos = (static_cast<double>(m) * static_cast<double>(k) + uk) / static_cast<double>(n);
    std::size_t s = static_cast<std::size_t>(pos);
    if (s >= k) s = k - 1;
    idx[m] = static_cast<std::uint32_t>(s);
  }
  return idx;
}

void resample(BeliefParticles& b, const std::vector<std::uint32_t>& survivors, std::size_t n,
              double u) {
  const std::vector<std::uint32_t> idx = systematic_indices(survivors.size(), n, u);
  for (int d = 0; d < b.dim; ++d) {
    std::vector<double> nx(n), nxh(n);
    for (std::size_t m = 0; m < n; ++m) {
      nx[m] = b.x[d][survivors[idx[m]]];
      nxh[m] = b.xh[d][survivors[idx[m]]];
    }
    b.x[d] = std::move(nx);
    b.xh[d] = std::move(nxh);
  }
  if (b.per_particle_covariance())
    for (auto& e : b.p) {
      std::vector<double> ne(n);
      for (std::size_t m = 0; m < n; ++m) ne[m] = e[survivors[idx[m]]];
      e = std::move(ne);
    }
}

}  // namespace tradeoff
