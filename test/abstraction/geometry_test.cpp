#include "abstraction/geometry.h"

#include <gtest/gtest.h>

#include <utility>

#include "abstraction/collision_map.h"

namespace tradeoff {
namespace {

const Polygon kSquare = {{0, 0}, {2, 0}, {2, 2}, {0, 2}};

TEST(Geometry, PointInPolygonAndSignedDistance) {
  EXPECT_TRUE(point_in_polygon(kSquare, 1, 1));
  EXPECT_FALSE(point_in_polygon(kSquare, 3, 1));
  EXPECT_DOUBLE_EQ(signed_distance(kSquare, 1, 1), -1.0);
  EXPECT_DOUBLE_EQ(signed_distance(kSquare, 3, 1), 1.0);
  EXPECT_DOUBLE_EQ(signed_distance(kSquare, 5, 6), 5.0);  // to the corner (2, 2)
  EXPECT_DOUBLE_EQ(doubled_area(kSquare), 8.0);
}

// The even-odd rule with half-open edges (docs/semantics.md, "Workspace tests"): for the square
// [0, 2] x [0, 2] the inside is exactly [0, 2) x [0, 2) — left and bottom edges in, right and top
// edges out, and of the corners only (0, 0). Counted by hand: a point on the left edge crosses
// only the right edge (x < 2); on the right edge it crosses neither (2 < 2 is false); on the top
// edge neither vertical edge spans y = 2 half-openly ((y_a > 2) != (y_b > 2) fails for both).
TEST(Geometry, PointInPolygonOnAnEdgeFollowsTheHalfOpenRule) {
  EXPECT_TRUE(point_in_polygon(kSquare, 0, 1));   // left edge
  EXPECT_FALSE(point_in_polygon(kSquare, 2, 1));  // right edge
  EXPECT_TRUE(point_in_polygon(kSquare, 1, 0));   // bottom edge
  EXPECT_FALSE(point_in_polygon(kSquare, 1, 2));  // top edge
  EXPECT_TRUE(point_in_polygon(kSquare, 0, 0));
  EXPECT_FALSE(point_in_polygon(kSquare, 2, 0));
  EXPECT_FALSE(point_in_polygon(kSquare, 2, 2));
  EXPECT_FALSE(point_in_polygon(kSquare, 0, 2));
  // The vertex order does not matter.
  const Polygon clockwise = {{0, 0}, {0, 2}, {2, 2}, {2, 0}};
  for (const auto& [x, y] : {std::pair{0.0, 1.0}, std::pair{2.0, 1.0}, std::pair{1.0, 0.0}, std::pair{1.0, 2.0},
                             std::pair{0.0, 0.0}, std::pair{2.0, 2.0}})
    EXPECT_EQ(point_in_polygon(clockwise, x, y), point_in_polygon(kSquare, x, y)) << x << "," << y;
}

TEST(Geometry, DetectsSelfIntersection) {
  EXPECT_FALSE(is_self_intersecting(kSquare));
  const Polygon bowtie = {{0, 0}, {2, 2}, {2, 0}, {0, 2}};
  EXPECT_TRUE(is_self_intersecting(bowtie));
}

TEST(CollisionMap, AgreesWithTheExactTestEverywhere) {
  Workspace ws;
  ws.x_min_m = 0;
  ws.x_max_m = 4;
  ws.y_min_m = 0;
  ws.y_max_m = 3;
  ws.obstacles = {{{1, 1}, {2, 1.2}, {1.6, 2.1}}, {{3, 0.5}, {3.5, 0.5}, {3.5, 1}, {3, 1}}};
  for (double radius : {0.0, 0.3}) {
    const CollisionMap map(ws, radius, 0.05);
    for (int a = -10; a <= 410; ++a)
      for (int b = -10; b <= 310; b += 3) {
        const double x = a * 0.01 + 0.0013, y = b * 0.01 + 0.0007;
        bool exact = x < radius || x > 4 - radius || y < radius || y > 3 - radius;
        for (const auto& p : ws.obstacles) exact = exact || signed_distance(p, x, y) < radius;
        ASSERT_EQ(map.collides(x, y), exact) << x << "," << y << " r=" << radius;
      }
  }
}

// The largest workspace the loader accepts (10^6 m^2, here as 10^5 m x 10 m and 10^3 m x 10^3 m):
// at 2 cm cells the raster would take 2.5 * 10^9 bytes; it is capped at kMaxCells, with coarser
// cells, and still agrees with the exact test.
TEST(CollisionMap, HugeWorkspacesKeepTheRasterBoundedAndExact) {
  for (auto [w, h] : {std::pair{1000.0, 1000.0}, std::pair{100000.0, 10.0}}) {
    Workspace ws;
    ws.x_min_m = 0;
    ws.x_max_m = w;
    ws.y_min_m = 0;
    ws.y_max_m = h;
    ws.obstacles = {{{1, 1}, {2, 1.2}, {1.6, 2.1}}, {{3, 0.5}, {3.5, 0.5}, {3.5, 1}, {3, 1}}};
    const CollisionMap map(ws, 0.3);
    EXPECT_LE(map.cell_count(), CollisionMap::kMaxCells) << w << " x " << h;
    EXPECT_GT(map.cell_count(), CollisionMap::kMaxCells / 2) << "cells coarser than needed";
    for (int a = -10; a <= 500; ++a)
      for (int b = -10; b <= 300; b += 3) {
        const double x = a * 0.01 + 0.0013, y = b * 0.01 + 0.0007;
        bool exact = x < 0.3 || x > w - 0.3 || y < 0.3 || y > h - 0.3;
        for (const auto& p : ws.obstacles) exact = exact || signed_distance(p, x, y) < 0.3;
        ASSERT_EQ(map.collides(x, y), exact) << x << "," << y;
      }
  }
}

// Collision iff clearance < 0 (docs/semantics.md): touching is free. A point robot exactly on
// a bound does not collide, at any of the four (also where the raster's width is a whole number
// of cells, 10 m / 0.02 m, so that x = x_max is the raster's upper edge); a hair outside does.
// A disc of radius 0.5 exactly tangent to an obstacle's edge (distance 0.5, exact in binary)
// does not collide; a hair closer does.
TEST(CollisionMap, TouchingIsNotACollision) {
  Workspace ws;
  ws.x_min_m = 0;
  ws.x_max_m = 10;
  ws.y_min_m = 0;
  ws.y_max_m = 10;
  ws.obstacles = {{{2, 2}, {4, 2}, {4, 4}, {2, 4}}};
  const CollisionMap point(ws, 0.0);
  for (const auto& [x, y] : {std::pair{10.0, 5.0}, std::pair{5.0, 10.0}, std::pair{10.0, 10.0}, std::pair{0.0, 5.0},
                             std::pair{5.0, 0.0}, std::pair{0.0, 0.0}})
    EXPECT_FALSE(point.collides(x, y)) << x << "," << y;
  for (const auto& [x, y] : {std::pair{10.000001, 5.0}, std::pair{5.0, 10.000001}, std::pair{-0.000001, 5.0},
                             std::pair{5.0, -0.000001}})
    EXPECT_TRUE(point.collides(x, y)) << x << "," << y;
  EXPECT_TRUE(point.collides(3.0, 3.0));

  const CollisionMap disc(ws, 0.5);
  EXPECT_FALSE(disc.collides(1.5, 3.0));       // 0.5 from the left edge x = 2
  EXPECT_TRUE(disc.collides(1.500001, 3.0));
  EXPECT_FALSE(disc.collides(3.0, 4.5));       // 0.5 from the top edge y = 4
  EXPECT_TRUE(disc.collides(3.0, 4.499999));
  EXPECT_FALSE(disc.collides(0.5, 5.0));       // 0.5 from the bound x = 0
  EXPECT_TRUE(disc.collides(0.499999, 5.0));
}

// A wall between two free points: the segment crossing it meets it, one passing beside it or
// ending short of it does not, and a segment wholly inside meets it without crossing an edge.
TEST(Geometry, SegmentMeetsPolygonWhereItCrossesOrLiesInside) {
  const Polygon wall{{4, 0}, {5, 0}, {5, 6}, {4, 6}};
  EXPECT_TRUE(segment_meets_polygon(wall, {1, 3}, {8, 3}));    // straight through
  EXPECT_TRUE(segment_meets_polygon(wall, {1, 1}, {8, 7}));    // diagonally through
  EXPECT_FALSE(segment_meets_polygon(wall, {1, 7}, {8, 7}));   // above its top (y = 6)
  EXPECT_FALSE(segment_meets_polygon(wall, {1, 3}, {3.9, 3}));  // ends short of it
  EXPECT_TRUE(segment_meets_polygon(wall, {4.2, 1}, {4.8, 5}));  // wholly inside
  EXPECT_TRUE(segment_meets_polygon(wall, {1, 6}, {8, 6}));    // along its top edge: touching meets
}

}  // namespace
}  // namespace tradeoff

