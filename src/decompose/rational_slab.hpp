// SPDX-License-Identifier: Apache-2.0
// The decomposition of msum's exact rational path: horizontal slab chords on rational polygons.
#pragma once

#include <optional>
#include <vector>

#include "msum/decompose.hpp"
#include "msum/polygon.hpp"

namespace msum::decompose_detail {

/// The first boundary point met by the open horizontal ray from `from` to the east
/// (`east` true) or the west, among the closed `edges` (pairs of ring vertices, any
/// orientation); std::nullopt when the ray meets none, or when it runs along an edge from
/// `from` (its first stretch then lies on the boundary). Edges through `from` are ignored.
/// O(edges) exact predicates (orientations and compare_x_at_y, no construction) and one
/// construction for the hit point (kernel line_intersection with the ray's line). The slow
/// path takes O(n) per ray on purpose: it runs only where no grid fits, and a sweep would
/// need ordered structures over rational keys for no change in the output.
std::optional<RatPoint> shoot_horizontal(const RatPoint& from, bool east,
                                         const std::vector<std::pair<RatPoint, RatPoint>>& edges);

/// Convex pieces of a valid rational polygon with holes (outer counter-clockwise, holes
/// clockwise, as from_rat_rings returns): from every vertex whose ring corner is reflex, a
/// horizontal chord to the west and one to the east wherever the ray leaves into the
/// interior (decided exactly at the chord's midpoint, which also handles rings touching at a
/// point), then the faces of the subdivision (trace_faces). Every region corner at a vertex is
/// then cut by the horizontal line through it, so every face angle is at most 180 degrees;
/// the lexicographically smallest vertex of every hole is reflex and shoots west, so the
/// chords connect every hole to the outer ring and every face is simply connected, hence
/// convex. Checked (MSUM_CHECK): every piece convex and counter-clockwise, areas summing to the
/// polygon's. Cost: O(r n) predicates for r reflex vertices, plus the planar map.
std::vector<ConvexPiece> rational_slab(const RatPolygonWithHoles& polygon);

}  // namespace msum::decompose_detail
