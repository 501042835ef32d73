// ConvexHull: facets of the convex hull of a full-dimensional point set in 2 to 4 dimensions,
// by Qhull (reentrant C library, default merging; one retry with joggled input, QJ, on a
// precision error). A thin wrapper so the solver never sees Qhull's macros; it does not handle
// lower-dimensional input (the Pareto code guarantees full dimension, see pareto_front.cpp).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace tradeoff {

struct HullFacet {
  std::vector<double> normal;           // outward unit normal
  double offset = 0.0;                  // normal . x + offset = 0 on the facet, <= 0 inside
  std::vector<std::uint32_t> vertices;  // indices of input points, sorted
};

// `coords` holds the points one after another (dim values each). Throws std::runtime_error
// with Qhull's message when Qhull fails.
std::vector<HullFacet> convex_hull_facets(const std::vector<double>& coords, int dim);

}  // namespace tradeoff
