// CollisionMap: the collision test run at every integration step of every particle. A raster
// classifies cells as surely free, surely in collision, or mixed; only mixed cells (near an
// obstacle boundary) fall back to the exact polygon test, so the answer is exact and fast.
// Collision = the robot's disc (radius = footprint circumradius, 0 for point robots) meets an
// obstacle, or leaves the workspace bounds. Immutable after construction; thread-safe to read.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "abstraction/scenario.h"

namespace tradeoff {

class CollisionMap {
 public:
  // The raster has at most kMaxCells cells (one byte each): a workspace too large for cells of
  // `cell_m` gets larger cells, which leaves every answer exact (more points fall back to the
  // polygon test) and bounds the map's memory whatever the bounds.
  static constexpr std::size_t kMaxCells = std::size_t{1} << 22;
  CollisionMap(const Workspace& workspace, double robot_radius_m, double cell_m = 0.02);
  std::size_t cell_count() const { return cells_.size(); }

  // Exactly clearance(x, y) < 0. The raster covers [x_min, x_min + nx cell] x [y_min, ...]; a
  // point on its upper edge (x = x_max when the width is a whole number of cells) belongs to the
  // last cell, which then touches the bound and is mixed, so the exact test decides it.
  bool collides(double x, double y) const {
    const double fx = (x - x0_) * inv_cell_, fy = (y - y0_) * inv_cell_;
    if (!(fx >= 0.0 && fy >= 0.0 && fx <= nx_ && fy <= ny_)) return true;  // also catches NaN
    const std::size_t ix = std::min(static_cast<std::size_t>(fx), static_cast<std::size_t>(nx_ - 1));
    const std::size_t iy = std::min(static_cast<std::size_t>(fy), static_cast<std::size_t>(ny_ - 1));
    const std::uint8_t c = cells_[iy * static_cast<std::size_t>(nx_) + ix];
    if (c != kMixedCell) return c == kBlockedCell;
    return clearance(x, y) < 0.0;
  }

  // Signed clearance of the robot disc: min(x - x_min, x_max - x, y - y_min, y_max - y, signed
  // distance to each obstacle) - radius, the signed distance negative inside (point_in_polygon);
  // negative means collision, 0 (touching) does not (1-Lipschitz in the position).
  double clearance(double x, double y) const;

  double robot_radius_m() const { return radius_; }

  // The raster as the particle kernel reads it, so that its loop over lanes computes every cell
  // index in vector registers and calls clearance() only for points in mixed cells; it must
  // answer exactly as collides().
  struct Raster {
    double x0, y0, inv_cell;
    int nx, ny;
    const std::uint8_t* cells;
  };
  Raster raster() const { return {x0_, y0_, inv_cell_, nx_, ny_, cells_.data()}; }
  static constexpr std::uint8_t kFreeCell = 0, kBlockedCell = 1, kMixedCell = 2;

 private:
  Workspace ws_;
  double radius_;
  double x0_, y0_, inv_cell_;
  int nx_, ny_;
  std::vector<std::uint8_t> cells_;
};

}  // namespace tradeoff
