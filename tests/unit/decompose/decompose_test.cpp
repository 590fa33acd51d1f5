// SPDX-License-Identifier: Apache-2.0
// Properties of every decomposition on hand-made polygons and on CGAL's test polygons.
//
// For every method and input: pieces are convex and counter-clockwise (each vertex on or left of
// every edge line, positive area); their areas sum exactly to the polygon's area; they are
// interior-disjoint and cover the polygon (each piece's vertex centroid is inside the polygon and
// in no other piece; at seeded random rational points, point location in the polygon agrees with
// point location in the pieces); piece vertices lie in the polygon; the piece count respects the
// paper's bounds (slab <= 2r + 1 and AB <= r + 1 without holes).
#include <gtest/gtest.h>

#include <algorithm>
#include <optional>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "msum/decompose.hpp"
#include "msum/polygon.hpp"
#include "support/exact_partition.hpp"
#include "support/test_polygons.hpp"

namespace msum {
namespace {

using testdata::rect;
using testdata::reflex_count;
using testdata::comb;
using testdata::load_cgal_test;

// ---- Inputs ---------------------------------------------------------------------------------

struct Case {
  std::string name;
  std::vector<Ring> rings;
  std::string file = {};  ///< when set, the rings come from this CGAL test file (read in the test)

  std::vector<Ring> load() const { return file.empty() ? rings : load_cgal_test(file); }
};

std::vector<Case> hand_made_cases() {
  std::vector<Case> cases;
  cases.push_back({"square", {rect(0, 0, 4, 4)}});
  cases.push_back({"triangle", {{{0, 0}, {7, 1}, {3, 5}}}});
  cases.push_back({"l_shape", {{{0, 0}, {4, 0}, {4, 2}, {2, 2}, {2, 4}, {0, 4}}}});
  cases.push_back({"comb", {comb(5)}});
  // Collinear vertices on edges, one of them exactly below the reflex vertex (2, 2).
  cases.push_back({"collinear_l", {{{0, 0}, {2, 0}, {4, 0}, {4, 2}, {3, 2}, {2, 2}, {2, 3}, {2, 4}, {0, 4}, {0, 2}}}});
  cases.push_back({"convex_collinear", {{{0, 0}, {2, 0}, {4, 0}, {4, 4}, {0, 4}}}});
  cases.push_back({"one_hole", {rect(0, 0, 10, 10), rect(3, 3, 6, 6)}});
  cases.push_back({"two_holes", {rect(0, 0, 12, 8), rect(2, 2, 4, 4), {{7, 3}, {10, 5}, {8, 6}}}});
  cases.push_back({"diamond_hole", {rect(0, 0, 20, 20), {{10, 3}, {17, 10}, {10, 17}, {3, 10}}}});
  // The vertical chord down from the outer reflex vertex (6, 8) ends exactly at the hole's top
  // vertex (6, 4), whose own upward chord is the same segment.
  cases.push_back({"hole_below_reflex", {{{0, 0}, {12, 0}, {12, 12}, {6, 12}, {6, 8}, {0, 8}}, {{4, 2}, {8, 2}, {6, 4}}}});
  // Non-convex hole in a non-convex outer ring.
  cases.push_back({"l_hole_in_notch",
                   {{{0, 0}, {20, 0}, {20, 20}, {12, 20}, {12, 14}, {8, 14}, {8, 20}, {0, 20}},
                    {{3, 3}, {9, 3}, {9, 5}, {5, 5}, {5, 9}, {3, 9}}}});
  // A hole touching the outer ring at a point of its left edge.
  cases.push_back({"hole_touching_outer", {rect(0, 0, 10, 10), {{0, 5}, {4, 3}, {4, 7}}}});
  // Two holes touching each other at a vertex.
  cases.push_back({"holes_touching", {rect(0, 0, 12, 10), {{2, 2}, {6, 5}, {2, 8}}, {{6, 5}, {10, 2}, {10, 8}}}});
  // A diamond hole touching the outer ring twice: the interior falls into two parts.
  cases.push_back({"hole_touching_twice", {rect(0, 0, 10, 10), {{5, 0}, {8, 5}, {5, 10}, {2, 5}}}});
  // A hole touching a reflex vertex of the outer ring.
  cases.push_back({"hole_at_outer_reflex",
                   {{{0, 0}, {10, 0}, {10, 10}, {6, 10}, {5, 6}, {4, 10}, {0, 10}}, {{5, 6}, {3, 3}, {7, 3}}}});
  cases.push_back({"big_comb", {comb(120)}});
  return cases;
}

std::vector<Case> all_cases() {
  std::vector<Case> cases = hand_made_cases();
  for (const std::string& name : testdata::cgal_test_files()) {
    cases.push_back({"cgal_" + name.substr(0, name.size() - 4), {}, name});
  }
  return cases;
}

// ---- Independent checks -----------------------------------------------------------------------

void check_decomposition(const PolygonWithHoles& polygon, const Decomposition& d, DecompositionMethod method,
                         const std::string& label) {
  SCOPED_TRACE(label);
  ASSERT_FALSE(d.pieces.empty());
  EXPECT_EQ(d.metrics.pieces, d.pieces.size());
  const std::size_t r = reflex_count(polygon);
  EXPECT_EQ(d.metrics.reflex_vertices, r);
  // Exact tiling: convex ccw pieces, inside, pairwise interior-disjoint, areas adding up.
  for (const std::string& defect : oracle::partition_defects(polygon, d.pieces)) ADD_FAILURE() << defect;
  std::size_t max_size = 0;
  for (const RatRing& piece : d.pieces) max_size = std::max(max_size, piece.size());
  EXPECT_EQ(d.metrics.max_piece_size, max_size);
  const auto [squares, max_degree] = oracle::degree_recount(polygon, d.pieces);
  EXPECT_EQ(d.metrics.degree_squares, squares);
  EXPECT_EQ(d.metrics.max_degree, max_degree);

  // Counts. Without holes every chord adds one piece. With holes a hole's first chord adds none,
  // but a point where two rings touch may split the region (one more piece per touch point).
  if (!polygon.has_holes()) {
    EXPECT_EQ(d.pieces.size(), d.metrics.chords + 1);
  } else {
    std::vector<RatRing> rings{to_rat_ring(polygon.outer().vertices())};
    for (const Polygon& h : polygon.holes()) rings.push_back(to_rat_ring(h.vertices()));
    std::size_t touches = 0;
    for (std::size_t i = 1; i < rings.size(); ++i) {
      for (const RatPoint& v : rings[i]) {
        for (std::size_t j = 0; j < rings.size(); ++j) {
          if (j != i && locate(rings[j], v) == Location::Boundary) ++touches;
        }
      }
    }
    EXPECT_LE(d.pieces.size(), d.metrics.chords + 1 + touches);
  }
  if (is_vertex_only(method)) {
    EXPECT_EQ(d.metrics.steiner_points, 0u);
    if (!polygon.has_holes()) {
      EXPECT_EQ(d.pieces.size(), d.metrics.chords + 1);
    }
  }
  switch (method) {
    case DecompositionMethod::Slab:
      EXPECT_LE(d.metrics.chords, 2 * r);
      if (!polygon.has_holes()) {
        EXPECT_LE(d.pieces.size(), 2 * r + 1);
      }
      break;
    case DecompositionMethod::AngleBisector:
      EXPECT_LE(d.metrics.chords, r);
      if (!polygon.has_holes()) {
        EXPECT_LE(d.pieces.size(), r + 1);
      }
      break;
    default:
      break;
  }
}

// ---- Tests ------------------------------------------------------------------------------------

struct Param {
  DecompositionMethod method;
  Case input;
};

class DecompositionProperty : public ::testing::TestWithParam<Param> {};

TEST_P(DecompositionProperty, PiecesPartitionThePolygon) {
  const Param& param = GetParam();
  Result<PolygonWithHoles> polygon = PolygonWithHoles::from_rings(param.input.load());
  ASSERT_TRUE(polygon.ok()) << polygon.error().describe();
  DecompositionOptions options;
  options.method = param.method;
  Result<Decomposition> d = decompose(polygon.value(), options);
  if (param.method == DecompositionMethod::None && !d.ok()) {
    const Ring& outer = polygon.value().outer().vertices();
    bool reflex = false;
    for (std::size_t i = 0; i < outer.size(); ++i) {
      reflex |= orientation(outer[(i + outer.size() - 1) % outer.size()], outer[i], outer[(i + 1) % outer.size()]) ==
                Sign::Negative;
    }
    EXPECT_TRUE(reflex || polygon.value().has_holes());
    EXPECT_EQ(d.error().code, ErrorCode::Unsupported);
    EXPECT_NE(d.error().message.find("'none' takes only convex polygons"), std::string::npos);
    return;
  }
  ASSERT_TRUE(d.ok()) << d.error().describe();
  check_decomposition(polygon.value(), d.value(), param.method, param.input.name);
}

std::vector<Param> all_params() {
  std::vector<Param> params;
  for (DecompositionMethod m : all_decomposition_methods()) {
    for (Case& c : all_cases()) params.push_back({m, std::move(c)});
  }
  return params;
}

std::string param_name(const ::testing::TestParamInfo<Param>& info) {
  std::string method(to_string(info.param.method));
  std::replace(method.begin(), method.end(), '-', '_');
  return method + "_" + info.param.input.name;
}

INSTANTIATE_TEST_SUITE_P(Decompose, DecompositionProperty, ::testing::ValuesIn(all_params()), param_name);

// Slab chords in other directions: horizontal, skewed, and a long integer vector.
TEST(SlabDecomposition, AnyDirection) {
  for (const Point& dir : {Point{1, 0}, Point{1, 2}, Point{-3, 1}, Point{1000003, -999999}}) {
    for (const Case& c : all_cases()) {
      Result<PolygonWithHoles> polygon = PolygonWithHoles::from_rings(c.load());
      ASSERT_TRUE(polygon.ok());
      DecompositionOptions options;
      options.method = DecompositionMethod::Slab;
      options.direction = dir;
      Result<Decomposition> d = decompose(polygon.value(), options);
      ASSERT_TRUE(d.ok()) << d.error().describe();
      check_decomposition(polygon.value(), d.value(), options.method,
                          c.name + " direction " + std::to_string(dir.x) + "," + std::to_string(dir.y));
    }
  }
}

TEST(SlabDecomposition, ZeroDirectionIsAnError) {
  DecompositionOptions options;
  options.method = DecompositionMethod::Slab;
  options.direction = {0, 0};
  Result<PolygonWithHoles> polygon = PolygonWithHoles::from_rings({{{0, 0}, {4, 0}, {4, 2}, {2, 2}, {2, 4}, {0, 4}}});
  ASSERT_TRUE(polygon.ok());
  Result<Decomposition> d = decompose(polygon.value(), options);
  ASSERT_FALSE(d.ok());
  EXPECT_EQ(d.error().code, ErrorCode::Unsupported);
}

TEST(SlabDecomposition, VerticalChordsOfAnLShape) {
  Result<PolygonWithHoles> polygon = PolygonWithHoles::from_rings({{{0, 0}, {4, 0}, {4, 2}, {2, 2}, {2, 4}, {0, 4}}});
  ASSERT_TRUE(polygon.ok());
  DecompositionOptions options;
  options.method = DecompositionMethod::Slab;
  Result<Decomposition> d = decompose(polygon.value(), options);
  ASSERT_TRUE(d.ok());
  // One chord, down from (2, 2) to (2, 0): a 2x4 and a 2x2 rectangle; (2, 0) is a Steiner point.
  EXPECT_EQ(d.value().pieces.size(), 2u);
  EXPECT_EQ(d.value().metrics.chords, 1u);
  EXPECT_EQ(d.value().metrics.steiner_points, 1u);
  EXPECT_EQ(d.value().metrics.max_piece_size, 4u);
}

TEST(SlabDecomposition, ChordEndingAtAHoleVertexIsSharedByBothEnds) {
  Result<PolygonWithHoles> polygon =
      PolygonWithHoles::from_rings({{{0, 0}, {12, 0}, {12, 12}, {6, 12}, {6, 8}, {0, 8}}, {{4, 2}, {8, 2}, {6, 4}}});
  ASSERT_TRUE(polygon.ok());
  DecompositionOptions options;
  options.method = DecompositionMethod::Slab;
  Result<Decomposition> d = decompose(polygon.value(), options);
  ASSERT_TRUE(d.ok());
  // Chords: (6,8)-(6,4) once (shot from both ends), and up and down from the hole's corners
  // (4,2) and (8,2); with one hole, 5 chords make 5 pieces.
  EXPECT_EQ(d.value().metrics.chords, 5u);
  EXPECT_EQ(d.value().pieces.size(), 5u);
  // The chord (6,8)-(6,4) separates two pieces; on the right (6,8) is a straight vertex, dropped.
  auto pieces_with = [&](Point a, Point b) {
    std::size_t k = 0;
    for (const RatRing& piece : d.value().pieces) {
      k += std::find(piece.begin(), piece.end(), RatPoint(a)) != piece.end() &&
           std::find(piece.begin(), piece.end(), RatPoint(b)) != piece.end();
    }
    return k;
  };
  EXPECT_EQ(pieces_with({6, 8}, {6, 4}), 1u);
  EXPECT_EQ(pieces_with({6, 12}, {6, 4}), 1u);
}

TEST(AngleBisectorDecomposition, OneChordPerReflexVertexOfACombAtMost) {
  Result<PolygonWithHoles> polygon = PolygonWithHoles::from_rings({comb(30)});
  ASSERT_TRUE(polygon.ok());
  DecompositionOptions options;
  options.method = DecompositionMethod::AngleBisector;
  Result<Decomposition> d = decompose(polygon.value(), options);
  ASSERT_TRUE(d.ok());
  EXPECT_LE(d.value().metrics.chords, d.value().metrics.reflex_vertices);
  EXPECT_EQ(d.value().pieces.size(), d.value().metrics.chords + 1);
}

// The chord up from (5, 3) ends exactly at the opposite reflex vertex (5, 7) and splits its
// angle into two convex ones, so (5, 7) shoots no chord of its own.
TEST(AngleBisectorDecomposition, ChordEndingAtAReflexVertexEliminatesIt) {
  Result<PolygonWithHoles> polygon = PolygonWithHoles::from_rings(
      {{{0, 0}, {4, 0}, {5, 3}, {6, 0}, {10, 0}, {10, 10}, {6, 10}, {5, 7}, {4, 10}, {0, 10}}});
  ASSERT_TRUE(polygon.ok());
  DecompositionOptions options;
  options.method = DecompositionMethod::AngleBisector;
  Result<Decomposition> d = decompose(polygon.value(), options);
  ASSERT_TRUE(d.ok());
  EXPECT_EQ(d.value().metrics.reflex_vertices, 2u);
  EXPECT_EQ(d.value().metrics.chords, 1u);
  EXPECT_EQ(d.value().pieces.size(), 2u);
  EXPECT_EQ(d.value().metrics.steiner_points, 0u);
  check_decomposition(polygon.value(), d.value(), options.method, "facing notches");
}

// Coordinates near the top of the exact range (|c| < 2^31): the hand-made cases scaled by 10^8.
TEST(DecompositionLargeCoordinates, HandMadeCasesScaled) {
  for (const Case& c : hand_made_cases()) {
    const std::optional<std::vector<Ring>> scaled = testdata::near_coordinate_limit(c.rings);
    if (!scaled) continue;
    Result<PolygonWithHoles> polygon = PolygonWithHoles::from_rings(*scaled);
    ASSERT_TRUE(polygon.ok()) << c.name << ": " << polygon.error().describe();
    for (DecompositionMethod m : all_decomposition_methods()) {
      if (m == DecompositionMethod::None) continue;
      DecompositionOptions options;
      options.method = m;
      Result<Decomposition> d = decompose(polygon.value(), options);
      ASSERT_TRUE(d.ok()) << d.error().describe();
      check_decomposition(polygon.value(), d.value(), m, c.name + " scaled, " + std::string(to_string(m)));
    }
  }
}

TEST(DecompositionConvexInput, IsOnePieceEqualToItself) {
  for (DecompositionMethod m : all_decomposition_methods()) {
    for (const Ring& ring : {rect(0, 0, 4, 4), Ring{{0, 0}, {7, 1}, {3, 5}}, Ring{{1, 1}, {5, 0}, {9, 3}, {4, 8}, {0, 5}}}) {
      Result<PolygonWithHoles> polygon = PolygonWithHoles::from_rings({ring});
      ASSERT_TRUE(polygon.ok());
      DecompositionOptions options;
      options.method = m;
      Result<Decomposition> d = decompose(polygon.value(), options);
      ASSERT_TRUE(d.ok());
      ASSERT_EQ(d.value().pieces.size(), 1u);
      EXPECT_EQ(d.value().pieces[0], to_rat_ring(polygon.value().outer().vertices()));
      EXPECT_EQ(d.value().metrics.chords, 0u);
      EXPECT_EQ(d.value().metrics.steiner_points, 0u);
    }
  }
}

TEST(DecompositionConvexInput, CollinearVerticesAreDropped) {
  Result<PolygonWithHoles> polygon = PolygonWithHoles::from_rings({{{0, 0}, {2, 0}, {4, 0}, {4, 4}, {0, 4}}});
  ASSERT_TRUE(polygon.ok());
  Result<Decomposition> d = decompose(polygon.value(), DecompositionOptions{});
  ASSERT_TRUE(d.ok());
  ASSERT_EQ(d.value().pieces.size(), 1u);
  const RatRing expected{RatPoint(Point{0, 0}), RatPoint(Point{4, 0}), RatPoint(Point{4, 4}), RatPoint(Point{0, 4})};
  EXPECT_EQ(d.value().pieces[0], expected);
}

TEST(GreedyConvexDecomposition, HoleIsBridgedToTheOuterRing) {
  Result<PolygonWithHoles> polygon = PolygonWithHoles::from_rings({rect(0, 0, 10, 10), rect(3, 3, 6, 6)});
  ASSERT_TRUE(polygon.ok());
  DecompositionOptions options;
  options.method = DecompositionMethod::GreedyConvex;
  Result<Decomposition> d = decompose(polygon.value(), options);
  ASSERT_TRUE(d.ok()) << d.error().describe();
  check_decomposition(polygon.value(), d.value(), options.method, "square with a square hole");
  // One bridge makes a weakly simple 10-gon with 4 reflex corners at the hole: at least 3 more
  // diagonals, each eliminating at most two reflex corners.
  EXPECT_GE(d.value().pieces.size(), 4u);
  EXPECT_EQ(d.value().metrics.steiner_points, 0u);
}

TEST(NoneDecomposition, NonConvexInputIsUnsupported) {
  Result<PolygonWithHoles> polygon = PolygonWithHoles::from_rings({{{0, 0}, {4, 0}, {4, 2}, {2, 2}, {2, 4}, {0, 4}}});
  ASSERT_TRUE(polygon.ok());
  DecompositionOptions options;
  options.method = DecompositionMethod::None;
  Result<Decomposition> d = decompose(polygon.value(), options);
  ASSERT_FALSE(d.ok());
  EXPECT_EQ(d.error().code, ErrorCode::Unsupported);
  EXPECT_EQ(d.error().message, "decomposition 'none' takes only convex polygons; this one has 1 reflex vertex and 0 holes");
}

TEST(GreedyConvexDecomposition, LShapeIsTwoPieces) {
  Result<PolygonWithHoles> polygon = PolygonWithHoles::from_rings({{{0, 0}, {4, 0}, {4, 2}, {2, 2}, {2, 4}, {0, 4}}});
  ASSERT_TRUE(polygon.ok());
  DecompositionOptions options;
  options.method = DecompositionMethod::GreedyConvex;
  Result<Decomposition> d = decompose(polygon.value(), options);
  ASSERT_TRUE(d.ok());
  EXPECT_EQ(d.value().pieces.size(), 2u);
  EXPECT_EQ(d.value().metrics.chords, 1u);
}

TEST(DecompositionOfASet, ConcatenatesPiecesAndSumsMetrics) {
  Result<PolygonWithHoles> a = PolygonWithHoles::from_rings({{{0, 0}, {4, 0}, {4, 2}, {2, 2}, {2, 4}, {0, 4}}});
  Result<PolygonWithHoles> b = PolygonWithHoles::from_rings({rect(10, 0, 20, 10), rect(13, 3, 16, 6)});
  ASSERT_TRUE(a.ok() && b.ok());
  const PolygonSet set({a.value(), b.value()});
  DecompositionOptions options;
  options.method = DecompositionMethod::Slab;
  Result<Decomposition> da = decompose(a.value(), options), db = decompose(b.value(), options);
  Result<Decomposition> ds = decompose(set, options);
  ASSERT_TRUE(da.ok() && db.ok() && ds.ok());
  EXPECT_EQ(ds.value().pieces.size(), da.value().pieces.size() + db.value().pieces.size());
  EXPECT_EQ(ds.value().metrics.pieces, ds.value().pieces.size());
  EXPECT_EQ(ds.value().metrics.chords, da.value().metrics.chords + db.value().metrics.chords);
  EXPECT_EQ(ds.value().metrics.reflex_vertices, da.value().metrics.reflex_vertices + db.value().metrics.reflex_vertices);
  EXPECT_EQ(ds.value().metrics.steiner_points, da.value().metrics.steiner_points + db.value().metrics.steiner_points);
  EXPECT_EQ(ds.value().metrics.max_piece_size,
            std::max(da.value().metrics.max_piece_size, db.value().metrics.max_piece_size));

  options.method = DecompositionMethod::None;
  Result<Decomposition> none = decompose(set, options);
  ASSERT_FALSE(none.ok());
  EXPECT_EQ(none.error().code, ErrorCode::Unsupported);
  EXPECT_EQ(none.error().polygon, 0);
}

}  // namespace
}  // namespace msum
