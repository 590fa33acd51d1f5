// SPDX-License-Identifier: Apache-2.0
// Faces of a polygon cut by chords, traced in the planar map (arrangement module); chord dedup.
//
// Boundary segments enter the map with weight +1 in their direction (region on the left), each
// chord twice, once each way, so that its multiplicities cancel and it separates faces of equal
// winding without changing any. The region's faces are those of positive winding; each face's
// outer cycle and hole cycles are returned, with the region on their left and straight vertices
// removed. The map splits segments where an endpoint of another lies inside them (a chord end on
// a boundary edge, a T-junction where a later chord ends on an earlier one) and merges identical
// pieces (a slab chord shot from both of its ends). Chords never cross each other or the
// boundary, so the map adds no crossing. Cost: the planar map's, O((n + c) log(n + c)) for n
// boundary segments and c chords when their boxes overlap little.
#include <algorithm>

#include "decompose/decompose_internal.hpp"
#include "msum/arrangement.hpp"

namespace msum::decompose_detail {

void sort_unique(std::vector<Segment>& chords) {
  auto less = [](const Segment& s, const Segment& t) {
    const Sign first = compare_xy(s.a, t.a);
    return first != Sign::Zero ? first == Sign::Negative : compare_xy(s.b, t.b) == Sign::Negative;
  };
  std::sort(chords.begin(), chords.end(), less);
  chords.erase(std::unique(chords.begin(), chords.end(),
                           [](const Segment& s, const Segment& t) { return s.a == t.a && s.b == t.b; }),
               chords.end());
}

std::vector<RatRing> trace_faces(const std::vector<Segment>& boundary, const std::vector<Segment>& chords) {
  std::vector<WeightedSegment> segments;
  segments.reserve(boundary.size() + 2 * chords.size());
  for (const Segment& s : boundary) segments.push_back({s.a, s.b, 1, 0});
  for (const Segment& s : chords) {
    segments.push_back({s.a, s.b, 1, 0});
    segments.push_back({s.b, s.a, 1, 0});
  }
  const PlanarMap map(segments);
  MSUM_CHECK(map.crossings() == 0);
  std::vector<RatRing> result;
  for (std::uint32_t f = 1; f < map.faces().size(); ++f) {
    if (map.winding(f, 0) <= 0) continue;
    const PlanarMap::Face& face = map.faces()[f];
    result.push_back(without_straight_vertices(map.cycle_points(face.outer)));
    for (std::uint32_t k = 0; k < face.hole_count; ++k) {
      result.push_back(without_straight_vertices(map.cycle_points(map.hole_halfedges()[face.first_hole + k])));
    }
  }
  return result;
}

}  // namespace msum::decompose_detail
