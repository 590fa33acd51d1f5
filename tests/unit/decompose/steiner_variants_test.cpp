// SPDX-License-Identifier: Apache-2.0
// KD, AB+KD and the AB variants of Section 5.3: convex exact covers, hand-computed counts, <= AB.
//
// Every method runs on hand-made polygons (L, U, comb, E, knife, notches sharing x and y,
// staircase, collinear reflex chains, holes, touching holes), on the same scaled to near 2^31,
// on CGAL's test polygons, on seeded generator families (also on a 24-unit grid, where chords
// keep ending at vertices) and on seeded orthogonal unions of unit cells. Checked each time:
// the pieces tile the polygon exactly (oracle::partition_defects: convex, counter-clockwise,
// inside, pairwise interior-disjoint, areas adding up), chords = pieces - 1 without holes, the chord bounds (2r for KD, AB+KD and
// min-length, r for the eliminator methods), and the eliminator methods never give more pieces
// than angle-bisector. Small inputs are checked against hand-computed cuts, lengths and pieces;
// the internals against independent recomputation (AB runs, exact sums of square roots).
#include <gtest/gtest.h>

#include <algorithm>
#include <optional>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <map>
#include <random>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "decompose/decompose_internal.hpp"
#include "decompose/steiner_faces.hpp"
#include "msum/decompose.hpp"
#include "support/generators.hpp"
#include "support/exact_partition.hpp"
#include "support/test_polygons.hpp"

namespace msum {
namespace {

using testdata::comb;
using testdata::rect;
using testdata::reflex_count;
using testdata::load_cgal_test;

using M = DecompositionMethod;

const M kSteinerMethods[] = {M::Kd,
                             M::AngleBisectorKd,
                             M::MinLengthAngleBisector,
                             M::ImprovedAngleBisector,
                             M::ReflexAngleBisector,
                             M::SmallSideAngleBisector};
const M kEliminatorMethods[] = {M::ImprovedAngleBisector, M::ReflexAngleBisector, M::SmallSideAngleBisector};

// ---- Inputs ---------------------------------------------------------------------------------

// An E lying on its back: a spine 0 <= x <= 2 and `arms` arms to the right; the reflex vertices
// all lie on the line x = 2.
Ring e_shape(int arms) {
  Ring r{{0, 0}};
  for (int a = 0; a < arms; ++a) {
    const Coord y = 4 * a;
    r.push_back({6, y});
    r.push_back({6, y + 2});
    if (a + 1 < arms) {
      r.push_back({2, y + 2});
      r.push_back({2, y + 4});
    }
  }
  r.push_back({0, 4 * arms - 2});
  return r;
}

struct Case {
  std::string name;
  std::vector<Ring> rings;
};

std::vector<Case> hand_made_cases() {
  std::vector<Case> cases;
  cases.push_back({"l_shape", {{{0, 0}, {4, 0}, {4, 2}, {2, 2}, {2, 4}, {0, 4}}}});
  cases.push_back({"u_shape", {{{0, 0}, {6, 0}, {6, 4}, {4, 4}, {4, 2}, {2, 2}, {2, 4}, {0, 4}}}});
  cases.push_back(
      {"facing_notches", {{{0, 0}, {4, 0}, {5, 3}, {6, 0}, {10, 0}, {10, 10}, {6, 10}, {5, 7}, {4, 10}, {0, 10}}}});
  cases.push_back({"comb", {comb(6, [](int t) { return Coord{5 + (t * 7) % 11}; })}});
  // Every tooth of the same height: the reflex vertices (x, 2) form a collinear chain, and so
  // do the tooth tops.
  cases.push_back({"collinear_comb", {comb(8, [](int) { return Coord{6}; })}});
  cases.push_back({"e_shape", {e_shape(4)}});
  // A knife: a handle and a serrated blade.
  cases.push_back({"knife",
                   {{{0, 0},
                     {30, 0},
                     {30, 2},
                     {27, 4},
                     {26, 2},
                     {23, 4},
                     {22, 2},
                     {19, 4},
                     {18, 2},
                     {15, 4},
                     {14, 2},
                     {10, 3},
                     {10, 6},
                     {0, 6}}}});
  // Notches from the bottom and the top: reflex (3, 2) and (3, 4) share x; (3, 2) and (6, 2) share
  // y, as do (5, 4) and (3, 4). The vertical cut up from (3, 2) meets (3, 4), where an edge runs on.
  cases.push_back({"notches_sharing_x_and_y",
                   {{{0, 0}, {3, 0}, {3, 2}, {6, 2}, {6, 0}, {8, 0}, {8, 8}, {5, 8}, {5, 4}, {3, 4}, {3, 8}, {0, 8}}}});
  // A staircase: reflex vertices on one diagonal line, and collinear vertices on the edges.
  cases.push_back(
      {"staircase", {{{0, 0}, {8, 0}, {8, 2}, {6, 2}, {6, 4}, {4, 4}, {4, 6}, {2, 6}, {2, 8}, {0, 8}, {0, 4}}}});
  // A reflex chain on one line with a collinear vertex inside it: (3, 5) between (2, 5) and (4, 5).
  cases.push_back(
      {"collinear_reflex_chain", {{{0, 0}, {6, 0}, {6, 7}, {5, 7}, {4, 5}, {3, 5}, {2, 5}, {1, 7}, {0, 7}}}});
  cases.push_back({"square_with_hole", {rect(0, 0, 10, 10), rect(3, 3, 6, 6)}});
  cases.push_back({"two_holes_in_a_row", {rect(0, 0, 14, 6), rect(2, 2, 5, 4), rect(8, 2, 12, 4)}});
  cases.push_back({"hole_touching_outer", {rect(0, 0, 10, 10), {{0, 5}, {4, 3}, {4, 7}}}});
  cases.push_back({"holes_touching", {rect(0, 0, 12, 10), {{2, 2}, {6, 5}, {2, 8}}, {{6, 5}, {10, 2}, {10, 8}}}});
  cases.push_back({"hole_touching_twice", {rect(0, 0, 10, 10), {{5, 0}, {8, 5}, {5, 10}, {2, 5}}}});
  cases.push_back({"hole_at_outer_reflex",
                   {{{0, 0}, {10, 0}, {10, 10}, {6, 10}, {5, 6}, {4, 10}, {0, 10}}, {{5, 6}, {3, 3}, {7, 3}}}});
  // Holes whose vertices share the reflex vertices' coordinates: cuts run through several.
  cases.push_back({"aligned_holes", {rect(0, 0, 12, 12), rect(2, 2, 4, 4), rect(4, 6, 6, 8), rect(8, 2, 10, 4)}});
  return cases;
}

// ---- Checks -----------------------------------------------------------------------------------

// Convex, exact area, interior-disjoint, covering; the chord bounds of the method.
void check(const PolygonWithHoles& polygon, const Decomposition& d, M method, const std::string& label) {
  SCOPED_TRACE(label + " / " + std::string(to_string(method)));
  ASSERT_FALSE(d.pieces.empty());
  for (const std::string& defect : oracle::partition_defects(polygon, d.pieces)) ADD_FAILURE() << defect;
  const std::size_t r = reflex_count(polygon);
  if (!polygon.has_holes()) {
    EXPECT_EQ(d.pieces.size(), d.metrics.chords + 1);
  }
  // KD: one cut (one or two chords) per reflex corner at most; min-length: one or two chords
  // per reflex corner; the eliminator methods: one chord per reflex corner at most.
  EXPECT_LE(d.metrics.chords,
            (method == M::Kd || method == M::AngleBisectorKd || method == M::MinLengthAngleBisector) ? 2 * r : r);
}

Decomposition run(const PolygonWithHoles& polygon, M method) {
  DecompositionOptions options;
  options.method = method;
  Result<Decomposition> d = decompose(polygon, options);
  EXPECT_TRUE(d.ok()) << d.error().describe();
  return d.ok() ? std::move(d).take() : Decomposition{};
}

PolygonWithHoles make(const std::vector<Ring>& rings) {
  Result<PolygonWithHoles> p = PolygonWithHoles::from_rings(rings);
  EXPECT_TRUE(p.ok()) << p.error().describe();
  return std::move(p).take();
}

// Every Steiner method, checked, and the eliminator methods against angle-bisector.
void check_all(const PolygonWithHoles& polygon, const std::string& label) {
  const std::size_t ab = run(polygon, M::AngleBisector).pieces.size();
  for (M m : kSteinerMethods) {
    const Decomposition d = run(polygon, m);
    check(polygon, d, m, label);
    if (std::find(std::begin(kEliminatorMethods), std::end(kEliminatorMethods), m) != std::end(kEliminatorMethods)) {
      EXPECT_LE(d.pieces.size(), ab) << label << " / " << to_string(m);
    }
  }
}

// ---- Tests ------------------------------------------------------------------------------------

TEST(SteinerVariants, HandMadePolygons) {
  for (const Case& c : hand_made_cases()) check_all(make(c.rings), c.name);
}

TEST(SteinerVariants, CgalTestPolygons) {
  for (const std::string& file : testdata::cgal_test_files()) check_all(make(load_cgal_test(file)), file);
}

TEST(SteinerVariants, HandMadePolygonsNearTheCoordinateLimit) {
  for (const Case& c : hand_made_cases()) {
    if (const std::optional<std::vector<Ring>> scaled = testdata::near_coordinate_limit(c.rings)) {
      check_all(make(*scaled), c.name + " scaled");
    }
  }
}

TEST(SteinerVariants, GeneratedFamilies) {
  for (gen::Family f : gen::all_families()) {
    for (int size : {3, 7, 16}) {
      for (std::uint64_t seed = 1; seed <= 4; ++seed) {
        const gen::Case c = gen::make_case(f, size, seed);
        check_all(make(c.rings), c.describe());
      }
    }
  }
}

// Degenerate small grids: many collinear vertices, chords ending exactly at vertices.
TEST(SteinerVariants, GeneratedFamiliesOnASmallGrid) {
  for (gen::Family f : gen::all_families()) {
    for (int size : {4, 8}) {
      for (std::uint64_t seed = 1; seed <= 4; ++seed) {
        const gen::Case c = gen::make_case(f, size, seed, 24);
        check_all(make(c.rings), c.describe());
      }
    }
  }
}

// The boundary of a 4-connected union of unit cells, scaled: rings with the region on the left,
// turning left where two cells meet at a corner only (so rings touch there at a point). Outer
// ring first. Orthogonal polygons are full of reflex vertices sharing x or y, collinear chains,
// cuts running into vertices and along edges, holes touching holes and the outer ring.
std::vector<Ring> cell_union_rings(const std::set<std::pair<Coord, Coord>>& cells, Coord scale) {
  std::multimap<Point, Point> edges;
  auto has = [&](Coord x, Coord y) { return cells.count({x, y}) > 0; };
  for (const auto& [x, y] : cells) {
    if (!has(x, y - 1)) edges.insert({{x, y}, {x + 1, y}});
    if (!has(x + 1, y)) edges.insert({{x + 1, y}, {x + 1, y + 1}});
    if (!has(x, y + 1)) edges.insert({{x + 1, y + 1}, {x, y + 1}});
    if (!has(x - 1, y)) edges.insert({{x, y + 1}, {x, y}});
  }
  std::vector<Ring> rings;
  while (!edges.empty()) {
    const Point start = edges.begin()->first;
    Point prev = start, at = edges.begin()->second;
    edges.erase(edges.begin());
    Ring ring{start};
    while (!(at == start)) {
      ring.push_back(at);
      auto [first, last] = edges.equal_range(at);
      auto next = first;
      for (auto it = first; it != last; ++it) {
        if (orientation(prev, at, it->second) == Sign::Positive) next = it;
      }
      prev = at;
      at = next->second;
      edges.erase(next);
    }
    for (Point& p : ring) p = {p.x * scale, p.y * scale};
    rings.push_back(std::move(ring));
  }
  std::stable_sort(rings.begin(), rings.end(),
                   [](const Ring& a, const Ring& b) { return twice_signed_area(a) > twice_signed_area(b); });
  return rings;
}

TEST(SteinerVariants, OrthogonalCellUnions) {
  std::mt19937_64 rng(20260);
  int tested = 0;
  for (int trial = 0; trial < 160; ++trial) {
    const Coord k = 4 + trial % 5;
    std::set<std::pair<Coord, Coord>> cells{{0, 0}};
    const std::size_t target = 3 + rng() % static_cast<std::uint64_t>(k * k * 2 / 3);
    while (cells.size() < target) {
      auto it = cells.begin();
      std::advance(it, static_cast<long>(rng() % cells.size()));
      const std::uint64_t d = rng() % 4;
      const std::pair<Coord, Coord> c{it->first + (d == 0) - (d == 1), it->second + (d == 2) - (d == 3)};
      if (c.first >= 0 && c.second >= 0 && c.first < k && c.second < k) cells.insert(c);
    }
    const std::vector<Ring> rings = cell_union_rings(cells, 1 + trial % 3);
    // Corner-only contacts can split the outer boundary or make a ring touch itself: not valid
    // input, skipped.
    if (rings.size() > 1 && twice_signed_area(rings[1]) > 0) continue;
    Result<PolygonWithHoles> p = PolygonWithHoles::from_rings(rings);
    if (!p.ok()) continue;
    check_all(p.value(), "cells trial " + std::to_string(trial));
    ++tested;
  }
  EXPECT_GT(tested, 130);
}

// ---- Hand-computed results ---------------------------------------------------------------------

const RatRing* find_piece(const Decomposition& d, std::vector<Point> corners) {
  std::sort(corners.begin(), corners.end());
  for (const RatRing& piece : d.pieces) {
    std::vector<Point> v;
    for (const RatPoint& p : piece) v.push_back(p.to_point());
    std::sort(v.begin(), v.end());
    if (v == corners) return &piece;
  }
  return nullptr;
}

Decomposition run_case(const std::string& name, M method) {
  for (const Case& c : hand_made_cases()) {
    if (c.name == name) return run(make(c.rings), method);
  }
  ADD_FAILURE() << "no case " << name;
  return {};
}

// The L's reflex vertex (2, 2): its up direction runs along an edge, so the vertical cut goes
// down only, to the Steiner point (2, 0).
TEST(KdDecomposition, LShapeIsCutDownFromItsReflexVertex) {
  const Decomposition d = run_case("l_shape", M::Kd);
  EXPECT_EQ(d.pieces.size(), 2u);
  EXPECT_EQ(d.metrics.chords, 1u);
  EXPECT_EQ(d.metrics.steiner_points, 1u);
  EXPECT_NE(find_piece(d, {{0, 0}, {2, 0}, {2, 4}, {0, 4}}), nullptr);
  EXPECT_NE(find_piece(d, {{2, 0}, {4, 0}, {4, 2}, {2, 2}}), nullptr);
}

// Both reflex vertices leave 4 positions on the fuller side of a vertical cut; the tie goes to
// (2, 2), cut down to (2, 0); the right part is then cut horizontally at (4, 2), to (6, 2).
TEST(KdDecomposition, UShapeAlternatesVerticalAndHorizontalCuts) {
  const Decomposition d = run_case("u_shape", M::Kd);
  EXPECT_EQ(d.pieces.size(), 3u);
  EXPECT_EQ(d.metrics.chords, 2u);
  EXPECT_NE(find_piece(d, {{0, 0}, {2, 0}, {2, 4}, {0, 4}}), nullptr);
  EXPECT_NE(find_piece(d, {{2, 0}, {6, 0}, {6, 2}, {2, 2}}), nullptr);  // (4, 2) is straight there
  EXPECT_NE(find_piece(d, {{4, 2}, {6, 2}, {6, 4}, {4, 4}}), nullptr);
  EXPECT_DOUBLE_EQ(d.metrics.chord_length, 4.0);
}

// Reflex (3, 2), (6, 2), (5, 4), (3, 4). Vertical loads 6, 8, 6, 6; the tie goes to (3, 2), whose
// cut up stops at (3, 4), where the edge up to (3, 8) continues on its line, and eliminates
// (3, 4) too. In the right part (6, 2) and (5, 4) tie for the horizontal cut; (5, 4) cuts right
// to (8, 4); below it (6, 2) cuts up to (6, 4): chords of length 2, 3 and 2.
TEST(KdDecomposition, CutThroughTwoReflexVerticesSharingX) {
  const Decomposition d = run_case("notches_sharing_x_and_y", M::Kd);
  EXPECT_EQ(d.pieces.size(), 4u);
  EXPECT_EQ(d.metrics.chords, 3u);
  EXPECT_DOUBLE_EQ(d.metrics.chord_length, 7.0);
  EXPECT_NE(find_piece(d, {{0, 0}, {3, 0}, {3, 8}, {0, 8}}), nullptr);
  EXPECT_NE(find_piece(d, {{3, 2}, {6, 2}, {6, 4}, {3, 4}}), nullptr);
  EXPECT_NE(find_piece(d, {{6, 0}, {8, 0}, {8, 4}, {6, 4}}), nullptr);
  EXPECT_NE(find_piece(d, {{5, 4}, {8, 4}, {8, 8}, {5, 8}}), nullptr);
}

// Six reflex vertices on the line x = 2. KD: down from (2, 2); left from (2, 8); up from (2, 4)
// to the reflex (2, 6); down from (2, 10) to (2, 8); left from (2, 12): five chords of length 2.
TEST(KdDecomposition, EShapeWithAllReflexVerticesOnOneLine) {
  const Decomposition d = run_case("e_shape", M::Kd);
  EXPECT_EQ(d.pieces.size(), 6u);
  EXPECT_EQ(d.metrics.chords, 5u);
  EXPECT_DOUBLE_EQ(d.metrics.chord_length, 10.0);
  EXPECT_NE(find_piece(d, {{2, 4}, {6, 4}, {6, 6}, {2, 6}}), nullptr);
  EXPECT_NE(find_piece(d, {{2, 8}, {6, 8}, {6, 10}, {2, 10}}), nullptr);
}

// The shortest eliminating chord from (2, 2) is an edge extension of length 2, not the AB chord
// of length 2 sqrt(2).
TEST(MinLengthAngleBisector, LShapeTakesTheShortestChord) {
  const Decomposition d = run_case("l_shape", M::MinLengthAngleBisector);
  EXPECT_EQ(d.metrics.chords, 1u);
  EXPECT_DOUBLE_EQ(d.metrics.chord_length, 2.0);
  EXPECT_DOUBLE_EQ(run_case("l_shape", M::AngleBisector).metrics.chord_length, 2 * std::sqrt(2.0));
}

// A slit from the top to (2, 20) in a 4 x 40 box: one chord must point down (length 20); the two
// horizontal chords to the side walls (2 + 2) cut the corner into angles of at most 180.
TEST(MinLengthAngleBisector, TwoShortChordsBeatOneLongOne) {
  const PolygonWithHoles slit = make({{{0, 0}, {4, 0}, {4, 40}, {3, 40}, {2, 20}, {1, 40}, {0, 40}}});
  const Decomposition d = run(slit, M::MinLengthAngleBisector);
  check(slit, d, M::MinLengthAngleBisector, "slit");
  EXPECT_EQ(d.metrics.chords, 2u);
  EXPECT_DOUBLE_EQ(d.metrics.chord_length, 4.0);
  EXPECT_NE(find_piece(d, {{0, 0}, {4, 0}, {4, 20}, {0, 20}}), nullptr);
  const Decomposition ab = run(slit, M::AngleBisector);
  EXPECT_EQ(ab.metrics.chords, 1u);
  EXPECT_DOUBLE_EQ(ab.metrics.chord_length, 20.0);
}

// Along the collinear chain x = 2 the chords (2, 4)-(2, 6) and (2, 8)-(2, 10) have the length (2)
// of the edge extensions but also eliminate their far end: four chords of length 2.
TEST(MinLengthAngleBisector, EShapePrefersChordsEndingAtReflexVertices) {
  const Decomposition d = run_case("e_shape", M::MinLengthAngleBisector);
  EXPECT_EQ(d.pieces.size(), 5u);
  EXPECT_DOUBLE_EQ(d.metrics.chord_length, 8.0);
  const Decomposition c = run_case("collinear_reflex_chain", M::MinLengthAngleBisector);
  EXPECT_EQ(c.metrics.chords, 2u);  // (4, 5) to (6, 5) and (2, 5) to (0, 5)
  EXPECT_DOUBLE_EQ(c.metrics.chord_length, 4.0);
}

// (5, 3) and (5, 7) see each other along x = 5, splitting both into convex angles.
TEST(EliminatorVariants, FacingNotchesShareOneChord) {
  for (M m : kEliminatorMethods) {
    const Decomposition d = run_case("facing_notches", m);
    EXPECT_EQ(d.metrics.chords, 1u) << to_string(m);
    EXPECT_EQ(d.metrics.steiner_points, 0u) << to_string(m);
  }
  // E: the eliminators (2, 4)-(2, 6) and (2, 8)-(2, 10) run along the line of the edges between
  // them; AB needs a chord per reflex vertex.
  for (M m : kEliminatorMethods) EXPECT_EQ(run_case("e_shape", m).pieces.size(), 5u) << to_string(m);
  EXPECT_EQ(run_case("e_shape", M::AngleBisector).pieces.size(), 7u);
}

// Found by a search over V-notched squares: the paper's procedures, without check (3) of
// eliminators.cpp, give 6 pieces here (improved, reflex: the eliminator (17, 3)-(3, 6) blocks
// the AB chord (17, 6)-(3, 6), which eliminates (3, 6) as well) and 8 on the second polygon
// (small side), where angle-bisector gives 5 and 7.
TEST(EliminatorVariants, NeverMorePiecesThanAngleBisectorWhereThePapersRuleWouldLose) {
  const std::vector<Ring> polygons = {
      {{20, 2}, {17, 3}, {20, 4}, {20, 5}, {17, 6}, {20, 7}, {20, 20}, {7, 20}, {6, 17}, {5, 20}, {0, 20},
       {0, 7},  {3, 6},  {0, 5},  {0, 4},  {3, 3},  {0, 2},  {0, 0},   {5, 0},  {6, 3},  {7, 0},  {20, 0}},
      {{40, 40}, {37, 40}, {36, 36}, {35, 40}, {19, 40}, {18, 36}, {17, 40}, {0, 40}, {0, 19}, {4, 18},
       {0, 17},  {0, 16},  {4, 15},  {0, 14},  {0, 7},   {4, 6},   {0, 5},   {0, 0},  {17, 0}, {18, 4},
       {19, 0},  {35, 0},  {36, 4},  {37, 0},  {40, 0},  {40, 11}, {36, 12}, {40, 13}},
  };
  const std::size_t expected_ab[] = {5, 7};
  for (std::size_t i = 0; i < polygons.size(); ++i) {
    const PolygonWithHoles p = make({polygons[i]});
    const Decomposition ab = run(p, M::AngleBisector);
    EXPECT_EQ(ab.pieces.size(), expected_ab[i]);
    for (M m : kEliminatorMethods) {
      const Decomposition d = run(p, m);
      check(p, d, m, "polygon " + std::to_string(i));
      EXPECT_EQ(d.pieces.size(), expected_ab[i]) << to_string(m) << " on polygon " << i;
    }
  }
}

// ---- Internals ------------------------------------------------------------------------------------

using decompose_detail::AbRun;
using decompose_detail::Face;
using decompose_detail::FacePosition;
using decompose_detail::InputCorners;
using decompose_detail::Segment;

std::vector<PolygonWithHoles> internal_inputs() {
  std::vector<PolygonWithHoles> out;
  for (const Case& c : hand_made_cases()) out.push_back(make(c.rings));
  for (const std::string& file : testdata::cgal_test_files()) out.push_back(make(load_cgal_test(file)));
  for (gen::Family f : gen::all_families()) {
    for (std::uint64_t seed = 1; seed <= 3; ++seed) out.push_back(make(gen::make_case(f, 6, seed, 30).rings));
  }
  return out;
}

bool same_run(const AbRun& a, const AbRun& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i].k != b[i].k || !(a[i].chord.a == b[i].chord.a) || !(a[i].chord.b == b[i].chord.b)) return false;
  }
  return true;
}

// The AB rule run face by face on the input's faces places exactly angle-bisector's chords
// (the "Phi(empty)" of eliminators.cpp's proof).
TEST(SteinerFaces, AbRunsOnTheInputFacesAreAngleBisector) {
  for (const PolygonWithHoles& p : internal_inputs()) {
    const decompose_detail::Boundary boundary = decompose_detail::make_boundary(p);
    const InputCorners corners(boundary);
    std::size_t chords = 0;
    for (const Face& f : decompose_detail::initial_faces(boundary))
      chords += decompose_detail::ab_chords(f, corners).size();
    EXPECT_EQ(chords, decompose_detail::angle_bisector(p).chords);
  }
}

// ab_run reusing the run without the placed chord gives the same chords as a fresh run, for
// every 2-reflex eliminator of the input faces.
TEST(SteinerFaces, IncrementalAbRunEqualsAFreshRun) {
  std::size_t tried = 0;
  for (const PolygonWithHoles& p : internal_inputs()) {
    const decompose_detail::Boundary boundary = decompose_detail::make_boundary(p);
    const InputCorners corners(boundary);
    for (const Face& f : decompose_detail::initial_faces(boundary)) {
      const auto order = decompose_detail::reflex_in_order(f, corners);
      const AbRun before = decompose_detail::ab_run(f, corners, order, {}, nullptr);
      for (std::size_t i = 0; i < order.size(); ++i) {
        for (std::size_t j = i + 1; j < order.size(); ++j) {
          const decompose_detail::FaceCorner cv = f.corner(order[i].first), cw = f.corner(order[j].first);
          if (cv.apex == cw.apex || !points_into(cv, cw.apex) || !splits_convex(cv, cw.apex) ||
              !points_into(cw, cv.apex) || !splits_convex(cw, cv.apex) || !clear_segment(f, cv.apex, cw.apex)) {
            continue;
          }
          const std::vector<Segment> placed{{cv.apex, cw.apex}};
          ++tried;
          EXPECT_TRUE(same_run(decompose_detail::ab_run(f, corners, order, placed, &before),
                               decompose_detail::ab_run(f, corners, order, placed, nullptr)));
        }
      }
    }
  }
  EXPECT_GT(tried, 100u);
}

}  // namespace
}  // namespace msum
