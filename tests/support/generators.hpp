// SPDX-License-Identifier: Apache-2.0
// Seeded, platform-independent generators of the paper's polygon families and degenerate inputs.
//
// Every generator is a pure function of its arguments: it draws from std::mt19937_64 seeded with
// the explicit `seed` (never std::random_device), maps the raw 64-bit words to ranges with its own
// rejection sampler (std::uniform_int_distribution differs between standard libraries) and uses
// integer arithmetic only (points on a circle come from the rational parametrisation
// ((1 - t^2), 2t) / (1 + t^2), rounded by integer division), so the same call gives the same
// polygon on every platform.
//
// Each result is a list of rings, outer counter-clockwise first, then holes clockwise, that
// PolygonWithHoles::from_rings accepts: a generator validates its output with from_rings and,
// when rounding made it invalid, tries seed + 1, seed + 2, ... and reports the seed it used.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "msum/polygon.hpp"

namespace msum::gen {

/// Default half-extent of generated polygons: coordinates stay well inside |c| < 10^4.
inline constexpr Coord kDefaultScale = 5000;
/// Half-extent of the large-range variant: coordinates near 2^30 (inputs admit |c| < 2^31).
inline constexpr Coord kLargeScale = (Coord{1} << 30) - 1;

/// Star with `n_spikes` spikes (2 n_spikes vertices): alternating outer and inner radius with
/// random jitter in angle and radius, centred at the origin, radius about `scale`.
std::vector<Ring> star(int n_spikes, std::uint64_t seed, Coord scale = kDefaultScale,
                       std::uint64_t* seed_used = nullptr);

/// Comb: a horizontal spine with `teeth` vertical teeth of random width, gap and height
/// (4 teeth vertices, axis-parallel edges), scaled to about `scale`.
std::vector<Ring> comb(int teeth, std::uint64_t seed, Coord scale = kDefaultScale,
                       std::uint64_t* seed_used = nullptr);

/// Fork: a comb whose teeth end in two prongs of random widths and lengths (8 teeth vertices).
std::vector<Ring> fork(int teeth, std::uint64_t seed, Coord scale = kDefaultScale,
                       std::uint64_t* seed_used = nullptr);

/// Knife: a handle and a long thin blade whose upper edge is serrated with `serrations` teeth of
/// random depth (2 serrations + 6 vertices).
std::vector<Ring> knife(int serrations, std::uint64_t seed, Coord scale = kDefaultScale,
                        std::uint64_t* seed_used = nullptr);

/// Random simple polygon with n vertices: distinct random angles in sorted order with random
/// radii in [scale / 10, scale] (star-shaped around the origin).
std::vector<Ring> random_simple(int n, std::uint64_t seed, Coord scale = kDefaultScale,
                                std::uint64_t* seed_used = nullptr);

/// A polygon with exactly n vertices of which exactly r are reflex (1 <= r <= n / 3): n evenly
/// spaced angles with small jitter, radius `scale` except at r evenly spread notches pulled in to
/// a random radius in [scale / 2, 4 scale / 5] (deep: each notch sees little), or with `shallow`
/// in [0.97, 0.995] scale (closer to the neighbours' chord for small n): nearly every pair with a
/// reflex end is a diagonal, the hard case for the dynamic programs. For timing decompositions against n and r.
std::vector<Ring> notched(int n, int r, std::uint64_t seed, bool shallow = false, Coord scale = Coord{1} << 22,
                          std::uint64_t* seed_used = nullptr);

/// Outer ring with `n_holes` disjoint holes: one small random convex polygon (3 to 8 vertices)
/// in each cell of a square grid, never touching each other or the outer ring. The outer ring is
/// a rectangle, or a star around the grid when `star_outer`.
std::vector<Ring> polygon_with_holes(int n_holes, std::uint64_t seed, bool star_outer = false,
                                     Coord scale = kDefaultScale, std::uint64_t* seed_used = nullptr);

/// Degenerate: a comb whose teeth all have the same height (their tops are collinear, as are the
/// spine pieces between them) with extra collinear vertices inserted on long edges.
std::vector<Ring> collinear_comb(int teeth, std::uint64_t seed, Coord scale = kDefaultScale,
                                 std::uint64_t* seed_used = nullptr);

/// Degenerate: a rectangle with holes that touch the outer ring at a vertex (a hole corner at an
/// outer corner, and a hole vertex in the middle of an outer edge) and two holes that touch each
/// other at a vertex; `n_holes` >= 4 adds free holes in further cells.
std::vector<Ring> touching_holes(int n_holes, std::uint64_t seed, Coord scale = kDefaultScale,
                                 std::uint64_t* seed_used = nullptr);

/// The families above, for tables of generated cases.
enum class Family { Star, Comb, Fork, Knife, RandomSimple, Holes, StarHoles, CollinearComb, TouchingHoles };

std::vector<Family> all_families();
/// "star", "comb", "fork", "knife", "random", "holes", "star-holes", "collinear-comb", "touching-holes".
std::string to_string(Family family);
/// True when the family's polygons have holes.
bool has_holes(Family family);
/// Calls the generator of `family` with `size` as its count argument.
std::vector<Ring> generate(Family family, int size, std::uint64_t seed, Coord scale = kDefaultScale,
                           std::uint64_t* seed_used = nullptr);

/// The convex hull of the points, counter-clockwise, without collinear vertices (Andrew's monotone
/// chain, written here to generate and check test polygons); fewer than 3 distinct points are
/// returned as they are, sorted.
Ring convex_hull(std::vector<Point> points);
RatRing convex_hull(std::vector<RatPoint> points);

/// Total vertex count of a list of rings.
std::size_t vertex_count(const std::vector<Ring>& rings);
/// Validates with PolygonWithHoles::from_rings and wraps the polygon in a set (throws InputError
/// when the rings are invalid: generators never return such rings).
PolygonSet to_polygon_set(const std::vector<Ring>& rings);

/// A generated case, with everything needed to reproduce it.
struct Case {
  Family family;
  int size = 0;
  std::uint64_t seed = 0;       ///< the seed asked for
  std::uint64_t seed_used = 0;  ///< the seed that gave a valid polygon
  Coord scale = kDefaultScale;
  std::vector<Ring> rings;
  /// "star(n=20, seed=7 (used 7), scale=5000)"
  std::string describe() const;
};
Case make_case(Family family, int size, std::uint64_t seed, Coord scale = kDefaultScale);

}  // namespace msum::gen
