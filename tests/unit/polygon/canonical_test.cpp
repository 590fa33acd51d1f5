// SPDX-License-Identifier: Apache-2.0
// Canonical form: collinear vertices removed, orientation, smallest start vertex, sorted rings.
#include <gtest/gtest.h>

#include "msum/polygon.hpp"

namespace msum {
namespace {

RatRing ring(std::vector<Point> pts) { return to_rat_ring(pts); }

TEST(CanonicalRing, RotatesToSmallestVertexAndOrients) {
  RatRing r = ring({{2, 2}, {0, 2}, {0, 0}, {2, 0}});
  canonicalize(r, true);
  EXPECT_EQ(r, ring({{0, 0}, {2, 0}, {2, 2}, {0, 2}}));
  canonicalize(r, false);
  EXPECT_EQ(r, ring({{0, 0}, {0, 2}, {2, 2}, {2, 0}}));
}

TEST(CanonicalRing, RemovesCollinearVerticesIncludingAtTheSeam) {
  // (1, 0) and (2, 0) are collinear; so are the first and last vertices (0, 1) and (0, 2).
  RatRing r = ring({{0, 2}, {0, 3}, {3, 3}, {3, 0}, {2, 0}, {1, 0}, {0, 0}, {0, 1}});
  canonicalize(r, true);
  EXPECT_EQ(r, ring({{0, 0}, {3, 0}, {3, 3}, {0, 3}}));
}

TEST(CanonicalRing, RemovesRepeatedAndChainedCollinearVertices) {
  RatRing r = ring({{0, 0}, {0, 0}, {1, 0}, {2, 0}, {3, 0}, {3, 1}, {3, 2}, {3, 3}, {2, 3}, {0, 3}, {0, 0}});
  canonicalize(r, true);
  EXPECT_EQ(r, ring({{0, 0}, {3, 0}, {3, 3}, {0, 3}}));
}

TEST(CanonicalRing, RationalVerticesCompareExactly) {
  RatRing r{RatPoint(mpq_class(1, 3), mpq_class(0)), RatPoint(mpq_class(1), mpq_class(0)),
            RatPoint(mpq_class(1, 3), mpq_class(2, 3)), RatPoint(mpq_class(1, 3), mpq_class(1, 3))};
  canonicalize(r, true);
  RatRing expected{RatPoint(mpq_class(1, 3), mpq_class(0)), RatPoint(mpq_class(1), mpq_class(0)),
                   RatPoint(mpq_class(1, 3), mpq_class(2, 3))};
  EXPECT_EQ(r, expected);
}

TEST(CanonicalRing, TwoPolygonsFromDifferentStartsPrintTheSame) {
  RatRing a = ring({{5, 1}, {6, 4}, {2, 6}, {0, 3}, {1, 0}});
  RatRing b = ring({{0, 3}, {2, 6}, {6, 4}, {5, 1}, {1, 0}});  // reversed, other start
  canonicalize(a, true);
  canonicalize(b, true);
  EXPECT_EQ(a, b);
  EXPECT_EQ(a.front(), RatPoint(Point{0, 3}));
}

TEST(CanonicalSet, SortsHolesAndPolygons) {
  RatPolygonWithHoles far{ring({{20, 0}, {21, 0}, {21, 1}}), {}};
  RatPolygonWithHoles near{ring({{10, 0}, {10, 10}, {0, 10}, {0, 0}}),  // clockwise outer
                           {ring({{6, 6}, {6, 8}, {8, 8}, {8, 6}}), ring({{2, 2}, {4, 2}, {4, 4}, {2, 4}})}};
  std::vector<RatPolygonWithHoles> set{far, near};
  canonicalize(set);
  ASSERT_EQ(set.size(), 2u);
  EXPECT_EQ(set[0].outer, ring({{0, 0}, {10, 0}, {10, 10}, {0, 10}}));
  ASSERT_EQ(set[0].holes.size(), 2u);
  EXPECT_EQ(set[0].holes[0], ring({{2, 2}, {2, 4}, {4, 4}, {4, 2}}));
  EXPECT_EQ(set[0].holes[1], ring({{6, 6}, {6, 8}, {8, 8}, {8, 6}}));
  EXPECT_EQ(set[1].outer, ring({{20, 0}, {21, 0}, {21, 1}}));
  EXPECT_EQ(area(set), mpq_class(100 - 4 - 4) + mpq_class(1, 2));
}

TEST(CanonicalSet, LaterVertexDecidesWhenStartsAgree) {
  // Same start vertex and the same second vertex: the comparison goes on to the third.
  RatPolygonWithHoles a{ring({{0, 0}, {4, 0}, {4, 4}, {0, 4}}), {}};
  RatPolygonWithHoles b{ring({{0, 0}, {4, 0}, {0, 4}}), {}};
  std::vector<RatPolygonWithHoles> set{b, a};
  canonicalize(set);
  EXPECT_EQ(set[0], b);  // (0, 4) < (4, 4)
  EXPECT_EQ(set[1], a);
}

}  // namespace
}  // namespace msum
