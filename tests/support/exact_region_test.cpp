// SPDX-License-Identifier: Apache-2.0
// Tests of the oracle's exact region comparison, point location and point oracle on hand-made regions.
#include <gtest/gtest.h>

#include "support/exact_region.hpp"

namespace msum::oracle {
namespace {

QPoint q(long x, long y) { return {mpq_class(x), mpq_class(y)}; }
QPoint qs(const char* x, const char* y) { return {mpq_class(x), mpq_class(y)}; }

QRing square(long x0, long y0, long side) { return {q(x0, y0), q(x0 + side, y0), q(x0 + side, y0 + side), q(x0, y0 + side)}; }

QRing reversed(QRing r) {
  std::reverse(r.begin(), r.end());
  return r;
}

TEST(RegionCompare, StartVertexAndCollinearVerticesDoNotMatter) {
  const QRegion a{square(0, 0, 4)};
  const QRegion b{{q(4, 4), q(2, 4), q(0, 4), q(0, 0), q(1, 0), q(3, 0), q(4, 0), q(4, 2)}};
  const RegionDiff d = compare_regions(a, b);
  EXPECT_TRUE(d.equal()) << d.describe("a", "b");
  EXPECT_EQ(canonical_boundary(a).size(), 4u);
}

TEST(RegionCompare, PinchedRingEqualsTwoTouchingRings) {
  // Two squares touching at (2, 2): once as two rings, once as one ring through the pinch twice.
  const QRegion two{square(0, 0, 2), square(2, 2, 2)};
  const QRegion one{{q(0, 0), q(2, 0), q(2, 2), q(4, 2), q(4, 4), q(2, 4), q(2, 2), q(0, 2)}};
  const RegionDiff d = compare_regions(two, one);
  EXPECT_TRUE(d.equal()) << d.describe("two", "one");
  EXPECT_EQ(d.area_a, 8);
}

TEST(RegionCompare, HoleTouchingOuterAsHoleOrAsWeaklySimpleRing) {
  // Square [0,4]^2 with the triangular hole (0,0),(1,3),(3,1) touching the outer corner:
  // as an outer ring plus a clockwise hole, and as one ring that walks around the hole at the corner.
  const QRegion holed{square(0, 0, 4), {q(0, 0), q(1, 3), q(3, 1)}};
  const QRegion walked{{q(0, 0), q(1, 3), q(3, 1), q(0, 0), q(4, 0), q(4, 4), q(0, 4)}};
  const RegionDiff d = compare_regions(holed, walked);
  EXPECT_TRUE(d.equal()) << d.describe("holed", "walked");
  EXPECT_EQ(d.area_a, mpq_class(16) - 4);
}

TEST(RegionCompare, CollinearPiecesFromDifferentRingsMerge) {
  // Abutting collinear pieces of one line merge into one maximal segment.
  const QRegion pieces{{q(0, 0), q(1, 0), q(2, 0), q(4, 0), q(4, 1), q(3, 1), q(0, 1)}};
  const QRegion whole{{q(0, 0), q(4, 0), q(4, 1), q(0, 1)}};
  EXPECT_TRUE(compare_regions(pieces, whole).equal());
}

TEST(RegionCompare, ReportsTheMissingHole) {
  const QRegion with_hole{square(0, 0, 6), reversed(square(2, 2, 2))};
  const QRegion without{square(0, 0, 6)};
  const RegionDiff d = compare_regions(with_hole, without);
  EXPECT_FALSE(d.equal());
  EXPECT_EQ(d.area_a, 32);
  EXPECT_EQ(d.area_b, 36);
  EXPECT_EQ(d.only_a.size(), 4u);
  EXPECT_TRUE(d.only_b.empty());
  const std::string text = d.describe("msum", "cgal");
  EXPECT_NE(text.find("only in msum"), std::string::npos) << text;
}

TEST(RegionCompare, OrientationMatters) {
  // The same ring reversed is a different oriented boundary (a hole, not a polygon).
  const QRegion a{square(0, 0, 2)};
  const QRegion b{reversed(square(0, 0, 2))};
  EXPECT_FALSE(compare_regions(a, b).equal());
}

TEST(RegionCompare, RationalCoordinatesAndSlopes) {
  const QRegion a{{qs("0", "0"), qs("7/2", "1/3"), qs("1", "5/2")}};
  const QRegion b{{qs("7/2", "1/3"), qs("1", "5/2"), qs("1/2", "5/4"), qs("0", "0"), qs("7/4", "1/6")}};
  const RegionDiff d = compare_regions(a, b);
  EXPECT_TRUE(d.equal()) << d.describe("a", "b");
}

TEST(Locate, InsideBoundaryOutsideWithHole) {
  const QRegion r{square(0, 0, 6), reversed(square(2, 2, 2))};
  EXPECT_EQ(locate(r, q(1, 1)), Where::Inside);
  EXPECT_EQ(locate(r, q(3, 3)), Where::Outside);
  EXPECT_EQ(locate(r, q(2, 3)), Where::Boundary);
  EXPECT_EQ(locate(r, q(6, 6)), Where::Boundary);
  EXPECT_EQ(locate(r, q(7, 1)), Where::Outside);
  EXPECT_EQ(locate(r, qs("1/2", "11/2")), Where::Inside);
}

TEST(PointOracle, SquarePlusSquare) {
  const QRegion p{square(0, 0, 1)};
  EXPECT_TRUE(in_minkowski_sum(p, p, q(1, 1)));
  EXPECT_TRUE(in_minkowski_sum(p, p, q(2, 2)));  // closed: a corner touch
  EXPECT_TRUE(in_minkowski_sum(p, p, q(0, 0)));
  EXPECT_FALSE(in_minkowski_sum(p, p, qs("5/2", "1")));
  EXPECT_FALSE(in_minkowski_sum(p, p, qs("2", "-1/1000")));
}

TEST(PointOracle, FrameWithHoleKeepsPartOfTheHole) {
  // Frame [0,6]^2 minus [1,5]^2, plus the unit square: the hole shrinks to [2,5]^2 (open).
  const QRegion frame{square(0, 0, 6), reversed(square(1, 1, 4))};
  const QRegion unit{square(0, 0, 1)};
  EXPECT_FALSE(in_minkowski_sum(frame, unit, q(3, 3)));
  EXPECT_TRUE(in_minkowski_sum(frame, unit, q(2, 3)));       // on the shrunk hole's boundary
  EXPECT_TRUE(in_minkowski_sum(frame, unit, qs("3/2", "3")));
  EXPECT_FALSE(in_minkowski_sum(frame, unit, qs("49/10", "3")));
  // A hole that contains the whole other polygon: no shared boundary, containment decides.
  const QRegion tiny{square(0, 0, 1)};
  const QRegion big{square(-10, -10, 20)};
  EXPECT_TRUE(regions_intersect(big, tiny));
  EXPECT_TRUE(regions_intersect(tiny, big));
  const QRegion ring{square(-10, -10, 20), reversed(square(-5, -5, 10))};
  EXPECT_FALSE(regions_intersect(ring, tiny));
}

TEST(Adjudicate, BlamesTheRegionThatLostAHole) {
  const QRegion frame{square(0, 0, 6), reversed(square(1, 1, 4))};
  const QRegion unit{square(0, 0, 1)};
  const QRegion right{square(0, 0, 7), reversed(square(2, 2, 3))};
  const QRegion wrong{square(0, 0, 7)};
  const RegionDiff d = compare_regions(right, wrong);
  ASSERT_FALSE(d.equal());
  ASSERT_FALSE(d.only_a.empty());
  const Adjudication v = adjudicate(frame, unit, right, wrong, d.only_a.front(), "msum", "cgal");
  EXPECT_TRUE(v.a_right) << v.report;
  EXPECT_FALSE(v.b_right) << v.report;
}

}  // namespace
}  // namespace msum::oracle
