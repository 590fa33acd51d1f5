// SPDX-License-Identifier: Apache-2.0
// Property: every decomposition method cuts every test polygon into convex pieces that tile it exactly.
//
// Inputs: CGAL's test polygons (tests/data/cgal/test, decimals scaled onto the grid by the io
// module), the countries (tests/data/countries; Chile's zero-width spikes are cut off first), the
// seeded generator families (with and without holes, collinear comb, touching holes), degenerate
// hand-made polygons (collinear reflex chains, reflex vertices sharing x or y, chords ending at
// vertices, holes aligned with reflex vertices), polyomino outlines (with holes) and polygons grown
// on small grids, and small seeded polygons of the exhaustive oracle. MSUM_DECOMPOSE_STRESS=k
// multiplies the seeded inputs for long local runs.
//
// Checks, all exact (GMP rationals, written here without the decompose module's code): every piece
// is simple, convex and counter-clockwise (distinct vertices, positive area, every vertex on or
// left of every edge line); pieces are pairwise interior-disjoint (a separating edge line, which
// exists for convex polygons with disjoint interiors); every piece lies in the polygon (vertices in
// the closed polygon, no boundary edge meets the piece's interior, an interior point inside);
// the piece areas add up exactly to the polygon's area (with the above: they cover it). Metrics:
// pieces, reflex vertices, max piece size, and degree_squares / max_degree against a recount of
// distinct edge directions at every vertex of the decomposition graph. Guarantees on polygons
// without holes: angle-bisector <= r + 1 and slab <= 2r + 1 pieces; hertel-mehlhorn <= 2r + 1 (each
// kept diagonal is essential at a reflex end, at most two per reflex vertex) and <= 4 x the
// exhaustive optimum on small ones; improved/reflex/small-side angle-bisector <= r + 1 (one chord
// per reflex vertex) and <= angle-bisector's count (the paper's claim, Section 5.3); kd,
// angle-bisector-kd and min-length-angle-bisector <= 2r + 1 (a line through a reflex vertex
// eliminates it; at most two chords each). No Steiner point from a vertex-only method (every
// piece vertex an input vertex); the triangulations give triangles; `none` gives the polygon
// itself on convex input and Unsupported otherwise. The dynamic programs (min-*, mixed) get inputs of at most 100 vertices (CI time).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <iostream>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "msum/decompose.hpp"
#include "msum/io.hpp"
#include "property/property_support.hpp"
#include "support/exact_partition.hpp"
#include "support/exact_region.hpp"
#include "support/exhaustive_decompositions.hpp"
#include "support/generators.hpp"
#include "support/test_polygons.hpp"

namespace msum {
namespace {

using oracle::QPoint;
using testdata::reflex_count;
using QRing = std::vector<QPoint>;

// ---- Inputs -----------------------------------------------------------------------------------

struct Input {
  std::string name;
  PolygonWithHoles polygon;
};

std::string rings_text(const PolygonWithHoles& p) {
  std::string s = exhaustive::ring_to_string(p.outer().vertices());
  for (const Polygon& h : p.holes()) s += " hole " + exhaustive::ring_to_string(h.vertices());
  return s;
}

std::optional<PolygonWithHoles> polygon_of(const std::vector<Ring>& rings) {
  Result<PolygonWithHoles> p = PolygonWithHoles::from_rings(rings);
  if (!p.ok()) {
    ADD_FAILURE() << "test input invalid: " << p.error().describe();
    return std::nullopt;
  }
  return p.value();
}

// Drops a vertex whose two neighbours coincide (the tip of a zero-width spike) together with the
// repeated neighbour, until none is left.
void cut_spikes(RatRing& ring) {
  bool changed = true;
  while (changed && ring.size() >= 3) {
    changed = false;
    for (std::size_t i = 0; i < ring.size() && ring.size() >= 3; ++i) {
      const std::size_t n = ring.size();
      if (ring[(i + n - 1) % n] == ring[(i + 1) % n]) {
        const std::size_t after = (i + 1) % n;
        ring.erase(ring.begin() + static_cast<std::ptrdiff_t>(std::max(i, after)));
        ring.erase(ring.begin() + static_cast<std::ptrdiff_t>(std::min(i, after)));
        changed = true;
      }
    }
  }
}

// Every polygon of a file, scaled onto the grid; components the io module rejects even after
// cutting spikes are left out (counted in `dropped`).
std::vector<Input> load_file(const std::string& path, const std::string& label, std::size_t* dropped = nullptr) {
  std::vector<Input> out;
  Result<ParsedInput> in = parse_polygon_file(path);
  if (!in.ok()) {
    ADD_FAILURE() << path << ": " << in.error().describe();
    return out;
  }
  ParsedInput parsed = in.value();
  for (auto& polygon : parsed.polygons) {
    for (RatRing& ring : polygon) cut_spikes(ring);
  }
  Result<GridMapping> grid = choose_grid({&parsed}, {});
  if (!grid.ok()) {
    ADD_FAILURE() << path << ": " << grid.error().describe();
    return out;
  }
  for (std::size_t k = 0; k < parsed.polygons.size(); ++k) {
    ParsedInput one{parsed.file, {parsed.polygons[k]}, parsed.format, {}, {}};
    Result<PolygonSet> set = to_polygon_set(one, grid.value());
    if (!set.ok()) {
      if (dropped) ++*dropped;
      continue;
    }
    for (const PolygonWithHoles& p : set.value().polygons()) {
      out.push_back({label + (parsed.polygons.size() > 1 ? "#" + std::to_string(k) : ""), p});
    }
  }
  return out;
}

std::vector<Input> cgal_inputs() {
  std::vector<Input> out;
  for (const std::string& f : testdata::cgal_test_files()) {
    std::vector<Input> got = load_file(std::string(MSUM_TEST_DATA) + "/cgal/test/" + f, "cgal/" + f);
    EXPECT_FALSE(got.empty()) << f;
    out.insert(out.end(), got.begin(), got.end());
  }
  return out;
}

std::vector<Input> country_inputs() {
  std::vector<Input> out;
  std::size_t dropped = 0;
  for (const char* f : {"ISR.geojson", "CHL.geojson"}) {
    std::vector<Input> got =
        load_file(std::string(MSUM_TEST_DATA) + "/countries/" + f, std::string("countries/") + f, &dropped);
    EXPECT_FALSE(got.empty()) << f;
    out.insert(out.end(), got.begin(), got.end());
  }
  EXPECT_LE(dropped, 2u) << "country components the io module rejects after cutting spikes";
  return out;
}

std::vector<Input> generated_inputs() {
  std::vector<Input> out;
  for (gen::Family f : gen::all_families()) {
    for (int target : {10, 36, 90}) {
      for (std::uint64_t seed : {1u, 2u}) {
        const prop::Operand o = prop::operand(f, target, seed + 40 * static_cast<std::uint64_t>(target));
        for (const PolygonWithHoles& p : o.set.polygons()) out.push_back({o.c.describe(), p});
      }
    }
  }
  return out;
}

Ring rotate90(Ring r) {
  for (Point& p : r) p = {-p.y, p.x};
  return r;
}

std::vector<Input> hand_made_inputs() {
  std::vector<std::pair<std::string, std::vector<Ring>>> cases = {
      {"triangle", {{{0, 0}, {7, 1}, {3, 5}}}},
      {"convex_collinear", {{{0, 0}, {2, 0}, {4, 0}, {4, 4}, {2, 4}, {0, 4}}}},
      {"l_shape", {{{0, 0}, {4, 0}, {4, 2}, {2, 2}, {2, 4}, {0, 4}}}},
      // Reflex corners (12,2) (9,2) (8,2) (5,2) (4,2) (1,2) all on y = 2, with straight vertices
      // on the spine top and the bottom; tooth tops level at y = 6.
      {"level_comb_collinear_reflex",
       {{{0, 0}, {3, 0}, {6, 0}, {13, 0}, {13, 6}, {12, 6}, {12, 2}, {10, 2}, {9, 2}, {9, 6}, {8, 6}, {8, 2},
         {5, 2}, {5, 6}, {4, 6}, {4, 2}, {1, 2}, {1, 6}, {0, 6}}}},
      // Teeth up and down at the same x: each reflex corner sees another exactly above or below.
      {"double_comb_shared_x",
       {{{0, 0}, {1, 0}, {1, -3}, {2, -3}, {2, 0}, {4, 0}, {4, -3}, {5, -3}, {5, 0}, {7, 0}, {7, -3}, {8, -3},
         {8, 0}, {9, 0}, {9, 4}, {8, 4}, {8, 7}, {7, 7}, {7, 4}, {5, 4}, {5, 7}, {4, 7}, {4, 4}, {2, 4},
         {2, 7}, {1, 7}, {1, 4}, {0, 4}}}},
      // A sawtooth whose reflex tips all lie on x = 3: vertical chords run tip to tip.
      {"sawtooth_tips_on_a_vertical",
       {{{0, 0}, {10, 0}, {10, 10}, {0, 10}, {3, 9}, {0, 8}, {3, 7}, {0, 6}, {3, 5}, {0, 4}, {3, 3}, {0, 2},
         {3, 1}}}},
      // Reflex corners on the line x + y = 6 (a staircase), and on a line with straight vertices.
      {"staircase_collinear_reflex",
       {{{0, 0}, {6, 0}, {6, 1}, {5, 1}, {5, 2}, {4, 2}, {4, 3}, {3, 3}, {3, 4}, {2, 4}, {2, 5}, {1, 5}, {1, 6},
         {0, 6}, {0, 3}}}},
      {"plus_shape", {{{2, 0}, {4, 0}, {4, 2}, {6, 2}, {6, 4}, {4, 4}, {4, 6}, {2, 6}, {2, 4}, {0, 4}, {0, 2}, {2, 2}}}},
      // Many reflex corners sharing y (the median reflex vertex is not unique for KD).
      {"notches_same_height",
       {{{0, 0}, {20, 0}, {20, 10}, {18, 10}, {17, 6}, {16, 10}, {14, 10}, {13, 6}, {12, 10}, {10, 10}, {9, 6},
         {8, 10}, {6, 10}, {5, 6}, {4, 10}, {2, 10}, {1, 6}, {0, 10}}}},
      // Two reflex vertices facing each other on one vertical line, and one on a horizontal.
      {"facing_notches", {{{0, 0}, {4, 0}, {5, 3}, {6, 0}, {10, 0}, {10, 10}, {6, 10}, {5, 7}, {4, 10}, {0, 10}}}},
      // A spiral: every reflex corner shares a coordinate with another.
      {"spiral",
       {{{0, 0}, {10, 0}, {10, 10}, {2, 10}, {2, 4}, {6, 4}, {6, 6}, {4, 6}, {4, 8}, {8, 8}, {8, 2}, {0, 2}}}},
      // A notch above a hole whose corners share x with the notch's reflex corners.
      {"hole_below_notch",
       {{{0, 0}, {12, 0}, {12, 8}, {8, 8}, {8, 5}, {4, 5}, {4, 8}, {0, 8}}, {{4, 1}, {4, 3}, {8, 3}, {8, 1}}}},
      // Three holes on a grid: chords from one hole end exactly at corners of the next.
      {"holes_on_a_grid",
       {{{0, 0}, {10, 0}, {10, 10}, {0, 10}},
        {{2, 2}, {2, 4}, {4, 4}, {4, 2}},
        {{6, 2}, {6, 4}, {8, 4}, {8, 2}},
        {{2, 6}, {2, 8}, {4, 8}, {4, 6}}}},
      // A hole with straight vertices, touching nothing; another touching the outer ring.
      {"holes_collinear_and_touching",
       {{{0, 0}, {12, 0}, {12, 9}, {0, 9}},
        {{2, 2}, {2, 3}, {2, 4}, {3, 4}, {4, 4}, {4, 2}},
        {{12, 4}, {8, 3}, {8, 6}}}},
      // A star with straight vertices on its spikes.
      {"star_collinear", {{{0, -6}, {1, -1}, {6, 0}, {3, 0}, {1, 1}, {0, 6}, {0, 3}, {-1, 1}, {-6, 0}, {-1, -1}}}},
  };
  cases.push_back({"double_comb_shared_y", {rotate90(cases[4].second[0])}});
  cases.push_back({"sawtooth_tips_on_a_horizontal", {rotate90(cases[5].second[0])}});
  std::vector<Input> out;
  for (auto& [name, rings] : cases) {
    if (std::optional<PolygonWithHoles> p = polygon_of(rings)) out.push_back({name, *p});
  }
  return out;
}

std::vector<Input> small_inputs() {
  std::vector<Input> out;
  for (const exhaustive::SmallPolygon& s : exhaustive::small_polygons(60, 314)) {
    if (std::optional<PolygonWithHoles> p = polygon_of({s.ring})) out.push_back({"small/" + s.name, *p});
  }
  return out;
}

// Orthogonal polygons (polyomino outlines, some with holes) and polygons grown on small grids:
// reflex vertices sharing coordinates, collinear runs. `scale` multiplies the count and sizes
// (MSUM_DECOMPOSE_STRESS).
std::vector<Input> grid_inputs(std::size_t scale) {
  std::vector<Input> out;
  for (std::uint64_t seed = 1; seed <= 6 * scale; ++seed) {
    const std::size_t cells = 12 + 7 * (seed % (4 * scale));
    Result<PolygonWithHoles> p =
        PolygonWithHoles::from_rings(exhaustive::polyomino_rings(cells, seed, 1 + static_cast<Coord>(seed % 3)));
    if (p.ok()) out.push_back({"grid/polyomino(cells=" + std::to_string(cells) + ", seed=" + std::to_string(seed) + ")", p.value()});
  }
  std::size_t perforated = 0;
  for (std::uint64_t seed = 1; perforated < 8 * scale && seed < 1000 * scale; ++seed) {
    const Coord w = 6 + static_cast<Coord>(seed % 5), h = 5 + static_cast<Coord>(seed % 4);
    const std::size_t removed = 3 + seed % 8;
    Result<PolygonWithHoles> p = PolygonWithHoles::from_rings(exhaustive::perforated_rings(w, h, removed, seed, 2));
    if (!p.ok()) continue;
    ++perforated;
    out.push_back({"grid/perforated(" + std::to_string(w) + "x" + std::to_string(h) + ", removed=" + std::to_string(removed) +
                       ", seed=" + std::to_string(seed) + ")",
                   p.value()});
  }
  for (std::uint64_t seed = 1; seed <= 6 * scale; ++seed) {
    const std::size_t n = 20 + 10 * (seed % (5 * scale));
    const Coord grid = 10 + 4 * static_cast<Coord>(seed % 4);
    const Ring ring = exhaustive::grown_ring(n, grid, seed);
    Result<PolygonWithHoles> p = PolygonWithHoles::from_rings({ring});
    if (p.ok()) {
      out.push_back({"grid/grown(n=" + std::to_string(n) + ", grid=" + std::to_string(grid) + ", seed=" + std::to_string(seed) + ")",
                     p.value()});
    }
  }
  return out;
}

// MSUM_DECOMPOSE_STRESS=k (k > 1) multiplies the seeded inputs for a long local run.
std::size_t stress_factor() {
  const char* v = std::getenv("MSUM_DECOMPOSE_STRESS");
  const long k = v ? std::atol(v) : 1;
  return k > 1 ? static_cast<std::size_t>(k) : 1;
}

std::vector<Input> stress_inputs(std::size_t k) {
  std::vector<Input> out;
  if (k <= 1) return out;
  for (std::uint64_t seed = 100; seed < 100 + k; ++seed) {
    for (gen::Family f : gen::all_families()) {
      for (int target : {8, 20, 50}) {
        const prop::Operand o = prop::operand(f, target, seed * 7 + static_cast<std::uint64_t>(target));
        for (const PolygonWithHoles& p : o.set.polygons()) out.push_back({"stress/" + o.c.describe(), p});
      }
    }
  }
  for (const exhaustive::SmallPolygon& s : exhaustive::small_polygons(100 * k, 2718, 16)) {
    if (std::optional<PolygonWithHoles> p = polygon_of({s.ring})) out.push_back({"stress/small/" + s.name, *p});
  }
  return out;
}

const std::vector<Input>& all_inputs() {
  static const std::vector<Input> inputs = [] {
    std::vector<Input> all;
    const std::size_t k = stress_factor();
    for (auto part : {hand_made_inputs(), small_inputs(), cgal_inputs(), country_inputs(), generated_inputs(),
                      grid_inputs(k), stress_inputs(k)}) {
      all.insert(all.end(), part.begin(), part.end());
    }
    return all;
  }();
  return inputs;
}

// ---- The check --------------------------------------------------------------------------------

using M = DecompositionMethod;

bool is_dynamic_program(M m) {
  return m == M::MinConvex || m == M::MinDegreeSquaresConvex || m == M::MinLengthConvex || m == M::Mixed ||
         m == M::MinMaxDegreeTriangulation || m == M::MinDegreeSquaresTriangulation;
}

bool is_triangulation(M m) {
  return m == M::NaiveTriangulation || m == M::MinMaxDegreeTriangulation || m == M::MinDegreeSquaresTriangulation;
}

std::optional<std::size_t> pieces_of(const PolygonWithHoles& polygon, M m) {
  DecompositionOptions o;
  o.method = m;
  Result<Decomposition> d = decompose(polygon, o);
  if (!d.ok()) return std::nullopt;
  return d.value().pieces.size();
}

// Every defect found in one decomposition (empty: all good).
std::vector<std::string> defects(const PolygonWithHoles& polygon, const Decomposition& d, M method) {
  std::vector<std::string> bad = oracle::partition_defects(polygon, d.pieces);
  auto fail = [&](std::string s) { bad.push_back(std::move(s)); };
  if (!bad.empty()) return bad;
  const oracle::QRegion region = oracle::region_of(polygon);
  std::vector<QRing> pieces;
  std::size_t max_size = 0;
  for (const ConvexPiece& piece : d.pieces) {
    QRing r;
    for (const RatPoint& p : piece) r.push_back({p.x(), p.y()});
    max_size = std::max(max_size, r.size());
    pieces.push_back(std::move(r));
  }
  // Metrics.
  const std::size_t r = reflex_count(polygon);
  if (d.metrics.pieces != pieces.size()) fail("metrics.pieces " + std::to_string(d.metrics.pieces));
  if (d.metrics.reflex_vertices != r) fail("metrics.reflex_vertices " + std::to_string(d.metrics.reflex_vertices));
  if (d.metrics.max_piece_size != max_size) fail("metrics.max_piece_size " + std::to_string(d.metrics.max_piece_size));
  const auto [squares, max_degree] = oracle::degree_recount(polygon, d.pieces);
  if (d.metrics.degree_squares != squares) {
    fail("metrics.degree_squares " + std::to_string(d.metrics.degree_squares) + ", recount " + std::to_string(squares));
  }
  if (d.metrics.max_degree != max_degree) {
    fail("metrics.max_degree " + std::to_string(d.metrics.max_degree) + ", recount " + std::to_string(max_degree));
  }
  // Vertex-only: every piece vertex is an input vertex.
  if (is_vertex_only(method)) {
    std::vector<QPoint> input;
    for (const QRing& ring : region) input.insert(input.end(), ring.begin(), ring.end());
    std::sort(input.begin(), input.end());
    for (const QRing& piece : pieces) {
      for (const QPoint& p : piece) {
        if (!std::binary_search(input.begin(), input.end(), p)) fail("Steiner point " + oracle::to_string(p) + " from a vertex-only method");
      }
    }
    if (d.metrics.steiner_points != 0) fail("metrics.steiner_points " + std::to_string(d.metrics.steiner_points));
  }
  const bool convex_input = r == 0 && !polygon.has_holes();
  if (is_triangulation(method) && !convex_input) {
    for (std::size_t i = 0; i < pieces.size(); ++i) {
      if (pieces[i].size() != 3) fail("triangulation piece " + std::to_string(i) + " has " + std::to_string(pieces[i].size()) + " corners");
    }
  }
  // Piece-count guarantees.
  const std::size_t k = pieces.size();
  if (!polygon.has_holes()) {
    if (method == M::AngleBisector && k > r + 1) fail("angle-bisector: " + std::to_string(k) + " pieces > r + 1 = " + std::to_string(r + 1));
    if (method == M::Slab && k > 2 * r + 1) fail("slab: " + std::to_string(k) + " pieces > 2r + 1 = " + std::to_string(2 * r + 1));
    if (method == M::HertelMehlhorn && k > 2 * r + 1) {
      fail("hertel-mehlhorn: " + std::to_string(k) + " pieces > 2r + 1 = " + std::to_string(2 * r + 1));
    }
    if (method == M::HertelMehlhorn && polygon.outer().size() <= 12) {
      const exhaustive::ExhaustiveDecompositions e(polygon.outer().vertices());
      const std::size_t optimum = e.minima().min_pieces;
      if (k > 4 * optimum) fail("hertel-mehlhorn: " + std::to_string(k) + " pieces > 4 x optimum " + std::to_string(optimum));
    }
    // One chord per reflex vertex (an eliminator of one or two, or the AB chord): r + 1. At most
    // two per reflex vertex (a KD line through it, or the shortest one or two eliminators): 2r + 1.
    const bool one_chord = method == M::ImprovedAngleBisector || method == M::ReflexAngleBisector ||
                           method == M::SmallSideAngleBisector;
    const bool two_chords = method == M::Kd || method == M::AngleBisectorKd || method == M::MinLengthAngleBisector;
    if (one_chord && k > r + 1) fail(std::string(to_string(method)) + ": " + std::to_string(k) + " pieces > r + 1 = " + std::to_string(r + 1));
    if (two_chords && k > 2 * r + 1) {
      fail(std::string(to_string(method)) + ": " + std::to_string(k) + " pieces > 2r + 1 = " + std::to_string(2 * r + 1));
    }
    if (one_chord) {
      const std::optional<std::size_t> ab = pieces_of(polygon, M::AngleBisector);
      if (ab && k > *ab) fail(std::string(to_string(method)) + ": " + std::to_string(k) + " pieces > angle-bisector's " + std::to_string(*ab));
    }
  }
  return bad;
}

// ---- Tests ------------------------------------------------------------------------------------

class DecompositionCover : public ::testing::TestWithParam<M> {};

TEST_P(DecompositionCover, PiecesTileEveryTestPolygonExactly) {
  const M method = GetParam();
  std::size_t tried = 0, failed = 0;
  for (const Input& input : all_inputs()) {
    if (is_dynamic_program(method) && input.polygon.vertex_count() > 100) continue;
    ++tried;
    DecompositionOptions options;
    options.method = method;
    std::vector<std::string> bad;
    try {
      Result<Decomposition> d = decompose(input.polygon, options);
      if (!d.ok()) {
        bad.push_back("error: " + d.error().describe());
      } else {
        bad = defects(input.polygon, d.value(), method);
      }
    } catch (const std::exception& e) {
      bad.push_back(std::string("threw: ") + e.what());
    }
    if (bad.empty()) continue;
    if (++failed <= 8) {
      std::string text = std::string(to_string(method)) + " on " + input.name + ":";
      for (std::size_t i = 0; i < bad.size() && i < 4; ++i) text += "\n  " + bad[i];
      if (input.polygon.vertex_count() <= 40) text += "\n  rings " + rings_text(input.polygon);
      ADD_FAILURE() << text;
    }
  }
  EXPECT_EQ(failed, 0u) << to_string(method) << " failed on " << failed << " of " << tried << " inputs";
  EXPECT_GT(tried, 100u);
}

std::vector<M> every_method() {
  return {M::NaiveTriangulation, M::MinMaxDegreeTriangulation, M::MinDegreeSquaresTriangulation, M::GreedyConvex,
          M::HertelMehlhorn,     M::MinConvex,                 M::MinDegreeSquaresConvex,        M::MinLengthConvex,
          M::Slab,               M::AngleBisector,             M::Kd,                            M::MinLengthAngleBisector,
          M::AngleBisectorKd,    M::ImprovedAngleBisector,     M::ReflexAngleBisector,           M::SmallSideAngleBisector,
          M::Mixed};
}

std::string method_name(const ::testing::TestParamInfo<M>& info) {
  std::string s(to_string(info.param));
  std::replace(s.begin(), s.end(), '-', '_');
  return s;
}

INSTANTIATE_TEST_SUITE_P(EveryMethod, DecompositionCover, ::testing::ValuesIn(every_method()), method_name);

TEST(DecompositionCoverMethodList, EveryListedMethodIsCovered) {
  const std::vector<M> mine = every_method();
  for (M m : all_decomposition_methods()) {
    EXPECT_NE(std::find(mine.begin(), mine.end(), m), mine.end()) << to_string(m) << " is listed but not tested here";
  }
}

TEST(DecompositionCoverNone, ConvexInputIsOnePieceOtherwiseUnsupported) {
  std::size_t convex = 0, other = 0;
  for (const Input& input : all_inputs()) {
    SCOPED_TRACE(input.name);
    DecompositionOptions options;
    options.method = M::None;
    Result<Decomposition> d = decompose(input.polygon, options);
    if (reflex_count(input.polygon) == 0 && !input.polygon.has_holes()) {
      ++convex;
      ASSERT_TRUE(d.ok()) << d.error().describe();
      ASSERT_EQ(d.value().pieces.size(), 1u);
      EXPECT_EQ(d.value().pieces[0], without_straight_vertices(to_rat_ring(input.polygon.outer().vertices())));
      EXPECT_TRUE(defects(input.polygon, d.value(), M::None).empty());
    } else {
      ++other;
      ASSERT_FALSE(d.ok());
      EXPECT_EQ(d.error().code, ErrorCode::Unsupported);
    }
  }
  EXPECT_GE(convex, 5u);
  EXPECT_GE(other, 100u);
}

TEST(DecompositionCoverInputs, EveryGroupIsThere) {
  std::map<std::string, std::size_t> groups;
  std::size_t holes = 0, vertices = 0, largest = 0;
  for (const Input& input : all_inputs()) {
    const std::string name = input.name.substr(0, input.name.find_first_of("/("));
    ++groups[name];
    holes += input.polygon.has_holes();
    vertices += input.polygon.vertex_count();
    largest = std::max(largest, input.polygon.vertex_count());
  }
  std::string summary;
  for (const auto& [name, count] : groups) summary += name + ": " + std::to_string(count) + "  ";
  std::cout << "[ inputs   ] " << all_inputs().size() << " polygons, " << holes << " with holes, " << vertices
            << " vertices, largest " << largest << "; " << summary << "\n";
  EXPECT_EQ(groups["cgal"], 21u);
  EXPECT_GE(groups["countries"], 60u);  // Israel and Chile's mainland and islands
  EXPECT_EQ(groups["small"], 60u);
  EXPECT_GE(groups["grid"], 12u);
  EXPECT_GE(holes, 30u);
  EXPECT_GE(largest, 500u);
}

// The checks themselves: they must reject overlapping, non-convex, missing and outside pieces.
TEST(DecompositionCoverChecks, RejectBadDecompositions) {
  const PolygonWithHoles l = PolygonWithHoles::from_rings({{{0, 0}, {4, 0}, {4, 2}, {2, 2}, {2, 4}, {0, 4}}}).take();
  auto rat = [](Ring r) { return to_rat_ring(r); };
  Decomposition good;
  good.pieces = {rat({{0, 0}, {4, 0}, {4, 2}, {2, 2}}), rat({{0, 0}, {2, 2}, {2, 4}, {0, 4}})};
  good.metrics.pieces = 2;
  good.metrics.reflex_vertices = 1;
  good.metrics.max_piece_size = 4;
  good.metrics.degree_squares = 3 * 3 + 3 * 3 + 4 * 4;  // (0,0) and (2,2) have degree 3
  good.metrics.max_degree = 3;
  EXPECT_TRUE(defects(l, good, M::GreedyConvex).empty());

  Decomposition overlap = good;
  overlap.pieces = {rat({{0, 0}, {4, 0}, {4, 2}, {0, 2}}), rat({{0, 0}, {2, 0}, {2, 4}, {0, 4}})};
  EXPECT_FALSE(defects(l, overlap, M::Slab).empty());
  Decomposition missing = good;
  missing.pieces.pop_back();
  EXPECT_FALSE(defects(l, missing, M::Slab).empty());
  Decomposition outside = good;
  outside.pieces = {rat({{0, 0}, {4, 0}, {4, 4}, {0, 4}})};
  EXPECT_FALSE(defects(l, outside, M::Slab).empty());
  Decomposition clockwise = good;
  std::reverse(clockwise.pieces[0].begin(), clockwise.pieces[0].end());
  EXPECT_FALSE(defects(l, clockwise, M::Slab).empty());
  Decomposition wrong_degree = good;
  wrong_degree.metrics.degree_squares += 1;
  EXPECT_FALSE(defects(l, wrong_degree, M::GreedyConvex).empty());
  // Cut at the Steiner point (2, 0): fine for slab, a defect for a vertex-only method.
  Decomposition steiner = good;
  steiner.pieces = {rat({{0, 0}, {2, 0}, {2, 4}, {0, 4}}), rat({{2, 0}, {4, 0}, {4, 2}, {2, 2}})};
  const auto [sq, mx] = oracle::degree_recount(l, steiner.pieces);
  EXPECT_EQ(sq, 9u + 9u + 4u * 5u);  // (2,0) and (2,2) degree 3; (0,0) (4,0) (4,2) (2,4) (0,4) degree 2
  EXPECT_EQ(mx, 3u);
  steiner.metrics.degree_squares = sq;
  steiner.metrics.max_degree = mx;
  steiner.metrics.steiner_points = 1;
  EXPECT_TRUE(defects(l, steiner, M::Slab).empty());
  EXPECT_FALSE(defects(l, steiner, M::GreedyConvex).empty());
}

}  // namespace
}  // namespace msum
