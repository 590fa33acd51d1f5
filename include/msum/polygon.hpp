// SPDX-License-Identifier: Apache-2.0
// Polygon model: validated grid polygons (with holes, and sets of them) and exact rational rings.
#pragma once

#include <optional>
#include <string_view>
#include <utility>
#include <vector>

#include "msum/error.hpp"
#include "msum/kernel.hpp"

namespace msum {

using Ring = std::vector<Point>;        ///< vertices in order, closing edge implied
using RatRing = std::vector<RatPoint>;  ///< same, with exact rational vertices

/// Orientation of a simple grid ring by one orientation predicate at its smallest vertex.
bool is_counter_clockwise(const Ring& ring);

/// Twice the signed area of a ring (positive when counter-clockwise). Exact.
mpq_class twice_signed_area(const Ring& ring);
mpq_class twice_signed_area(const RatRing& ring);

/// A simple polygon on the grid: at least three distinct vertices, no repeated vertex, no
/// zero-length edge, positive area, no two edges meeting except consecutive ones at their shared
/// vertex. Collinear vertices are kept (they are legal input). Immutable once built.
class Polygon {
 public:
  Polygon() = default;
  /// Validates `ring` (see ErrorCode) and orients it counter-clockwise. Errors carry ring = -1;
  /// PolygonWithHoles::from_rings fills in the ring index.
  static Result<Polygon> from_ring(Ring ring);

  const Ring& vertices() const { return vertices_; }
  std::size_t size() const { return vertices_.size(); }
  const Point& operator[](std::size_t i) const { return vertices_[i]; }
  /// Exact area (positive).
  mpq_class area() const;
  /// True when no vertex is reflex (collinear vertices allowed).
  bool is_convex() const;
  /// The same ring, clockwise (how holes are stored).
  Polygon reversed() const;
  bool is_counter_clockwise() const;

 private:
  explicit Polygon(Ring v) : vertices_(std::move(v)) {}
  Ring vertices_;
};

/// A polygon with holes: outer ring counter-clockwise, holes clockwise, each hole strictly
/// inside the outer ring except that rings may touch each other at isolated points; rings never
/// cross or share an edge.
class PolygonWithHoles {
 public:
  PolygonWithHoles() = default;
  explicit PolygonWithHoles(Polygon outer) : outer_(std::move(outer)) {}
  /// rings[0] is the outer ring, the rest are holes; orientation is normalised silently.
  static Result<PolygonWithHoles> from_rings(std::vector<Ring> rings);

  const Polygon& outer() const { return outer_; }
  const std::vector<Polygon>& holes() const { return holes_; }  ///< clockwise
  bool has_holes() const { return !holes_.empty(); }
  /// Exact area: outer minus holes.
  mpq_class area() const;
  std::size_t vertex_count() const;

 private:
  Polygon outer_;
  std::vector<Polygon> holes_;
};

/// Several polygons with holes, read as the union of their closed point sets.
class PolygonSet {
 public:
  PolygonSet() = default;
  explicit PolygonSet(std::vector<PolygonWithHoles> polygons) : polygons_(std::move(polygons)) {}
  const std::vector<PolygonWithHoles>& polygons() const { return polygons_; }
  std::size_t vertex_count() const;

 private:
  std::vector<PolygonWithHoles> polygons_;
};

/// Where a point lies relative to a closed region.
enum class Location { Outside, Boundary, Inside };
/// "outside", "boundary", "inside".
std::string_view to_string(Location location);
std::optional<Location> parse_location(std::string_view name);

/// Exact point location in a polygon with holes (O(n)).
Location locate(const PolygonWithHoles& polygon, const RatPoint& p);
/// Location of p in the polygon translated by `offset` (|coordinates + offset| < 2^36: the
/// translated vertices stay small points, nothing is constructed). O(n).
Location locate(const PolygonWithHoles& polygon, const Point& offset, const RatPoint& p);
/// Exact point location in a simple ring given in either orientation (O(n)).
Location locate(const RatRing& ring, const RatPoint& p);

/// A polygon with holes with exact rational vertices (results, decomposition pieces).
struct RatPolygonWithHoles {
  RatRing outer;               ///< counter-clockwise
  std::vector<RatRing> holes;  ///< clockwise
  friend bool operator==(const RatPolygonWithHoles&, const RatPolygonWithHoles&) = default;
};

/// Exact isolated points and closed segments: the part of a closed set that bounds no area (a
/// sum's tight set, the segment where two squares sharing an edge intersect). Segments are maximal,
/// with ends in lexicographic order; both lists sorted lexicographically.
struct PointsAndSegments {
  std::vector<RatPoint> points;
  std::vector<std::pair<RatPoint, RatPoint>> segments;
  bool empty() const { return points.empty() && segments.empty(); }
  friend bool operator==(const PointsAndSegments&, const PointsAndSegments&) = default;
};

/// The ring without repeated consecutive vertices and without vertices where it goes straight
/// on, in one pass (exact for rings without spikes: a run of straight vertices and the two corners
/// flanking it lie on one line). Returns the de-duplicated ring unchanged if fewer than three
/// vertices would remain.
RatRing without_straight_vertices(const RatRing& ring);

/// Validates exact rational rings as PolygonWithHoles::from_rings does grid rings, with the same
/// checks, error codes and messages (points printed exactly, "(7/2, -3)"), but no range check:
/// every rational is admissible. rings[0] is the outer ring; the result is oriented (outer
/// counter-clockwise, holes clockwise), vertex 0 of each ring kept first. The input of msum's
/// exact rational path (docs/design/rational.md). O(n log n + k) predicates for k pairs of edges
/// with overlapping boxes, plus O(n) per pair of holes with overlapping x ranges that never touch.
Result<RatPolygonWithHoles> from_rat_rings(std::vector<RatRing> rings);

RatRing to_rat_ring(const Ring& ring);
RatPolygonWithHoles to_rat(const PolygonWithHoles& polygon);

/// Canonical form (DESIGN.md, "Exactness contract"): collinear vertices removed, outer
/// counter-clockwise, holes clockwise, each ring starting at its lexicographically smallest
/// vertex, holes sorted, polygons sorted (rings compare by their vertex sequences).
void canonicalize(RatRing& ring, bool counter_clockwise);
/// Orientation of a simple ring (at least three vertices, not all collinear), by one orientation
/// predicate at its lexicographically smallest vertex (the exact area only for a spike there).
bool is_counter_clockwise(const RatRing& ring);
void canonicalize(std::vector<RatPolygonWithHoles>& polygons);

/// Exact area of a set of rational polygons with holes (outer minus holes, summed).
mpq_class area(const std::vector<RatPolygonWithHoles>& polygons);

/// The value type of Boolean operations, sums and every other operation on exact sets: polygons
/// with holes read as the union of their closed point sets (outer rings counter-clockwise, holes
/// clockwise). Results are canonical and pairwise interior-disjoint.
using RatPolygonSet = std::vector<RatPolygonWithHoles>;

// ---- Rigid motions (exact; results canonical) ---------------------------------------------

RatPolygonSet translated(const RatPolygonSet& a, const RatPoint& offset);
/// Point reflection through the origin, -A (the reflected robot of a configuration space).
RatPolygonSet negated(const RatPolygonSet& a);
/// Reflection in the y axis: (x, y) -> (-x, y).
RatPolygonSet mirrored(const RatPolygonSet& a);
/// Rotation by quarter_turns * 90 degrees counter-clockwise about the origin (any integer).
RatPolygonSet rotated_90(const RatPolygonSet& a, int quarter_turns);

}  // namespace msum
