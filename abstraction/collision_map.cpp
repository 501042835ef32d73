#include "abstraction/collision_map.h"

#include <algorithm>
#include <cmath>

#include "abstraction/geometry.h"

namespace tradeoff {

CollisionMap::CollisionMap(const Workspace& workspace, double robot_radius_m, double cell_m)
    : ws_(workspace), radius_(robot_radius_m) {
  x0_ = ws_.x_min_m;
  y0_ = ws_.y_min_m;
  const double w = ws_.x_max_m - ws_.x_min_m, h = ws_.y_max_m - ws_.y_min_m;
  auto cells_for = [&](double c) { return std::max(1.0, std::ceil(w / c)) * std::max(1.0, std::ceil(h / c)); };
  if (cells_for(cell_m) > static_cast<double>(kMaxCells)) {
    cell_m = std::max(cell_m, std::sqrt(w * h / static_cast<double>(kMaxCells)));
    while (cells_for(cell_m) > static_cast<double>(kMaxCells)) cell_m *= 1.0625;
  }
  inv_cell_ = 1.0 / cell_m;
  nx_ = std::max(1, static_cast<int>(std::ceil((ws_.x_max_m - ws_.x_min_m) / cell_m)));
  ny_ = std::max(1, static_cast<int>(std::ceil((ws_.y_max_m - ws_.y_min_m) / cell_m)));
  cells_.assign(static_cast<std::size_t>(nx_) * ny_, kMixedCell);
  const double half_diag = cell_m * std::sqrt(0.5);
  for (int iy = 0; iy < ny_; ++iy)
    for (int ix = 0; ix < nx_; ++ix) {
      const double cx = x0_ + (ix + 0.5) * cell_m, cy = y0_ + (iy + 0.5) * cell_m;
      const double c = clearance(cx, cy);
      // clearance is 1-Lipschitz, so a cell whose centre is further than half a diagonal from
      // the boundary of the collision set lies wholly on one side of it.
      std::uint8_t v = kMixedCell;
      if (c > half_diag * 1.0001) v = kFreeCell;
      if (c < -half_diag * 1.0001) v = kBlockedCell;
      cells_[static_cast<std::size_t>(iy) * nx_ + ix] = v;
    }
}

double CollisionMap::clearance(double x, double y) const {
  double c = std::min({x - ws_.x_min_m, ws_.x_max_m - x, y - ws_.y_min_m, ws_.y_max_m - y});
  for (const Polygon& p : ws_.obstacles) c = std::min(c, signed_distance(p, x, y));
  return c - radius_;
}

}  // namespace tradeoff
