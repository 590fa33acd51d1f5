// SPDX-License-Identifier: Apache-2.0
// The swept triangulation (monotone partition + stacks) and Hertel-Mehlhorn on it, on seeded and degenerate polygons.
//
// Properties, for every polygon whose rings do not touch: n - 2 + 2h triangles (n vertices, h
// holes), each counter-clockwise with positive area, every vertex used, areas summing exactly to
// the polygon's area, and the triangles tiling the polygon (oracle::partition_defects, an
// independent exact check). Touching rings give nothing (the caller bridges them). Hertel-Mehlhorn
// on the triangles: convex pieces tiling the polygon, no removable diagonal left (each kept one is
// essential at one of its ends), at most 2r + 1 - h pieces.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <set>
#include <string>
#include <vector>

#include "decompose/decompose_internal.hpp"
#include "decompose/monotone.hpp"
#include "msum/decompose.hpp"
#include "msum/polygon.hpp"
#include "support/exact_partition.hpp"
#include "support/generators.hpp"
#include "support/test_polygons.hpp"

namespace msum {
namespace {

using decompose_detail::monotone_triangulation;
using decompose_detail::ring_vertices;
using decompose_detail::RingVertices;
using decompose_detail::Triangle;

PolygonWithHoles make_polygon(const std::vector<Ring>& rings) {
  Result<PolygonWithHoles> p = PolygonWithHoles::from_rings(rings);
  if (!p.ok()) throw std::runtime_error(p.error().describe());
  return std::move(p).take();
}

mpz_class twice_area(const Point& a, const Point& b, const Point& c) {
  const mpz_class ax(a.x), ay(a.y), bx(b.x), by(b.y), cx(c.x), cy(c.y);
  return (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
}

RatRing ring_of(const RingVertices& rv, const std::vector<std::size_t>& cycle) {
  RatRing r;
  for (std::size_t v : cycle) r.emplace_back(rv.points[v]);
  return r;
}

// Every property of the file comment; `label` names the case on failure.
void expect_triangulation(const PolygonWithHoles& p, const std::string& label, bool oracle = true) {
  SCOPED_TRACE(label);
  const RingVertices rv = ring_vertices(p);
  const std::optional<std::vector<Triangle>> t = monotone_triangulation(rv);
  ASSERT_TRUE(t.has_value()) << "rings do not touch, yet no triangulation";
  const std::size_t n = rv.size(), h = p.holes().size();
  EXPECT_EQ(t->size(), n - 2 + 2 * h);
  mpz_class total = 0;
  std::vector<char> used(n, 0);
  std::vector<RatRing> pieces;
  for (const Triangle& tri : *t) {
    const mpz_class a = twice_area(rv.points[tri[0]], rv.points[tri[1]], rv.points[tri[2]]);
    EXPECT_GT(sgn(a), 0) << "flat or clockwise triangle";
    total += a;
    for (std::size_t v : tri) used[v] = 1;
    pieces.push_back(ring_of(rv, {tri[0], tri[1], tri[2]}));
  }
  EXPECT_EQ(mpq_class(total), 2 * p.area());
  for (std::size_t v = 0; v < n; ++v) EXPECT_TRUE(used[v]) << "vertex " << v << " in no triangle";
  if (oracle) {
    for (const std::string& defect : oracle::partition_defects(p, pieces)) ADD_FAILURE() << defect;
  }

  // Hertel-Mehlhorn on these triangles.
  const decompose_detail::VertexPieces hm = decompose_detail::hertel_mehlhorn_of_triangles(rv, *t);
  std::vector<RatRing> merged;
  for (const auto& cycle : hm.pieces) merged.push_back(without_straight_vertices(ring_of(rv, cycle)));
  if (oracle) {
    for (const std::string& defect : oracle::partition_defects(p, merged)) ADD_FAILURE() << "hertel-mehlhorn: " << defect;
  }
  const std::size_t r = testdata::reflex_count(p);
  EXPECT_LE(merged.size() + h, 2 * r + 1) << "hertel-mehlhorn: more than 2r + 1 - h pieces";
  EXPECT_EQ(merged.size() + h, hm.diagonals + 1) << "pieces = kept diagonals + 1 - h";
}

TEST(MonotoneTriangulation, SeededFamilies) {
  using gen::Family;
  for (Family family : {Family::RandomSimple, Family::Star, Family::Comb, Family::Fork, Family::Knife,
                        Family::CollinearComb, Family::Holes, Family::StarHoles}) {
    for (int size : {3, 5, 8, 20, 40}) {
      for (std::uint64_t seed = 1; seed <= 4; ++seed) {
        const int arg = family == Family::RandomSimple ? size + 3 : size;
        const gen::Case gc = gen::make_case(family, arg, seed);
        expect_triangulation(make_polygon(gc.rings), gc.describe(), size <= 20);
      }
    }
  }
}

TEST(MonotoneTriangulation, LargePolygons) {
  // Counts, areas and Hertel-Mehlhorn's bound at sizes where a quadratic step would show (the
  // tiling oracle is quadratic itself, so it is left out here).
  constexpr Coord kScale = gen::kLargeScale;
  const gen::Case cases[] = {gen::make_case(gen::Family::RandomSimple, 3000, 1, kScale), gen::make_case(gen::Family::Star, 1500, 2, kScale),
                             gen::make_case(gen::Family::Comb, 500, 3, kScale), gen::make_case(gen::Family::StarHoles, 100, 4, kScale)};
  for (const gen::Case& gc : cases) expect_triangulation(make_polygon(gc.rings), gc.describe(), false);
}

TEST(MonotoneTriangulation, SmallGridsWithEqualYAndCollinearRuns) {
  // Random star-shaped polygons rounded onto tiny grids: many vertices share a y, many are
  // collinear, edges are horizontal. Holes: a polygon with holes on a coarse grid.
  for (Coord scale : {8, 12, 20, 40}) {
    for (int n : {6, 10, 16, 30}) {
      if (2 * n > 3 * scale) continue;  // too many vertices for the grid
      for (std::uint64_t seed = 1; seed <= 12; ++seed) {
        const gen::Case gc = gen::make_case(gen::Family::RandomSimple, n, seed, scale);
        expect_triangulation(make_polygon(gc.rings), gc.describe());
      }
    }
  }
  for (int holes : {1, 4, 9}) {
    for (std::uint64_t seed = 1; seed <= 6; ++seed) {
      const gen::Case gc = gen::make_case(gen::Family::Holes, holes, seed, 40);
      expect_triangulation(make_polygon(gc.rings), gc.describe());
    }
  }
}

TEST(MonotoneTriangulation, ApexOnTheLineOfAStackEdge) {
  // Left chain T, A, B, C bulges east (A and B reflex); R1 lies on the line A B beyond B, so the
  // fan from R1 over the stack (R2, A, B) would have a flat triangle R1, A, B.
  const Ring ring = {{0, 20}, {2, 15}, {3, 10}, {0, 0}, {4, 5}, {10, 17}};
  expect_triangulation(make_polygon({ring}), "apex on stack line");
  // The same at the bottom vertex: C on the line A B.
  expect_triangulation(make_polygon({{{0, 20}, {2, 15}, {3, 10}, {4, 5}, {10, 17}}}), "bottom on stack line");
}

TEST(MonotoneTriangulation, HorizontalEdgesSplitAndMergeVertices) {
  // A comb with teeth up and down (split and merge vertices on horizontal edges, all sharing y).
  const Ring ring = {{0, 0}, {2, 0}, {2, 3}, {3, 3}, {3, 0}, {5, 0}, {5, 3}, {6, 3}, {6, 0}, {8, 0}, {8, 6},
                     {6, 6}, {6, 4}, {5, 4}, {5, 6}, {3, 6}, {3, 4}, {2, 4}, {2, 6}, {0, 6}};
  expect_triangulation(make_polygon({ring}), "double comb");
  // Holes whose vertices share y with the outer ring's and with each other, touching nothing.
  const Ring outer = testdata::rect(0, 0, 12, 6);
  Ring h1 = testdata::rect(1, 1, 3, 5), h2 = testdata::rect(4, 1, 6, 5), h3 = {{7, 1}, {9, 3}, {11, 1}};
  for (Ring* h : {&h1, &h2, &h3}) std::reverse(h->begin(), h->end());
  expect_triangulation(make_polygon({outer, h1, h2, h3}), "aligned holes");
  // Collinear runs on the outer ring and on a hole.
  const Ring outer2 = {{0, 0}, {2, 0}, {4, 0}, {6, 0}, {6, 2}, {6, 4}, {4, 4}, {2, 4}, {0, 4}, {0, 2}};
  Ring hole2 = {{2, 1}, {3, 1}, {4, 1}, {4, 3}, {3, 3}, {2, 3}};
  std::reverse(hole2.begin(), hole2.end());
  expect_triangulation(make_polygon({outer2, hole2}), "collinear runs");
}

TEST(MonotoneTriangulation, TouchingRingsAreLeftToTheBridgedPath) {
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const gen::Case gc = gen::make_case(gen::Family::TouchingHoles, 4, seed);
    const PolygonWithHoles p = make_polygon(gc.rings);
    EXPECT_FALSE(monotone_triangulation(ring_vertices(p)).has_value()) << gc.describe();
    // decompose() still triangulates them (ear clipping on the bridged ring).
    DecompositionOptions options;
    options.method = DecompositionMethod::NaiveTriangulation;
    EXPECT_TRUE(decompose(p, options).ok()) << gc.describe();
  }
  // A hole vertex inside an outer edge (not at a vertex).
  Ring hole = {{2, 0}, {3, 2}, {1, 2}};
  std::reverse(hole.begin(), hole.end());
  const PolygonWithHoles p = make_polygon({testdata::rect(0, 0, 4, 4), hole});
  EXPECT_FALSE(monotone_triangulation(ring_vertices(p)).has_value());
}

}  // namespace
}  // namespace msum

namespace msum {
namespace {

// The closed segment [c, d] meets the open segment (a, b): exact orientations, written here
// independently of vertex_ring.cpp.
bool meets_open(const Point& a, const Point& b, const Point& c, const Point& d) {
  const Sign o1 = orientation(a, b, c), o2 = orientation(a, b, d), o3 = orientation(c, d, a), o4 = orientation(c, d, b);
  auto strictly_between = [](const Point& p, const Point& q, const Point& x) {  // x on line pq
    return (x != p && x != q) && std::min(p.x, q.x) <= x.x && x.x <= std::max(p.x, q.x) && std::min(p.y, q.y) <= x.y &&
           x.y <= std::max(p.y, q.y);
  };
  if (o1 == Sign::Zero && strictly_between(a, b, c)) return true;
  if (o2 == Sign::Zero && strictly_between(a, b, d)) return true;
  if (o1 == Sign::Zero && o2 == Sign::Zero) {
    // Collinear: overlap in more than a point of the closed [c, d] with the open (a, b).
    return strictly_between(c, d, a) || strictly_between(c, d, b) || (c == a && d == b) || (c == b && d == a);
  }
  return o1 != o2 && o1 != Sign::Zero && o2 != Sign::Zero && o3 != o4 && o3 != Sign::Zero && o4 != Sign::Zero;
}

TEST(VisibilityTable, EqualsEveryPairTested) {
  using gen::Family;
  std::size_t compared = 0;
  for (Family family : {Family::RandomSimple, Family::Star, Family::Comb, Family::Fork, Family::Knife, Family::CollinearComb,
                        Family::Holes, Family::StarHoles, Family::TouchingHoles}) {
    for (int size : {4, 8, 16, 30}) {
      if (gen::has_holes(family) && size > 16) continue;
      for (std::uint64_t seed = 1; seed <= 3; ++seed) {
        for (Coord scale : {Coord{12}, Coord{40}, gen::kDefaultScale}) {
          const int arg = family == Family::RandomSimple ? size + 3 : size;
          // Small grids (many equal y, collinear triples): random polygons at 12, holes at 40.
          if (scale == 12 && (family != Family::RandomSimple || size > 8)) continue;
          if (scale == 40 && (family != Family::Holes && family != Family::StarHoles)) continue;
          const gen::Case gc = gen::make_case(family, arg, seed, scale);
          SCOPED_TRACE(gc.describe());
          const std::vector<decompose_detail::VertexRing> rings = decompose_detail::make_vertex_rings(make_polygon(gc.rings));
          for (const decompose_detail::VertexRing& ring : rings) {
          const std::size_t n = ring.size();
          for (bool reflex_only : {false, true}) {
            const decompose_detail::DiagonalTable table(ring, reflex_only);
            for (std::size_t i = 0; i < n; ++i) {
              for (std::size_t j = 0; j < n; ++j) {
                bool expected = ring.points[i] != ring.points[j] && j != ring.next(i) && i != ring.next(j) &&
                                (!reflex_only || ring.reflex[i] || ring.reflex[j]) &&
                                decompose_detail::points_into_corner(ring, i, j) &&
                                decompose_detail::points_into_corner(ring, j, i);
                for (std::size_t k = 0; k < n && expected; ++k) {
                  if (meets_open(ring.points[i], ring.points[j], ring.points[k], ring.points[ring.next(k)])) expected = false;
                }
                ASSERT_EQ(table(i, j), expected) << "pair " << i << ", " << j << (reflex_only ? " (reflex only)" : "");
                ++compared;
              }
            }
          }
          }
        }
      }
    }
  }
  EXPECT_GT(compared, 10000u);
}

}  // namespace
}  // namespace msum
