// SPDX-License-Identifier: Apache-2.0
// Union of convex pieces by the arrangement algorithm (paper Section 2, Step 3).
//
// All piece edges go into one exact arrangement with weight +1 (pieces are counter-clockwise),
// so a face's coverage counts the pieces containing it; the boundary of the covered region is
// read off and assembled into polygons with holes by the map's faces (no point location). Cost O((k + I) log(k + I)) for k edges and I
// intersections among all pieces, inner ones included.
#include "msum/arrangement.hpp"
#include "msum/sum.hpp"
#include "sum/exact_box.hpp"

namespace msum {

std::vector<RatPolygonWithHoles> union_of_convex(const std::vector<ConvexPiece>& pieces, SumStats* stats,
                                                 std::vector<std::pair<RatPoint, RatPoint>>* edges) {
  std::vector<const RatRing*> rings;
  std::size_t total = 0;
  for (const ConvexPiece& p : pieces) {
    rings.push_back(&p);
    total += p.size();
  }
  Arrangement arr(rings);
  if (stats) {
    stats->input_segments = total;
    stats->arrangement_vertices = arr.vertex_count();
    stats->arrangement_edges = arr.edge_count();
    stats->arrangement_faces = arr.bounded_face_count();
  }
  if (edges) {
    const std::vector<RatPoint>& v = arr.vertices();
    for (std::size_t h = 0; h < arr.halfedges().size(); h += 2) {
      edges->emplace_back(v[arr.halfedges()[h].origin], v[arr.target(static_cast<std::uint32_t>(h))]);
    }
  }
  std::vector<char> covered(arr.faces().size());
  for (std::uint32_t f = 0; f < covered.size(); ++f) covered[f] = arr.winding(f, 0) > 0;
  return arr.region_polygons(covered);
}

}  // namespace msum
