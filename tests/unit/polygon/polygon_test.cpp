// SPDX-License-Identifier: Apache-2.0
// Polygon and PolygonWithHoles: construction, validation errors per defect class, areas, orientation.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "msum/polygon.hpp"
#include "polygon/ring_geometry_internal.hpp"

namespace msum {
namespace {

Ring square(Coord x0, Coord y0, Coord size) { return {{x0, y0}, {x0 + size, y0}, {x0 + size, y0 + size}, {x0, y0 + size}}; }

Ring reversed_ring(Ring r) { return Ring(r.rbegin(), r.rend()); }

Error ring_error(Ring ring) {
  Result<Polygon> p = Polygon::from_ring(std::move(ring));
  EXPECT_FALSE(p.ok());
  return p.ok() ? Error{} : p.error();
}

Error rings_error(std::vector<Ring> rings) {
  Result<PolygonWithHoles> p = PolygonWithHoles::from_rings(std::move(rings));
  EXPECT_FALSE(p.ok());
  return p.ok() ? Error{} : p.error();
}

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

TEST(PolygonFromRing, SquareKeepsCounterClockwiseOrder) {
  Result<Polygon> p = Polygon::from_ring(square(0, 0, 3));
  ASSERT_TRUE(p.ok()) << p.error().describe();
  EXPECT_EQ(p.value().vertices(), square(0, 0, 3));
  EXPECT_EQ(p.value().area(), mpq_class(9));
  EXPECT_TRUE(p.value().is_counter_clockwise());
  EXPECT_TRUE(p.value().is_convex());
}

TEST(PolygonFromRing, ClockwiseIsReorientedKeepingVertexZero) {
  Result<Polygon> p = Polygon::from_ring(reversed_ring(square(0, 0, 3)));  // (0,3) (3,3) (3,0) (0,0)
  ASSERT_TRUE(p.ok());
  EXPECT_TRUE(p.value().is_counter_clockwise());
  Ring expected{{0, 3}, {0, 0}, {3, 0}, {3, 3}};
  EXPECT_EQ(p.value().vertices(), expected);
  EXPECT_EQ(twice_signed_area(p.value().vertices()), mpq_class(18));
}

TEST(PolygonFromRing, CollinearVerticesAreAccepted) {
  Ring ring{{0, 0}, {2, 0}, {4, 0}, {4, 4}, {2, 4}, {0, 4}, {0, 2}};
  Result<Polygon> p = Polygon::from_ring(ring);
  ASSERT_TRUE(p.ok()) << p.error().describe();
  EXPECT_EQ(p.value().size(), 7u);
  EXPECT_EQ(p.value().area(), mpq_class(16));
  EXPECT_TRUE(p.value().is_convex());
}

TEST(PolygonFromRing, NonConvexLShape) {
  Ring ring{{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
  Result<Polygon> p = Polygon::from_ring(ring);
  ASSERT_TRUE(p.ok());
  EXPECT_FALSE(p.value().is_convex());
  EXPECT_EQ(p.value().area(), mpq_class(3));
}

TEST(PolygonFromRing, ReversedIsClockwiseFromVertexZero) {
  Polygon p = Polygon::from_ring(square(0, 0, 2)).value();
  Polygon r = p.reversed();
  EXPECT_FALSE(r.is_counter_clockwise());
  Ring expected{{0, 0}, {0, 2}, {2, 2}, {2, 0}};
  EXPECT_EQ(r.vertices(), expected);
  EXPECT_EQ(r.area(), mpq_class(4));
}

TEST(PolygonFromRing, EmptyRing) {
  Error e = ring_error({});
  EXPECT_EQ(e.code, ErrorCode::EmptyRing);
  EXPECT_TRUE(has(e.message, "no vertices")) << e.message;
}

TEST(PolygonFromRing, TooFewVertices) {
  Error e = ring_error({{0, 0}, {1, 1}});
  EXPECT_EQ(e.code, ErrorCode::TooFewVertices);
  EXPECT_TRUE(has(e.message, "2 distinct")) << e.message;
  Error f = ring_error({{0, 0}, {1, 1}, {0, 0}, {1, 1}});
  EXPECT_EQ(f.code, ErrorCode::TooFewVertices);
}

TEST(PolygonFromRing, ZeroLengthEdgeNamesBothVertices) {
  Error e = ring_error({{0, 0}, {4, 0}, {4, 0}, {4, 4}, {0, 4}});
  EXPECT_EQ(e.code, ErrorCode::ZeroLengthEdge);
  EXPECT_EQ(e.vertex, 2);
  EXPECT_TRUE(has(e.message, "vertices 1 and 2")) << e.message;
  EXPECT_TRUE(has(e.message, "(4, 0)")) << e.message;
  // The closing edge.
  Error f = ring_error({{0, 0}, {4, 0}, {4, 4}, {0, 4}, {0, 0}});
  EXPECT_EQ(f.code, ErrorCode::ZeroLengthEdge);
  EXPECT_TRUE(has(f.message, "vertices 0 and 4")) << f.message;
}

TEST(PolygonFromRing, RepeatedVertexNamesBothIndices) {
  Error e = ring_error({{0, 0}, {4, 0}, {2, 2}, {4, 4}, {0, 4}, {2, 2}});
  EXPECT_EQ(e.code, ErrorCode::RepeatedVertex);
  EXPECT_EQ(e.vertex, 5);
  EXPECT_TRUE(has(e.message, "vertex 5 repeats vertex 2")) << e.message;
  EXPECT_FALSE(has(e.message, "spike")) << e.message;
}

TEST(PolygonFromRing, SpikeIsARepeatedVertexTwoApart) {
  Error e = ring_error({{0, 0}, {4, 0}, {4, 4}, {6, 6}, {4, 4}, {0, 4}});
  EXPECT_EQ(e.code, ErrorCode::RepeatedVertex);
  EXPECT_EQ(e.vertex, 4);
  EXPECT_TRUE(has(e.message, "vertex 4 repeats vertex 2 (4, 4): vertex 3 (6, 6) is the tip of a zero-width spike"))
      << e.message;
  // Across the seam: vertices 4 and 0 are equal and the last vertex is the tip.
  Error g = ring_error({{4, 4}, {0, 4}, {0, 0}, {4, 0}, {4, 4}, {6, 6}});
  EXPECT_EQ(g.code, ErrorCode::RepeatedVertex);
  EXPECT_TRUE(has(g.message, "vertex 5 (6, 6) is the tip")) << g.message;
}

TEST(PolygonFromRing, ZeroAreaAllCollinear) {
  Error e = ring_error({{0, 0}, {1, 1}, {2, 2}});
  EXPECT_EQ(e.code, ErrorCode::ZeroArea);
  Error f = ring_error({{0, 0}, {3, 0}, {1, 0}, {2, 0}});
  EXPECT_EQ(f.code, ErrorCode::ZeroArea);
}

TEST(PolygonFromRing, SelfIntersectionBowtieNamesBothEdges) {
  Error e = ring_error({{0, 0}, {2, 2}, {2, 0}, {0, 2}});
  EXPECT_EQ(e.code, ErrorCode::SelfIntersection);
  EXPECT_TRUE(has(e.message, "edge 0-1 crosses edge 2-3")) << e.message;
  EXPECT_EQ(e.vertex, 0);
}

TEST(PolygonFromRing, SelfIntersectionAcrossTheClosingEdge) {
  // Edge 4-0 crosses edge 1-2.
  Error e = ring_error({{0, 0}, {10, 0}, {10, 10}, {5, 12}, {12, 5}});
  EXPECT_EQ(e.code, ErrorCode::SelfIntersection);
  EXPECT_TRUE(has(e.message, "crosses")) << e.message;
  EXPECT_TRUE(has(e.message, "edge 4-0") || has(e.message, "edge 2-3")) << e.message;
}

TEST(PolygonFromRing, TJunctionOfAVertexOnAnotherEdgeIsRejected) {
  // Vertex 3 (2, 0) lies on edge 0-1.
  Error e = ring_error({{0, 0}, {4, 0}, {4, 4}, {2, 0}, {0, 4}});
  EXPECT_EQ(e.code, ErrorCode::SelfIntersection);
  EXPECT_EQ(e.vertex, 3);
  EXPECT_TRUE(has(e.message, "vertex 3 (2, 0) lies on edge 0-1")) << e.message;
}

TEST(PolygonFromRing, AdjacentEdgesFoldingBackAreRejected) {
  // Edge 1-2 goes right, edge 2-3 comes back along it: a spike at vertex 2.
  Error e = ring_error({{0, 0}, {4, 0}, {6, 0}, {5, 0}, {5, 3}});
  EXPECT_EQ(e.code, ErrorCode::SelfIntersection);
  EXPECT_TRUE(has(e.message, "edge")) << e.message;
  // A spike whose tip sticks out of a square: edges 1-2 and 2-3 overlap.
  Error f = ring_error({{0, 0}, {4, 0}, {8, 0}, {6, 0}, {4, 4}, {0, 4}});
  EXPECT_EQ(f.code, ErrorCode::SelfIntersection);
}

TEST(PolygonFromRing, NonAdjacentCollinearOverlap) {
  // Edges 0-1 and 4-5 lie on y = 0 and share [2, 3].
  Error e = ring_error({{0, 0}, {3, 0}, {3, -2}, {5, -2}, {5, 0}, {2, 0}, {2, 3}, {0, 3}});
  EXPECT_EQ(e.code, ErrorCode::SelfIntersection);
  EXPECT_TRUE(has(e.message, "overlaps") || has(e.message, "lies on")) << e.message;
}

TEST(PolygonFromRing, OutOfRange) {
  Error e = ring_error({{0, 0}, {kMaxAbsCoord + 1, 0}, {0, 1}});
  EXPECT_EQ(e.code, ErrorCode::OutOfRange);
  EXPECT_EQ(e.vertex, 1);
  Result<Polygon> edge = Polygon::from_ring({{-kMaxAbsCoord, -kMaxAbsCoord}, {kMaxAbsCoord, -kMaxAbsCoord},
                                             {kMaxAbsCoord, kMaxAbsCoord}});
  ASSERT_TRUE(edge.ok());
  EXPECT_EQ(edge.value().area(), mpq_class(mpz_class(2) * kMaxAbsCoord * kMaxAbsCoord));
}

TEST(PolygonFromRing, LargeStarValidates) {
  // 20000 vertices: the sweep makes this quick (timings belong in bench/, not here).
  const int n = 20000;
  Ring ring;
  for (int i = 0; i < n; ++i) {
    double a = 2 * M_PI * i / n;
    double r = i % 2 ? 1e6 : 5e5;
    ring.push_back({static_cast<Coord>(std::llround(r * std::cos(a))), static_cast<Coord>(std::llround(r * std::sin(a)))});
  }
  Result<Polygon> p = Polygon::from_ring(ring);
  ASSERT_TRUE(p.ok()) << p.error().describe();
  EXPECT_TRUE(p.value().is_counter_clockwise());
}

TEST(PolygonEdgeSweep, VisitsExactlyTheBoxOverlappingPairs) {
  // Seeded pseudo-random edges; compare with all pairs.
  std::uint64_t seed = 12345;
  auto next = [&seed](Coord m) {
    seed = seed * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<Coord>((seed >> 33) % static_cast<std::uint64_t>(m));
  };
  std::vector<detail::SweepEdge> edges;
  for (std::size_t i = 0; i < 300; ++i) {
    Point a{next(1000), next(1000)};
    Point b{a.x + next(80) - 40, a.y + next(80) - 40};
    edges.push_back(detail::make_sweep_edge(static_cast<int>(i % 3), i, a, b));
  }
  std::set<std::pair<std::size_t, std::size_t>> seen;
  detail::sweep_edge_pairs(edges, [&](const detail::SweepEdge& e, const detail::SweepEdge& f) {
    EXPECT_TRUE(seen.insert({std::min(e.index, f.index), std::max(e.index, f.index)}).second) << "seed 12345";
    return true;
  });
  std::size_t expected = 0;
  for (std::size_t i = 0; i < edges.size(); ++i) {
    for (std::size_t j = i + 1; j < edges.size(); ++j) {
      const auto &e = edges[i], &f = edges[j];
      bool overlap = e.xmin <= f.xmax && f.xmin <= e.xmax && e.ymin <= f.ymax && f.ymin <= e.ymax;
      if (overlap) {
        ++expected;
        EXPECT_TRUE(seen.count({i, j})) << i << " " << j << " seed 12345";
      }
    }
  }
  EXPECT_EQ(seen.size(), expected);
}

TEST(PolygonWithHoles, SquareWithHoleStoresHoleClockwise) {
  Result<PolygonWithHoles> p = PolygonWithHoles::from_rings({square(0, 0, 10), square(2, 2, 3)});
  ASSERT_TRUE(p.ok()) << p.error().describe();
  EXPECT_TRUE(p.value().outer().is_counter_clockwise());
  ASSERT_EQ(p.value().holes().size(), 1u);
  EXPECT_FALSE(p.value().holes()[0].is_counter_clockwise());
  EXPECT_EQ(p.value().area(), mpq_class(91));
  EXPECT_EQ(p.value().vertex_count(), 8u);
  RatPolygonWithHoles r = to_rat(p.value());
  EXPECT_EQ(area({r}), mpq_class(91));
}

TEST(PolygonWithHoles, OrientationOfEveryRingIsNormalised) {
  Result<PolygonWithHoles> p =
      PolygonWithHoles::from_rings({reversed_ring(square(0, 0, 10)), reversed_ring(square(2, 2, 3))});
  ASSERT_TRUE(p.ok());
  EXPECT_TRUE(p.value().outer().is_counter_clockwise());
  EXPECT_FALSE(p.value().holes()[0].is_counter_clockwise());
}

TEST(PolygonWithHoles, ErrorInAHoleCarriesItsRingIndex) {
  Error e = rings_error({square(0, 0, 10), square(1, 1, 2), {{5, 5}, {7, 7}, {7, 5}, {5, 7}}});
  EXPECT_EQ(e.code, ErrorCode::SelfIntersection);
  EXPECT_EQ(e.ring, 2);
}

TEST(PolygonWithHoles, NoRings) { EXPECT_EQ(rings_error({}).code, ErrorCode::EmptyRing); }

TEST(PolygonWithHoles, HoleOutside) {
  Error e = rings_error({square(0, 0, 10), square(20, 20, 2)});
  EXPECT_EQ(e.code, ErrorCode::HoleOutside);
  EXPECT_EQ(e.ring, 1);
  EXPECT_TRUE(has(e.message, "not inside the outer ring")) << e.message;
}

TEST(PolygonWithHoles, HoleContainingTheOuterRingIsOutside) {
  Error e = rings_error({square(2, 2, 3), square(0, 0, 10)});
  EXPECT_EQ(e.code, ErrorCode::HoleOutside);
}

TEST(PolygonWithHoles, HoleCrossingOuterNamesBothEdges) {
  Error e = rings_error({square(0, 0, 10), {{5, 4}, {5, 6}, {15, 6}, {15, 4}}});
  EXPECT_EQ(e.code, ErrorCode::HoleCrossing);
  EXPECT_EQ(e.ring, 1);
  EXPECT_TRUE(has(e.message, "of ring 1 crosses edge 1-2 of ring 0")) << e.message;
}

TEST(PolygonWithHoles, HoleSharingAnEdgeSegmentWithOuter) {
  Error e = rings_error({square(0, 0, 10), square(2, 0, 2)});
  EXPECT_EQ(e.code, ErrorCode::HoleCrossing);
  EXPECT_TRUE(has(e.message, "overlaps edge 0-1 of ring 0")) << e.message;
}

TEST(PolygonWithHoles, HolesCrossingEachOther) {
  Error e = rings_error({square(0, 0, 20), square(2, 2, 5), square(4, 4, 5)});
  EXPECT_EQ(e.code, ErrorCode::HoleCrossing);
  EXPECT_EQ(e.ring, 2);
  EXPECT_TRUE(has(e.message, "of ring 2 crosses edge")) << e.message;
  EXPECT_TRUE(has(e.message, "of ring 1")) << e.message;
}

TEST(PolygonWithHoles, HoleInsideHole) {
  Error e = rings_error({square(0, 0, 20), square(2, 2, 16), square(5, 5, 1)});
  EXPECT_EQ(e.code, ErrorCode::HoleOutside);
  EXPECT_EQ(e.ring, 2);
  EXPECT_TRUE(has(e.message, "hole ring 2 lies inside hole ring 1")) << e.message;
  Error f = rings_error({square(0, 0, 20), square(5, 5, 1), square(2, 2, 16)});
  EXPECT_EQ(f.code, ErrorCode::HoleOutside);
  EXPECT_EQ(f.ring, 1);
}

TEST(PolygonWithHoles, HoleTouchingOuterAtAVertexIsAccepted) {
  // The hole's vertex (5, 0) lies on the outer ring's bottom edge; the hole is inside.
  Result<PolygonWithHoles> p = PolygonWithHoles::from_rings({square(0, 0, 10), {{5, 0}, {7, 2}, {5, 4}, {3, 2}}});
  ASSERT_TRUE(p.ok()) << p.error().describe();
  EXPECT_EQ(p.value().area(), mpq_class(100 - 8));
  // Vertex to vertex: the hole's corner at the outer corner (0, 0).
  Result<PolygonWithHoles> q = PolygonWithHoles::from_rings({square(0, 0, 10), {{0, 0}, {3, 1}, {1, 3}}});
  ASSERT_TRUE(q.ok()) << q.error().describe();
}

TEST(PolygonWithHoles, HoleTouchingOuterFromOutsideIsRejected) {
  // Touches the bottom edge at (5, 0) but lies below it.
  Error e = rings_error({square(0, 0, 10), {{5, 0}, {3, -2}, {5, -4}, {7, -2}}});
  EXPECT_EQ(e.code, ErrorCode::HoleOutside);
  EXPECT_TRUE(has(e.message, "(5, 0)")) << e.message;
}

TEST(PolygonWithHoles, HolePassingThroughOuterAtTouchPointsIsCrossing) {
  // The diamond's vertices (5, 0) and (9, 0) lie on the bottom edge; its lower half is outside.
  Error e = rings_error({square(0, 0, 10), {{5, 0}, {7, -2}, {9, 0}, {7, 2}}});
  EXPECT_EQ(e.code, ErrorCode::HoleCrossing);
  EXPECT_EQ(e.ring, 1);
  EXPECT_TRUE(has(e.message, "crosses ring 0 at (5, 0)") || has(e.message, "crosses ring 0 at (9, 0)")) << e.message;
}

TEST(PolygonWithHoles, TwoHolesSharingAVertexAreAccepted) {
  Result<PolygonWithHoles> p = PolygonWithHoles::from_rings({square(0, 0, 10), square(2, 2, 3), square(5, 5, 3)});
  ASSERT_TRUE(p.ok()) << p.error().describe();
  EXPECT_EQ(p.value().area(), mpq_class(100 - 9 - 9));
  // A hole vertex on another hole's edge.
  Result<PolygonWithHoles> q =
      PolygonWithHoles::from_rings({square(0, 0, 10), square(2, 2, 3), {{5, 3}, {7, 2}, {7, 4}}});
  ASSERT_TRUE(q.ok()) << q.error().describe();
}

TEST(PolygonWithHoles, TouchingHoleInsideAnotherIsRejected) {
  // The small triangle touches the big hole's edge at (2, 3) from inside it.
  Error e = rings_error({square(0, 0, 10), square(2, 2, 5), {{2, 3}, {4, 3}, {3, 4}}});
  EXPECT_EQ(e.code, ErrorCode::HoleOutside);
  EXPECT_TRUE(has(e.message, "lies inside hole ring 1")) << e.message;
}

TEST(PolygonSet, VertexCount) {
  PolygonWithHoles a = PolygonWithHoles::from_rings({square(0, 0, 10), square(2, 2, 3)}).value();
  PolygonWithHoles b = PolygonWithHoles::from_rings({{{20, 0}, {21, 0}, {20, 1}}}).value();
  PolygonSet s({a, b});
  EXPECT_EQ(s.vertex_count(), 11u);
}

TEST(PolygonArea, RationalSignedArea) {
  RatRing tri{RatPoint(mpq_class(0), mpq_class(0)), RatPoint(mpq_class(1, 2), mpq_class(0)),
              RatPoint(mpq_class(0), mpq_class(1, 3))};
  EXPECT_EQ(twice_signed_area(tri), mpq_class(1, 6));
  RatRing cw(tri.rbegin(), tri.rend());
  EXPECT_EQ(twice_signed_area(cw), mpq_class(-1, 6));
  RatPolygonWithHoles p{tri, {}};
  EXPECT_EQ(area({p, p}), mpq_class(1, 6));
}

TEST(PolygonError, DescribeOmitsUnsetParts) {
  Error e;
  e.message = "edge 3-4 crosses edge 7-8";
  EXPECT_EQ(e.describe(), "edge 3-4 crosses edge 7-8");
  e.file = "a.dat";
  EXPECT_EQ(e.describe(), "a.dat: edge 3-4 crosses edge 7-8");
  e.ring = 1;
  e.vertex = 4;
  EXPECT_EQ(e.describe(), "a.dat: ring 1, vertex 4: edge 3-4 crosses edge 7-8");
  e.polygon = 0;
  EXPECT_EQ(e.describe(), "a.dat: polygon 0, ring 1, vertex 4: edge 3-4 crosses edge 7-8");
  e.file.clear();
  EXPECT_EQ(e.describe(), "polygon 0, ring 1, vertex 4: edge 3-4 crosses edge 7-8");
  EXPECT_EQ(to_string(ErrorCode::HoleCrossing), "hole-crossing");
}

TEST(PolygonError, InternalErrorSaysWhere) {
  try {
    MSUM_CHECK(1 + 1 == 3);
    FAIL();
  } catch (const InternalError& e) {
    EXPECT_TRUE(has(e.what(), "1 + 1 == 3")) << e.what();
    EXPECT_TRUE(has(e.what(), "polygon_test.cpp")) << e.what();
  }
}

}  // namespace
}  // namespace msum
