// SPDX-License-Identifier: Apache-2.0
// Angle-"bisector" (AB) decomposition (paper Section 3.3 with footnote 5; Chazelle and Dobkin).
//
// Steps: (1) find the region corners (corners.cpp); (2) visit the reflex corners in ring order,
// the outer ring first, then the holes; (3) skip a corner that the chords already ending at its
// apex split into angles of at most 180 degrees (it was eliminated by an earlier chord that hit
// it); (4) otherwise shoot a chord from the apex v in the integer direction (v - u) + (v - w),
// u and w being the corner's two neighbours (footnote 5: it divides the angle u v w into two
// angles of less than 180 degrees), until it first meets the boundary or a chord already placed;
// (5) trace the faces (subdivision.cpp). Each chord ends on a straight line (an edge or an
// earlier chord) or at a vertex, so the angles it creates there are convex too. One chord per
// reflex vertex at most: without holes there are at most r + 1 pieces (a 2-approximation).
// Complexity: O(r (n + r)) predicates for the ray shooting, plus the face tracing.
#include <algorithm>
#include <map>

#include "decompose/decompose_internal.hpp"

namespace msum::decompose_detail {

namespace {

// True when the chords from corner.apex toward `ends` split the corner into angles <= 180.
bool eliminated(const Corner& corner, const std::vector<RatPoint>& ends) {
  const RatPoint apex(corner.apex);
  std::vector<RatPoint> around{RatPoint(corner.out)};
  for (const RatPoint& e : ends) {
    if (points_into(corner, e)) around.push_back(e);
  }
  if (around.size() == 1) return false;
  std::sort(around.begin(), around.end(),
            [&](const RatPoint& a, const RatPoint& b) { return compare_angle(apex, a, b) == Sign::Negative; });
  // Start at the corner's first side; the chords inside follow counter-clockwise.
  auto first = std::find(around.begin(), around.end(), RatPoint(corner.out));
  std::rotate(around.begin(), first, around.end());
  around.push_back(RatPoint(corner.in));
  for (std::size_t i = 0; i + 1 < around.size(); ++i) {
    if (orientation(apex, around[i], around[i + 1]) == Sign::Negative) return false;
  }
  return true;
}

}  // namespace

MethodOutput angle_bisector(const PolygonWithHoles& polygon) {
  const Boundary boundary = make_boundary(polygon);
  const std::vector<std::vector<Corner>> corners = region_corners(boundary);
  std::vector<Segment> chords;
  std::map<RatPoint, std::vector<RatPoint>, RatPointLess> ends;  // chord endpoint -> other ends
  const std::vector<RatPoint> none;
  for (const std::vector<Corner>& ring : corners) {
    for (const Corner& corner : ring) {
      if (!is_reflex(corner)) continue;
      const RatPoint apex(corner.apex);
      auto it = ends.find(apex);
      if (eliminated(corner, it == ends.end() ? none : it->second)) continue;
      // |coordinates| <= 3 kMaxAbsCoord + 2 kMaxAbsCoord < 2^34: no overflow in int64.
      const Point toward = corner.apex + ((corner.apex - corner.in) + (corner.apex - corner.out));
      const RatPoint t(toward);
      MSUM_CHECK(points_into(corner, t) && splits_convex(corner, t));
      RatPoint hit = shoot_ray(apex, t, boundary.edges, chords);
      ends[apex].push_back(hit);
      ends[hit].push_back(apex);
      chords.push_back({apex, std::move(hit)});
    }
  }
  MethodOutput out;
  out.chords = chords.size();
  out.pieces = trace_faces(boundary.edges, chords);
  return out;
}

}  // namespace msum::decompose_detail
