// SPDX-License-Identifier: Apache-2.0
// Shared helpers of the property tests: generated case pairs, method tables, runs, transforms.
#pragma once

#include <cstdint>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "msum/sum.hpp"
#include "support/exact_region.hpp"
#include "support/generators.hpp"

namespace msum::prop {

/// One generated operand: the case (for describe()) and its validated polygon set.
struct Operand {
  gen::Case c;
  PolygonSet set;
  bool holes = false;
  std::string note;  ///< how the set was derived from the case, e.g. " + copy shifted by (1, 2)"
};

/// Builds an operand of `family` with roughly `target_vertices` vertices (the smallest size
/// argument whose polygon has at least that many, or the family's minimum for tiny targets).
Operand operand(gen::Family family, int target_vertices, std::uint64_t seed, Coord scale = gen::kDefaultScale);
/// An operand from explicit rings (for transformed inputs), keeping `like`'s description.
Operand operand_from_rings(const Operand& like, std::vector<Ring> rings);

/// The operand as a set of two polygons: its own and a copy shifted by `shift` (which may overlap
/// it; a set is the union of its polygons).
Operand with_shifted_copy(const Operand& o, Point shift);

/// The set as exact rational polygons (for the rational-path entry points).
RatPolygonSet rat_set(const PolygonSet& set);

/// A pair of operands to sum, with a one-line description for SCOPED_TRACE.
struct CasePair {
  Operand p, q;
  std::string describe() const;  ///< "P = star(...) | Q = comb(...)"
};

/// A table of pairs over every family: for each family and seed, P of the family at
/// `p_vertices` against Q at `q_vertices`, Q's family cycling through all families (so every
/// family meets holed and hole-free partners) and Q's scale cycling through scale / 16, scale and
/// scale / 64; and P against a copy of its own family at scale / 16.
std::vector<CasePair> family_pairs(int p_vertices, int q_vertices, const std::vector<std::uint64_t>& seeds,
                                   Coord scale = gen::kDefaultScale);

/// A named sum configuration.
struct Config {
  std::string name;  ///< "p=slab(1,2) q=angle-bisector union=incremental"
  SumOptions options;
};

std::string describe(const DecompositionOptions& d);
std::string describe(UnionMethod u);
std::vector<UnionMethod> all_union_methods();
/// Every decomposition pairing that applies: greedy-convex (only when neither input has holes),
/// slab vertical and along (1,2), angle-bisector, and two mixed pairings (p != q).
std::vector<std::pair<DecompositionOptions, DecompositionOptions>> decomposition_pairs(bool p_holes, bool q_holes);
/// Every decomposition pairing with every union method (`full`), or every pairing with the
/// default union plus every union with the default decomposition (when not `full`).
std::vector<Config> configs(bool p_holes, bool q_holes, bool full);

/// Runs the pipeline; on an error or exception adds a test failure naming `what` and returns nothing.
std::optional<std::vector<RatPolygonWithHoles>> run_sum(const PolygonSet& p, const PolygonSet& q,
                                                        const SumOptions& options, const std::string& what);

/// Exact equality of two canonical results (operator==); on a mismatch adds a failure that says
/// whether the point sets differ (compare_regions, first differing boundary segments) or only
/// their canonical form.
void expect_same(const std::vector<RatPolygonWithHoles>& a, const std::vector<RatPolygonWithHoles>& b,
                 const std::string& name_a, const std::string& name_b);

/// Pairs whose P is a two-polygon set (family_pairs with P doubled: a far copy, so the sum has
/// several components, alternating with an overlapping copy).
std::vector<CasePair> multi_polygon_pairs(int p_vertices, int q_vertices, const std::vector<std::uint64_t>& seeds);

// ---- Transforms -------------------------------------------------------------------------------

enum class Motion { Translate, Rotate90, Mirror };

/// Applies a motion to grid rings (translation by t, (x,y) -> (-y,x), or (x,y) -> (-x,y)).
std::vector<Ring> move_rings(const std::vector<Ring>& rings, Motion m, Point t = {0, 0});
/// The same motion on a canonical result, canonicalized again (a mirror reverses orientation;
/// canonicalize re-orients the rings).
std::vector<RatPolygonWithHoles> move_result(std::vector<RatPolygonWithHoles> polygons, Motion m, Point t = {0, 0});

// ---- Convex helpers ---------------------------------------------------------------------------

/// Strictly convex hull (counter-clockwise, from the lexicographically smallest vertex) of exact
/// points, by monotone chain; the test's own oracle.
RatRing convex_hull(std::vector<RatPoint> points);
/// A random convex grid polygon: the hull of `n` random points in [-range, range]^2, plus (when
/// `with_collinear`) an extra vertex at the midpoint of an edge whose midpoint is a lattice point.
Ring random_convex_ring(std::mt19937_64& rng, int n, Coord range, bool with_collinear);

// ---- Point sampling ---------------------------------------------------------------------------

oracle::QPoint to_q(const RatPoint& p);

/// Probe points for a result: some of its vertices, midpoints of its edges, points just off those
/// midpoints on both sides, and random rational points in its bounding box (slightly enlarged).
std::vector<oracle::QPoint> probe_points(const std::vector<RatPolygonWithHoles>& result, int count,
                                         std::uint64_t seed);

}  // namespace msum::prop
