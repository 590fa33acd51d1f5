// SPDX-License-Identifier: Apache-2.0
// Exact point location in rings and polygons with holes: inside, boundary, outside.
#include <gtest/gtest.h>

#include "msum/polygon.hpp"

namespace msum {
namespace {

RatPoint q(const char* x, const char* y) { return RatPoint(mpq_class(x), mpq_class(y)); }

Ring square(Coord x0, Coord y0, Coord size) { return {{x0, y0}, {x0 + size, y0}, {x0 + size, y0 + size}, {x0, y0 + size}}; }

PolygonWithHoles frame() {
  // 10 x 10 square with a 4 x 4 hole at (3, 3); a collinear vertex (5, 0) on the bottom edge.
  Ring outer{{0, 0}, {5, 0}, {10, 0}, {10, 10}, {0, 10}};
  return PolygonWithHoles::from_rings({outer, square(3, 3, 4)}).value();
}

TEST(LocatePolygonWithHoles, GridPoints) {
  PolygonWithHoles p = frame();
  EXPECT_EQ(locate(p, RatPoint(Point{1, 1})), Location::Inside);
  EXPECT_EQ(locate(p, RatPoint(Point{0, 0})), Location::Boundary);   // outer vertex
  EXPECT_EQ(locate(p, RatPoint(Point{5, 0})), Location::Boundary);   // collinear vertex
  EXPECT_EQ(locate(p, RatPoint(Point{10, 5})), Location::Boundary);  // outer edge
  EXPECT_EQ(locate(p, RatPoint(Point{3, 3})), Location::Boundary);   // hole vertex
  EXPECT_EQ(locate(p, RatPoint(Point{3, 5})), Location::Boundary);   // hole edge
  EXPECT_EQ(locate(p, RatPoint(Point{5, 5})), Location::Outside);    // in the hole
  EXPECT_EQ(locate(p, RatPoint(Point{11, 5})), Location::Outside);
  EXPECT_EQ(locate(p, RatPoint(Point{-1, 0})), Location::Outside);   // on the line of an edge
  EXPECT_EQ(locate(p, RatPoint(Point{5, 10})), Location::Boundary);
  EXPECT_EQ(locate(p, RatPoint(Point{5, 11})), Location::Outside);
}

TEST(LocatePolygonWithHoles, RationalPoints) {
  PolygonWithHoles p = frame();
  EXPECT_EQ(locate(p, q("1/3", "1/3")), Location::Inside);
  EXPECT_EQ(locate(p, q("1/3", "0")), Location::Boundary);
  EXPECT_EQ(locate(p, q("-1/3", "0")), Location::Outside);
  EXPECT_EQ(locate(p, q("3", "10/3")), Location::Boundary);          // on the hole's left edge
  EXPECT_EQ(locate(p, q("29999/10000", "5")), Location::Inside);     // just left of the hole
  EXPECT_EQ(locate(p, q("30001/10000", "5")), Location::Outside);    // just inside the hole
  EXPECT_EQ(locate(p, q("10", "99999999/10000000")), Location::Boundary);
  EXPECT_EQ(locate(p, q("100000001/10000000", "5")), Location::Outside);
}

TEST(LocateRing, EitherOrientationAndVerticesAtQueryHeight) {
  // A diamond: vertices exactly at the query's height exercise the half-open rule.
  RatRing ccw = to_rat_ring({{0, -2}, {2, 0}, {0, 2}, {-2, 0}});
  RatRing cw(ccw.rbegin(), ccw.rend());
  for (const RatRing* r : {&ccw, &cw}) {
    EXPECT_EQ(locate(*r, RatPoint(Point{0, 0})), Location::Inside);
    EXPECT_EQ(locate(*r, RatPoint(Point{2, 0})), Location::Boundary);
    EXPECT_EQ(locate(*r, RatPoint(Point{-3, 0})), Location::Outside);
    EXPECT_EQ(locate(*r, RatPoint(Point{3, 0})), Location::Outside);
    EXPECT_EQ(locate(*r, q("1", "1")), Location::Boundary);
    EXPECT_EQ(locate(*r, q("1", "99/100")), Location::Inside);
    EXPECT_EQ(locate(*r, q("1", "101/100")), Location::Outside);
    EXPECT_EQ(locate(*r, RatPoint(Point{0, 2})), Location::Boundary);
    EXPECT_EQ(locate(*r, RatPoint(Point{0, 3})), Location::Outside);
  }
}

TEST(LocateRing, NonConvexWithHorizontalEdges) {
  // A U shape: the query line y = 2 runs along the inner bottom edge.
  RatRing u = to_rat_ring({{0, 0}, {6, 0}, {6, 6}, {4, 6}, {4, 2}, {2, 2}, {2, 6}, {0, 6}});
  EXPECT_EQ(locate(u, RatPoint(Point{1, 2})), Location::Inside);
  EXPECT_EQ(locate(u, RatPoint(Point{3, 2})), Location::Boundary);
  EXPECT_EQ(locate(u, RatPoint(Point{5, 2})), Location::Inside);
  EXPECT_EQ(locate(u, RatPoint(Point{3, 3})), Location::Outside);
  EXPECT_EQ(locate(u, RatPoint(Point{7, 2})), Location::Outside);
  EXPECT_EQ(locate(u, q("3", "199/100")), Location::Inside);
}

TEST(LocatePolygonWithHoles, LargeCoordinatesTakeTheExactPath) {
  PolygonWithHoles p = PolygonWithHoles::from_rings({{{-kMaxAbsCoord, -kMaxAbsCoord},
                                                      {kMaxAbsCoord, -kMaxAbsCoord},
                                                      {kMaxAbsCoord, kMaxAbsCoord}}})
                           .value();
  EXPECT_EQ(locate(p, RatPoint(Point{0, 0})), Location::Boundary);  // on the diagonal
  EXPECT_EQ(locate(p, RatPoint(Point{1, 0})), Location::Inside);
  EXPECT_EQ(locate(p, RatPoint(Point{0, 1})), Location::Outside);
  EXPECT_EQ(locate(p, q("1/1000000000000", "0")), Location::Inside);
  EXPECT_EQ(locate(p, q("0", "1/1000000000000")), Location::Outside);
}

}  // namespace
}  // namespace msum
