#include "abstraction/geometry.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tradeoff {
namespace {

double segment_distance(double px, double py, const Point2& a, const Point2& b) {
  const double dx = b.x_m - a.x_m, dy = b.y_m - a.y_m;
  const double len2 = dx * dx + dy * dy;
  double t = len2 > 0 ? ((px - a.x_m) * dx + (py - a.y_m) * dy) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  const double cx = a.x_m + t * dx - px, cy = a.y_m + t * dy - py;
  return std::sqrt(cx * cx + cy * cy);
}

double cross(const Point2& o, const Point2& a, const Point2& b) {
  return (a.x_m - o.x_m) * (b.y_m - o.y_m) - (a.y_m - o.y_m) * (b.x_m - o.x_m);
}

bool on_segment(const Point2& a, const Point2& b, const Point2& p) {
  return std::min(a.x_m, b.x_m) <= p.x_m && p.x_m <= std::max(a.x_m, b.x_m) &&
         std::min(a.y_m, b.y_m) <= p.y_m && p.y_m <= std::max(a.y_m, b.y_m);
}

bool segments_intersect(const Point2& a, const Point2& b, const Point2& c, const Point2& d) {
  const double d1 = cross(c, d, a), d2 = cross(c, d, b), d3 = cross(a, b, c), d4 = cross(a, b, d);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0)))
    return true;
  if (d1 == 0 && on_segment(c, d, a)) return true;
  if (d2 == 0 && on_segment(c, d, b)) return true;
  if (d3 == 0 && on_segment(a, b, c)) return true;
  if (d4 == 0 && on_segment(a, b, d)) return true;
  return false;
}

}  // namespace

bool point_in_polygon(const Polygon& poly, double x, double y) {
  bool inside = false;
  const std::size_t n = poly.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const Point2& a = poly[i];
    const Point2& b = poly[j];
    if ((a.y_m > y) != (b.y_m > y)) {
      const double x_cross = a.x_m + (y - a.y_m) * (b.x_m - a.x_m) / (b.y_m - a.y_m);
      if (x < x_cross) inside = !inside;
    }
  }
  return inside;
}

double distance_to_boundary(const Polygon& poly, double x, double y) {
  double best = std::numeric_limits<double>::infinity();
  const std::size_t n = poly.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++)
    best = std::min(best, segment_distance(x, y, poly[j], poly[i]));
  return best;
}

double signed_distance(const Polygon& poly, double x, double y) {
  const double d = distance_to_boundary(poly, x, y);
  return point_in_polygon(poly, x, y) ? -d : d;
}

double doubled_area(const Polygon& poly) {
  double a = 0.0;
  const std::size_t n = poly.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++)
    a += poly[j].x_m * poly[i].y_m - poly[i].x_m * poly[j].y_m;
  return a;
}

bool is_self_intersecting(const Polygon& poly) {
  const std::size_t n = poly.size();
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t k = i + 1; k < n; ++k) {
      // Adjacent edges share a vertex by construction; skip them.
      if (k == i + 1 || (i == 0 && k == n - 1)) continue;
      if (segments_intersect(poly[i], poly[(i + 1) % n], poly[k], poly[(k + 1) % n])) return true;
    }
  }
  return false;
}

bool segment_meets_polygon(const Polygon& poly, const Point2& a, const Point2& b) {
  const std::size_t n = poly.size();
  for (std::size_t k = 0; k < n; ++k)
    if (segments_intersect(a, b, poly[k], poly[(k + 1) % n])) return true;
  // No edge crossed: the segment lies wholly inside or wholly outside.
  return point_in_polygon(poly, a.x_m, a.y_m);
}

}  // namespace tradeoff
