// SPDX-License-Identifier: Apache-2.0
// Slab decomposition (paper Section 3.3): chords parallel to one direction from reflex vertices.
//
// Steps: (1) find the region corners (corners.cpp) of the outer ring and of the holes; the holes
// are clockwise, so the same "interior angle > 180 degrees" test finds their reflex vertices;
// (2) from every reflex corner, for d = e and d = -e, shoot a chord in direction d when d points
// strictly into the corner (a direction along an incident edge, or outside, is skipped); it
// stops where it first meets the boundary, at an exact rational Steiner point or exactly at a
// vertex; (3) merge chords shot from both of their ends; (4) trace the faces (subdivision.cpp).
// Every reflex corner contains d or -d strictly, and the chords split it into angles of at most
// 180 degrees, so every face is convex. Chords are parallel and never cross; without holes there
// are at most 2r chords and 2r + 1 pieces.
// Complexity: O(r n) predicates for the ray shooting, plus the face tracing.
#include <algorithm>

#include "decompose/decompose_internal.hpp"

namespace msum::decompose_detail {

MethodOutput slab(const PolygonWithHoles& polygon, const Point& direction) {
  const Boundary boundary = make_boundary(polygon);
  const std::vector<std::vector<Corner>> corners = region_corners(boundary);
  const RatPoint forward(direction), backward(Point{-direction.x, -direction.y});
  const std::vector<Segment> no_chords;
  std::vector<Segment> chords;
  for (const std::vector<Corner>& ring : corners) {
    for (const Corner& corner : ring) {
      if (!is_reflex(corner)) continue;
      const RatPoint apex(corner.apex);
      for (const RatPoint* d : {&forward, &backward}) {
        const RatPoint toward = apex + *d;
        if (!points_into(corner, toward)) continue;
        RatPoint hit = shoot_ray(apex, toward, boundary.edges, no_chords);
        // Store each chord with its lexicographically smaller end first, to merge duplicates.
        if (compare_xy(apex, hit) == Sign::Negative) {
          chords.push_back({apex, std::move(hit)});
        } else {
          chords.push_back({std::move(hit), apex});
        }
      }
    }
  }
  sort_unique(chords);
  MethodOutput out;
  out.chords = chords.size();
  out.pieces = trace_faces(boundary.edges, chords);
  return out;
}

}  // namespace msum::decompose_detail
