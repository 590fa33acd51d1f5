// SPDX-License-Identifier: Apache-2.0
// Boolean operations on exact polygon sets, as face filters of the labelled planar map.
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include "msum/budget.hpp"
#include "msum/polygon.hpp"

namespace msum {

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

struct BooleanOptions {
  /// Limits for this call (budget.hpp; null: the thread's active one, if any); a limit reached
  /// throws LimitExceeded.
  Budget* budget = nullptr;
};

/// op(A, B), exactly. Each member's outer ring counts +1 inside and each hole -1 (whatever their
/// stored orientation), and a point is in A where the count is positive: overlapping or touching
/// members are accepted, so any set of valid polygons with holes, a result included, is an input.
BooleanResult boolean_operation(const RatPolygonSet& a, const RatPolygonSet& b, BooleanOp op,
                                const BooleanOptions& options = {});

/// The closed box [lo.x, hi.x] x [lo.y, hi.y] minus A (regularised); lo < hi in both coordinates.
RatPolygonSet complement_in_box(const RatPolygonSet& a, const RatPoint& lo, const RatPoint& hi);

}  // namespace msum
