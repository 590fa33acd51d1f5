// SPDX-License-Identifier: Apache-2.0
// Private: a union's boundary as directed edges on supporting lines, merged through the planar map.
#pragma once

#include <cstdint>
#include <vector>

#include "msum/arrangement.hpp"
#include "msum/sum.hpp"
#include "sum/exact_box.hpp"

namespace msum::detail {

/// The edges of the convex sums, end to end: piece i's edge k lies on the line through
/// points[first[i] + k] and the next vertex of piece i. Every boundary edge of every partial
/// union lies on one of these lines, so the planar map computes its crossings from them.
struct SumLines {
  std::vector<const RatPoint*> points;  ///< into the pieces, which must outlive it (no copies)
  std::vector<std::uint32_t> first;     ///< piece i's vertices: points[first[i] .. first[i + 1])
  explicit SumLines(const std::vector<ConvexPiece>& pieces);
};

/// A region's boundary: closed rings with the region on their left, each edge on a line of
/// SumLines (maximal: consecutive collinear edges of a ring are joined), and their box.
struct Boundary {
  SupportedRings rings;
  Box box;
  /// Appends b's rings, all in group `group`.
  void append(const Boundary& b, std::uint32_t group);
};

/// The boundary of convex piece i.
Boundary piece_boundary(const SumLines& lines, const std::vector<ConvexPiece>& pieces, std::size_t i);

/// The boundary of the union of the regions bounded by `parts` (one planar map of their edges).
/// Reports the size of the map built.
Boundary merge_boundaries(const std::vector<const Boundary*>& parts, const SumLines& lines, ArrangementSize* size);

/// The boundary of the union of two regions by edge classification (unite_regions: no faces
/// built; a planar map only if a point's approximation is unreliable). Reports the size of the
/// part that was cut (faces: 0) or of the map.
Boundary unite_two(const Boundary& a, const Boundary& b, const SumLines& lines, ArrangementSize* size,
                   RegionUnionWorkspace* workspace);

/// The region bounded by a boundary as canonical polygons with holes (via the planar map's faces).
std::vector<RatPolygonWithHoles> boundary_polygons(const Boundary& boundary, const SumLines& lines);

}  // namespace msum::detail
