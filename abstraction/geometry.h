// Planar geometry for workspaces: point-in-polygon, signed distance to a polygon, and the
// validity checks the scenario loader needs (degenerate or self-intersecting polygons).
// Pure functions on Point2/Polygon; no allocation in the hot paths.
#pragma once

#include "abstraction/scenario.h"

namespace tradeoff {

// Even-odd crossing test with half-open edges: an edge (a, b) counts when (a.y > y) != (b.y > y)
// and x < its crossing's x. On an axis-aligned rectangle the left and bottom edges are inside,
// the right and top edges outside (docs/semantics.md, "Workspace tests").
bool point_in_polygon(const Polygon& poly, double x, double y);

// Euclidean distance from (x, y) to the polygon's boundary.
double distance_to_boundary(const Polygon& poly, double x, double y);

// Negative inside, positive outside, magnitude = distance to the boundary.
double signed_distance(const Polygon& poly, double x, double y);

// Twice the signed area (positive for counter-clockwise vertex order).
double doubled_area(const Polygon& poly);

// True if two non-adjacent edges intersect or touch.
bool is_self_intersecting(const Polygon& poly);

// True if the segment from a to b meets the polygon: crosses or touches an edge, or lies inside.
bool segment_meets_polygon(const Polygon& poly, const Point2& a, const Point2& b);

}  // namespace tradeoff
