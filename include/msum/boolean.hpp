// SPDX-License-Identifier: Apache-2.0
// Boolean operations on exact polygon sets, as face filters of the labelled planar map.
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include "msum/polygon.hpp"

namespace msum {

/// The value type of every operation: polygons with holes read as the union of their closed
/// point sets (outer rings counter-clockwise, holes clockwise). Members may overlap or touch; a
/// result is always canonical (polygon.hpp, canonicalize) and pairwise interior-disjoint.
using RatPolygonSet = std::vector<RatPolygonWithHoles>;

enum class BooleanOp { Union, Intersection, Difference, SymmetricDifference };

/// "union", "intersection", "difference", "xor".
std::string_view to_string(BooleanOp op);
/// The inverse of to_string; std::nullopt for any other name.
std::optional<BooleanOp> parse_boolean_op(std::string_view name);
/// Every operation, in declaration order (for name tables and tests).
inline constexpr BooleanOp kAllBooleanOps[] = {BooleanOp::Union, BooleanOp::Intersection, BooleanOp::Difference,
                                               BooleanOp::SymmetricDifference};

struct BooleanStats {
  std::size_t input_segments = 0;
  std::size_t arrangement_vertices = 0;
  std::size_t arrangement_edges = 0;
  std::size_t arrangement_faces = 0;  ///< bounded faces
  std::size_t output_vertices = 0;
  std::size_t holes = 0;
  double ms = 0;
};

struct BooleanResult {
  /// The regularised result: the closure of the interior of op(A, B), canonical.
  RatPolygonSet polygons;
  /// The rest of op applied to the closed sets: points and segments of op(A, B) that bound no
  /// area of it (two squares sharing only an edge intersect in that segment). Only intersection
  /// can have any: a union of regular closed sets is regular, and every point of A \ B or of
  /// A xor B lies in the closure of its interior.
  PointsAndSegments degenerate;
  BooleanStats stats;
};

/// op(A, B), exactly. A point is in A when its winding number over A's rings is positive, so
/// overlapping members and any ring orientation mix that describes a set are accepted.
BooleanResult boolean_operation(const RatPolygonSet& a, const RatPolygonSet& b, BooleanOp op);

/// The closed box [lo.x, hi.x] x [lo.y, hi.y] minus A (regularised); lo < hi in both coordinates.
RatPolygonSet complement_in_box(const RatPolygonSet& a, const RatPoint& lo, const RatPoint& hi);

// ---- Rigid motions (exact; results canonical) ---------------------------------------------

RatPolygonSet translated(const RatPolygonSet& a, const RatPoint& offset);
/// Point reflection through the origin, -A (the reflected robot of a configuration space).
RatPolygonSet negated(const RatPolygonSet& a);
/// Reflection in the y axis: (x, y) -> (-x, y).
RatPolygonSet mirrored(const RatPolygonSet& a);
/// Rotation by quarter_turns * 90 degrees counter-clockwise about the origin (any integer).
RatPolygonSet rotated_90(const RatPolygonSet& a, int quarter_turns);

}  // namespace msum
