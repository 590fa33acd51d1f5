// SPDX-License-Identifier: Apache-2.0
// Planar map: faces with holes, per-label multiplicities, point location, interior points, overlay.
#include <gtest/gtest.h>

#include <random>

#include "msum/arrangement.hpp"
#include "support/generators.hpp"
#include "support/map_invariants.hpp"

namespace msum {
namespace {

void add_ring(std::vector<WeightedSegment>& s, const std::vector<Point>& ring, std::uint32_t label = 0, int weight = 1) {
  for (std::size_t i = 0; i < ring.size(); ++i) s.push_back({ring[i], ring[(i + 1) % ring.size()], weight, label});
}

std::vector<Point> rect(Coord x0, Coord y0, Coord x1, Coord y1) { return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}; }

TEST(PlanarMap, NestedSquaresHaveAFaceWithAHoleAndAnIsland) {
  std::vector<WeightedSegment> s;
  add_ring(s, rect(0, 0, 10, 10));
  add_ring(s, rect(2, 2, 8, 8));
  add_ring(s, rect(4, 4, 6, 6));
  const PlanarMap m(s);
  EXPECT_EQ(m.component_count(), 3u);
  ASSERT_EQ(m.faces().size(), 4u);
  EXPECT_EQ(m.faces()[0].hole_count, 1u);
  std::size_t with_hole = 0;
  for (std::uint32_t f = 1; f < 4; ++f) with_hole += m.faces()[f].hole_count;
  EXPECT_EQ(with_hole, 2u);  // the frame around the middle square, and the middle around the inner one
  EXPECT_EQ(test::map_invariant_violation(m), "");
  EXPECT_EQ(m.winding(m.locate(RatPoint(Point{5, 5})).index, 0), 3);
  EXPECT_EQ(m.winding(m.locate(RatPoint(Point{3, 5})).index, 0), 2);
  EXPECT_EQ(m.winding(m.locate(RatPoint(Point{1, 5})).index, 0), 1);
  EXPECT_EQ(m.locate(RatPoint(Point{11, 5})).index, 0u);
}

TEST(PlanarMap, OverlappingEdgesKeepEachLabelAndDirection) {
  std::vector<WeightedSegment> s;
  add_ring(s, rect(0, 0, 2, 2), 0);
  add_ring(s, rect(2, 0, 4, 2), 1);  // shares x = 2 with label 0, the other way
  add_ring(s, rect(0, 0, 2, 2), 1);  // label 1 also covers the left square
  const PlanarMap m(s, PlanarMapOptions{2, false});
  EXPECT_EQ(test::map_invariant_violation(m), "");
  const MapLocation mid = m.locate(RatPoint(Point{2, 1}));
  ASSERT_EQ(mid.kind, MapLocation::Kind::Edge);
  // Edge (2,0)-(2,2), forward = upward: a counter-clockwise square runs up its right side and
  // down its left side.
  EXPECT_EQ(m.forward(mid.index, 0), 1u);   // label 0's left square
  EXPECT_EQ(m.backward(mid.index, 0), 0u);
  EXPECT_EQ(m.forward(mid.index, 1), 1u);   // label 1's left square
  EXPECT_EQ(m.backward(mid.index, 1), 1u);  // label 1's right square
  EXPECT_EQ(m.winding(m.locate(RatPoint(Point{1, 1})).index, 1), 1);
  EXPECT_EQ(m.winding(m.locate(RatPoint(Point{3, 1})).index, 1), 1);
  EXPECT_EQ(m.winding(m.locate(RatPoint(Point{3, 1})).index, 0), 0);
}

TEST(PlanarMap, CancelledEdgesAreKeptUnlessAsked) {
  std::vector<WeightedSegment> s;
  add_ring(s, rect(0, 0, 1, 1));
  add_ring(s, rect(1, 0, 2, 1));
  EXPECT_EQ(PlanarMap(s).edge_count(), 7u);
  EXPECT_EQ(PlanarMap(s, PlanarMapOptions{1, true}).edge_count(), 6u);
}

TEST(PlanarMap, LocateFindsVerticesEdgesAndFacesExactly) {
  std::vector<WeightedSegment> s;
  s.push_back({Point{0, 0}, Point{3, 1}, 1, 0});
  s.push_back({Point{0, 1}, Point{3, 0}, 1, 0});
  const PlanarMap m(s);
  EXPECT_EQ(m.locate(RatPoint(mpq_class(3, 2), mpq_class(1, 2))).kind, MapLocation::Kind::Vertex);  // the crossing
  EXPECT_EQ(m.locate(RatPoint(mpq_class(3, 4), mpq_class(1, 4))).kind, MapLocation::Kind::Edge);
  EXPECT_EQ(m.locate(RatPoint(mpq_class(3, 4), mpq_class(1, 3))).kind, MapLocation::Kind::Face);
  EXPECT_EQ(test::map_invariant_violation(m), "");
}

// The winding number of the weighted segments around p (on none of them): the crossings of the
// ray from p to the east, upward +weight and downward -weight, half-open in y. Independent of the map.
int brute_winding(const std::vector<WeightedSegment>& segments, const RatPoint& p) {
  int w = 0;
  for (const WeightedSegment& s : segments) {
    const bool up = compare_y(s.source, p) != Sign::Positive && compare_y(s.target, p) == Sign::Positive;
    const bool down = compare_y(s.target, p) != Sign::Positive && compare_y(s.source, p) == Sign::Positive;
    if (up && orientation(s.source, s.target, p) == Sign::Positive) w += s.weight;
    if (down && orientation(s.source, s.target, p) == Sign::Negative) w -= s.weight;
  }
  return w;
}

TEST(PlanarMap, LocatingManyPointsAgreesWithABruteForceOracle) {
  std::mt19937_64 rng(20261222);
  std::uint64_t seed = 5;
  for (gen::Family family : gen::all_families()) {
    const gen::Case a = gen::make_case(family, 8, seed++, 64);
    const gen::Case b = gen::make_case(family, 8, seed++, 64);
    std::vector<WeightedSegment> s;
    for (const Ring& r : a.rings) add_ring(s, r, 0);
    for (const Ring& r : b.rings) {
      Ring moved = r;
      for (Point& q : moved) q = q + Point{3, 2};
      add_ring(s, moved, 0);
    }
    const PlanarMap m(s);
    ASSERT_TRUE(m.windings_defined());
    // Queries: every vertex, every edge's midpoint, random grid and half-grid points.
    std::vector<RatPoint> queries(m.vertices().begin(), m.vertices().end());
    for (std::uint32_t e = 0; e < m.edge_count(); ++e) {
      const RatPoint &u = m.vertices()[m.halfedges()[2 * e].origin], &v = m.vertices()[m.halfedges()[2 * e + 1].origin];
      queries.push_back(RatPoint((u.x() + v.x()) / 2, (u.y() + v.y()) / 2));
    }
    std::uniform_int_distribution<int> coord(-140, 280);
    for (int k = 0; k < 400; ++k) queries.push_back(RatPoint(mpq_class(coord(rng), 2), mpq_class(coord(rng), 2)));
    const std::vector<MapLocation> at = m.locate(queries);
    ASSERT_EQ(at.size(), queries.size());
    for (std::size_t k = 0; k < queries.size(); ++k) {
      const RatPoint& p = queries[k];
      SCOPED_TRACE(a.describe() + " query " + p.to_string());
      // Exactly one kind holds, found by brute force over the whole map.
      std::uint32_t vertex = PlanarMap::kNone, edge = PlanarMap::kNone;
      for (std::uint32_t v = 0; v < m.vertices().size(); ++v) {
        if (m.vertices()[v] == p) vertex = v;
      }
      for (std::uint32_t e = 0; e < m.edge_count() && vertex == PlanarMap::kNone; ++e) {
        if (in_segment_interior(p, m.vertices()[m.halfedges()[2 * e].origin], m.vertices()[m.halfedges()[2 * e + 1].origin])) edge = e;
      }
      if (vertex != PlanarMap::kNone) {
        EXPECT_EQ(at[k].kind, MapLocation::Kind::Vertex);
        EXPECT_EQ(at[k].index, vertex);
      } else if (edge != PlanarMap::kNone) {
        EXPECT_EQ(at[k].kind, MapLocation::Kind::Edge);
        EXPECT_EQ(at[k].index, edge);
      } else {
        ASSERT_EQ(at[k].kind, MapLocation::Kind::Face);
        EXPECT_EQ(m.winding(at[k].index, 0), brute_winding(s, p));
        EXPECT_EQ(at[k].kind, m.locate(p).kind);  // one query at a time agrees
        EXPECT_EQ(at[k].index, m.locate(p).index);
      }
    }
  }
}

TEST(PlanarMap, RayThroughAVertexIsPerturbedUpward) {
  // A diamond whose left corner lies exactly west of the query point inside it.
  std::vector<WeightedSegment> s;
  add_ring(s, {{0, 0}, {2, -2}, {4, 0}, {2, 2}});
  add_ring(s, {{-6, -1}, {-4, -1}, {-4, 1}, {-6, 1}});  // a square further west at the same height
  const PlanarMap m(s);
  EXPECT_EQ(m.winding(m.locate(RatPoint(Point{2, 0})).index, 0), 1);
  EXPECT_EQ(m.winding(m.locate(RatPoint(Point{-1, 0})).index, 0), 0);
  EXPECT_EQ(test::map_invariant_violation(m), "");
}

TEST(PlanarMap, InvariantsHoldOnGeneratedPolygonsAndTheirOverlays) {
  const auto families = gen::all_families();
  std::uint64_t seed = 11;
  for (gen::Family family : families) {
    for (int size : {4, 9}) {
      const gen::Case a = gen::make_case(family, size, seed++);
      const gen::Case b = gen::make_case(family, size, seed++);
      std::vector<WeightedSegment> sa, sb;
      for (const Ring& r : a.rings) add_ring(sa, r, 0);
      for (const Ring& r : b.rings) add_ring(sb, r, 0);
      const PlanarMap ma(sa), mb(sb);
      ASSERT_EQ(test::map_invariant_violation(ma), "") << a.describe();
      const PlanarMap o = PlanarMap::overlay(ma, mb);
      ASSERT_EQ(o.label_count(), 2u);
      ASSERT_EQ(test::map_invariant_violation(o), "") << a.describe() << " with " << b.describe();
      // The overlay equals the two-label map of all segments.
      std::vector<WeightedSegment> both = sa;
      for (WeightedSegment w : sb) both.push_back({w.source, w.target, w.weight, 1});
      const PlanarMap direct(both, PlanarMapOptions{2, false});
      ASSERT_EQ(direct.vertices().size(), o.vertices().size()) << a.describe();
      ASSERT_EQ(direct.edge_count(), o.edge_count()) << a.describe();
      ASSERT_EQ(direct.faces().size(), o.faces().size()) << a.describe();
    }
  }
}

TEST(PlanarMap, RandomSegmentsOnASmallGridKeepTheInvariants) {
  // Many collinear overlaps, shared ends and crossings through vertices.
  for (std::uint64_t seed = 1; seed <= 60; ++seed) {
    std::mt19937_64 rng(seed);
    std::vector<WeightedSegment> s;
    const int n = 3 + static_cast<int>(rng() % 12);
    for (int i = 0; i < n; ++i) {
      const Point p{static_cast<Coord>(rng() % 5), static_cast<Coord>(rng() % 5)};
      const Point q{static_cast<Coord>(rng() % 5), static_cast<Coord>(rng() % 5)};
      if (p == q) continue;
      s.push_back({p, q, 1 + static_cast<int>(rng() % 2), static_cast<std::uint32_t>(rng() % 3)});
    }
    const PlanarMap m(s, PlanarMapOptions{3, false});
    ASSERT_EQ(test::map_invariant_violation(m), "") << "seed " << seed;
  }
}

}  // namespace
}  // namespace msum

namespace msum {
namespace {

// Vertices, edges with their multiplicities, and faces' windings, as text: equal maps print equally.
std::string describe(const PlanarMap& m) {
  std::string out;
  for (const RatPoint& v : m.vertices()) out += v.to_string() + ";";
  out += "|";
  for (std::uint32_t e = 0; e < m.edge_count(); ++e) {
    out += std::to_string(m.halfedges()[2 * e].origin) + "-" + std::to_string(m.halfedges()[2 * e + 1].origin);
    for (std::uint32_t l = 0; l < m.label_count(); ++l)
      out += ":" + std::to_string(m.forward(e, l)) + "/" + std::to_string(m.backward(e, l));
    out += ";";
  }
  out += "|" + std::to_string(m.faces().size());
  return out;
}

TEST(PlanarMap, BoxScanAndSweepBuildTheSameMap) {
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    std::mt19937_64 rng(seed);
    std::vector<WeightedSegment> s;
    // Long nearly parallel segments, a fan, and random short ones on a coarse grid (degenerate).
    for (int i = 0; i < 40; ++i) s.push_back({Point{0, 100 * i}, Point{100000, 100 * i + 99}, 1, 0});
    for (int i = 0; i < 30; ++i) s.push_back({Point{50000, 2000}, Point{static_cast<Coord>(rng() % 100000), static_cast<Coord>(rng() % 4000)}, 1, 1});
    for (int i = 0; i < 60; ++i) {
      const Point p{static_cast<Coord>(rng() % 8) * 12500, static_cast<Coord>(rng() % 8) * 500};
      const Point q{p.x + static_cast<Coord>(rng() % 3) * 12500, p.y + static_cast<Coord>(rng() % 3) * 500};
      if (!(p == q)) s.push_back({p, q, 1, 1});
    }
    const PlanarMap scan(s, PlanarMapOptions{2, false, PairSearch::BoxScan});
    const PlanarMap sweep(s, PlanarMapOptions{2, false, PairSearch::Sweep});
    ASSERT_EQ(describe(scan), describe(sweep)) << "seed " << seed;
    EXPECT_LE(sweep.candidate_pairs(), scan.candidate_pairs()) << "seed " << seed;
  }
}

}  // namespace
}  // namespace msum
