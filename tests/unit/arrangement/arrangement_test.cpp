// SPDX-License-Identifier: Apache-2.0
// Arrangement: splitting, merging of overlaps, coverage counts and boundary cycles on degenerate cases.
#include <gtest/gtest.h>

#include <algorithm>

#include "msum/arrangement.hpp"

namespace msum {
namespace {

using Rect = std::vector<Point>;
constexpr PlanarMapOptions kDropCancelled{1, true};

void add_ring(std::vector<WeightedSegment>& s, const std::vector<Point>& ring, int weight = 1) {
  for (std::size_t i = 0; i < ring.size(); ++i) s.push_back({ring[i], ring[(i + 1) % ring.size()], weight});
}

std::vector<Point> rect(Coord x0, Coord y0, Coord x1, Coord y1) { return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}; }

// Boundary cycles as sorted lists of their vertex coordinates, for order-free comparison.
std::vector<std::vector<std::string>> cycles_of(const Arrangement& a) {
  std::vector<std::vector<std::string>> out;
  for (const auto& c : a.boundary_cycles()) {
    std::vector<std::string> r;
    for (auto v : c) r.push_back(a.vertices()[v].to_string());
    std::sort(r.begin(), r.end());
    out.push_back(r);
  }
  std::sort(out.begin(), out.end());
  return out;
}

TEST(Arrangement, TwoOverlappingSquaresGiveOneOctagonalBoundary) {
  std::vector<WeightedSegment> s;
  add_ring(s, rect(0, 0, 2, 2));
  add_ring(s, rect(1, 1, 3, 3));
  Arrangement a(s, kDropCancelled);
  auto cycles = a.boundary_cycles();
  ASSERT_EQ(cycles.size(), 1u);
  EXPECT_EQ(cycles[0].size(), 8u);  // 6 corners plus the two crossings (1/2 of each is a corner)
  EXPECT_EQ(a.crossings(), 2u);
  // Faces: the two lens parts and the overlap, plus coverage 2 in the overlap.
  std::int32_t max_cover = 0;
  for (const auto& h : a.halfedges()) max_cover = std::max(max_cover, h.coverage);
  EXPECT_EQ(max_cover, 2);
}

TEST(Arrangement, SharedEdgeWithOppositeWeightsCancels) {
  std::vector<WeightedSegment> s;
  add_ring(s, rect(0, 0, 1, 1));
  add_ring(s, rect(1, 0, 2, 1));
  Arrangement a(s, kDropCancelled);
  EXPECT_EQ(a.edge_count(), 6u);  // the shared edge 1,0-1,1 cancels
  auto cycles = a.boundary_cycles();
  ASSERT_EQ(cycles.size(), 1u);
  EXPECT_EQ(cycles[0].size(), 6u);
}

TEST(Arrangement, CollinearOverlapPartialIsSplitAndSummed) {
  std::vector<WeightedSegment> s;
  add_ring(s, rect(0, 0, 4, 2));
  add_ring(s, rect(1, 0, 3, 1));  // shares part of the bottom edge, same direction
  Arrangement a(s, kDropCancelled);
  std::int32_t max_weight = 0;
  for (const auto& h : a.halfedges()) max_weight = std::max(max_weight, h.weight);
  EXPECT_EQ(max_weight, 2);  // the common part of the bottom edge
  ASSERT_EQ(a.boundary_cycles().size(), 1u);
}

TEST(Arrangement, SquaresTouchingAtACornerGiveTwoCycles) {
  std::vector<WeightedSegment> s;
  add_ring(s, rect(0, 0, 1, 1));
  add_ring(s, rect(1, 1, 2, 2));
  Arrangement a(s, kDropCancelled);
  auto c = cycles_of(a);
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c[0].size(), 4u);
  EXPECT_EQ(c[1].size(), 4u);
}

TEST(Arrangement, FrameOfFourRectanglesHasOuterAndHole) {
  std::vector<WeightedSegment> s;
  add_ring(s, rect(0, 0, 3, 1));
  add_ring(s, rect(0, 2, 3, 3));
  add_ring(s, rect(0, 0, 1, 3));
  add_ring(s, rect(2, 0, 3, 3));
  Arrangement a(s, kDropCancelled);
  auto cycles = a.boundary_cycles();
  ASSERT_EQ(cycles.size(), 2u);
}

TEST(Arrangement, NestedComponentInsideCoveredFaceAddsNoBoundary) {
  std::vector<WeightedSegment> s;
  add_ring(s, rect(0, 0, 10, 10));
  add_ring(s, rect(3, 3, 5, 5));  // strictly inside, touching nothing
  Arrangement a(s, kDropCancelled);
  EXPECT_EQ(a.component_count(), 2u);
  auto cycles = a.boundary_cycles();
  ASSERT_EQ(cycles.size(), 1u);
  for (const auto& h : a.halfedges()) EXPECT_GE(h.coverage, 0);
}

TEST(Arrangement, IslandInsideAHoleIsItsOwnOuterRing) {
  std::vector<WeightedSegment> s;
  add_ring(s, rect(0, 0, 9, 1));
  add_ring(s, rect(0, 8, 9, 9));
  add_ring(s, rect(0, 0, 1, 9));
  add_ring(s, rect(8, 0, 9, 9));
  add_ring(s, rect(4, 4, 5, 5));  // island in the hole
  Arrangement a(s, kDropCancelled);
  EXPECT_EQ(a.component_count(), 2u);
  EXPECT_EQ(a.boundary_cycles().size(), 3u);
}

TEST(Arrangement, HoleTouchingOuterBoundaryAtAVertexIsSplitThere) {
  // Two triangles overlapping a rectangle, so the uncovered pocket touches the outside at (2,0).
  std::vector<WeightedSegment> s;
  add_ring(s, {{0, 0}, {2, 0}, {1, 2}});
  add_ring(s, {{2, 0}, {4, 0}, {3, 2}});
  add_ring(s, rect(0, 1, 4, 3));
  Arrangement a(s, kDropCancelled);
  // Covered region: the outer ring and a hole (2,0 5/2,1 3/2,1) that touches it at (2,0).
  auto c = cycles_of(a);
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c[1], (std::vector<std::string>{"2 0", "3/2 1", "5/2 1"}));
  EXPECT_EQ(c[0].size(), 9u);  // with the collinear vertices the arrangement keeps
}

TEST(Arrangement, PiecesTouchingOnlyAtPointsStayApartAroundAPocket) {
  // Each triangle touches the rectangle at one point: three outer rings, no hole.
  std::vector<WeightedSegment> s;
  add_ring(s, {{0, 0}, {2, 0}, {1, 2}});
  add_ring(s, {{2, 0}, {4, 0}, {3, 2}});
  add_ring(s, rect(0, 2, 4, 3));
  Arrangement a(s, kDropCancelled);
  auto c = cycles_of(a);
  ASSERT_EQ(c.size(), 3u);
}

TEST(Arrangement, ThreeSegmentsThroughOnePointMakeOneVertex) {
  std::vector<WeightedSegment> s;
  // Three triangles with a common apex region: their edges cross at (0,0).
  add_ring(s, {{-2, -2}, {2, 2}, {-2, 2}});
  add_ring(s, {{2, -2}, {-2, 2}, {-3, -1}});
  add_ring(s, {{0, -3}, {1, 3}, {-1, 3}});
  Arrangement a(s, kDropCancelled);
  std::size_t at_origin = 0;
  for (const auto& v : a.vertices()) at_origin += v == RatPoint(Point{0, 0});
  EXPECT_EQ(at_origin, 1u);
  EXPECT_EQ(a.boundary_cycles().size(), 1u);
}

// Regression (fork_part1 + fork_part2): merging equal vertices compared against a moved-from
// point, so three constructions of one rational point became two or three vertices.
TEST(Arrangement, ThreeCrossingsAtOneRationalPointMergeIntoOneVertex) {
  std::vector<WeightedSegment> s;
  add_ring(s, {{0, 0}, {1, 1}, {0, 1}});
  add_ring(s, {{1, 0}, {0, 1}, {0, 0}});
  add_ring(s, {{0, -1}, {1, 2}, {0, 2}});
  Arrangement a(s, kDropCancelled);
  std::size_t at_half = 0;
  for (const auto& v : a.vertices()) at_half += v == RatPoint(mpq_class(1, 2), mpq_class(1, 2));
  EXPECT_EQ(at_half, 1u);
  for (std::size_t i = 1; i < a.vertices().size(); ++i) {
    EXPECT_EQ(compare_xy(a.vertices()[i - 1], a.vertices()[i]), Sign::Negative) << "vertices sorted and distinct";
  }
}

TEST(Arrangement, RationalCrossingIsExact) {
  std::vector<WeightedSegment> s;
  add_ring(s, {{0, 0}, {3, 0}, {0, 1}});
  add_ring(s, {{1, 0}, {2, 0}, {2, 2}});
  Arrangement a(s, kDropCancelled);
  bool found = false;
  for (const auto& v : a.vertices()) found |= v == RatPoint(mpq_class(9, 7), mpq_class(4, 7));
  EXPECT_TRUE(found) << "the crossing of (3,0)-(0,1) with (2,2)-(1,0) is (9/7, 4/7)";
  found = false;
  for (const auto& v : a.vertices()) found |= v == RatPoint(mpq_class(2), mpq_class(1, 3));
  EXPECT_TRUE(found) << "the crossing of (3,0)-(0,1) with (2,0)-(2,2) is (2, 1/3)";
}

TEST(Arrangement, EmptyInputHasNoCycles) {
  Arrangement a(std::vector<WeightedSegment>{});
  EXPECT_TRUE(a.boundary_cycles().empty());
  EXPECT_EQ(a.edge_count(), 0u);
}

}  // namespace
}  // namespace msum

namespace msum {
namespace {

// The ring constructor shares one pool index between consecutive edges and decides their meeting
// without geometry; it must build the same arrangement as the segment constructor. Includes
// rings with collinear vertices and a ring that folds back on itself (a spike: edges overlapping
// at a shared index, the case the shared-index path must cut).
TEST(Arrangement, RingAndSegmentInputsAgree) {
  std::vector<std::vector<RatPoint>> rings = {
      {Point{0, 0}, Point{2, 0}, Point{4, 0}, Point{4, 3}, Point{0, 3}},  // collinear (2,0)
      {Point{1, -1}, Point{3, -1}, Point{3, 5}, Point{1, 5}},
      {Point{5, 1}, Point{6, 1}, Point{6, 2}, Point{8, 2}, Point{6, 2}, Point{6, 4}, Point{5, 4}},  // spike to (8,2)
      {RatPoint(mpq_class(1, 2), mpq_class(1, 3)), Point{7, 0}, RatPoint(mpq_class(13, 2), mpq_class(7, 3))},
  };
  std::vector<const std::vector<RatPoint>*> ptrs;
  std::vector<WeightedSegment> segs;
  for (const auto& r : rings) {
    ptrs.push_back(&r);
    for (std::size_t i = 0; i < r.size(); ++i) segs.push_back({r[i], r[(i + 1) % r.size()], 1});
  }
  Arrangement from_rings(ptrs), from_segments(segs, kDropCancelled);
  ASSERT_EQ(from_rings.vertices().size(), from_segments.vertices().size());
  for (std::size_t i = 0; i < from_rings.vertices().size(); ++i) {
    EXPECT_EQ(from_rings.vertices()[i], from_segments.vertices()[i]);
  }
  EXPECT_EQ(from_rings.edge_count(), from_segments.edge_count());
  EXPECT_EQ(cycles_of(from_rings), cycles_of(from_segments));
  // The spike's two overlapping halves cancel: no edge from (6,2) to (8,2) remains.
  for (std::size_t h = 0; h < from_rings.halfedges().size(); ++h) {
    const RatPoint& a = from_rings.vertices()[from_rings.halfedges()[h].origin];
    const RatPoint& b = from_rings.vertices()[from_rings.target(static_cast<std::uint32_t>(h))];
    EXPECT_FALSE(a == RatPoint(Point{8, 2}) || b == RatPoint(Point{8, 2}));
  }
}

}  // namespace
}  // namespace msum
