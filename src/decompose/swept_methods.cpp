// SPDX-License-Identifier: Apache-2.0
// naive-triangulation and hertel-mehlhorn on the swept triangulation: pieces from vertex triangles.
//
// Both methods take any triangulation (paper Section 3.1: "any diagonal"), so they use the
// O(n log n) sweep of monotone_triangulation.cpp on the rings themselves, holes included, and
// fall back to the bridged vertex ring (ear clipping) only where rings touch. Chords: the
// triangulation's n - 3 + 3h diagonals (every triangle has three sides, the n ring edges lie on
// one triangle each), or the diagonals Hertel-Mehlhorn keeps.
#include "decompose/decompose_internal.hpp"
#include "decompose/monotone.hpp"

namespace msum::decompose_detail {

std::optional<MethodOutput> swept_decomposition(const PolygonWithHoles& polygon, bool hertel_mehlhorn) {
  const RingVertices rings = ring_vertices(polygon);
  std::optional<std::vector<Triangle>> triangles = monotone_triangulation(rings);
  if (!triangles) return std::nullopt;
  MethodOutput out;
  auto ring_of = [&rings](const std::vector<std::size_t>& cycle) {
    RatRing ring;
    ring.reserve(cycle.size());
    for (std::size_t v : cycle) ring.emplace_back(rings.points[v]);
    return ring;
  };
  if (!hertel_mehlhorn) {
    MSUM_CHECK(3 * triangles->size() >= rings.size());
    out.chords = (3 * triangles->size() - rings.size()) / 2;
    out.pieces.reserve(triangles->size());
    for (const Triangle& t : *triangles) out.pieces.push_back(ring_of({t[0], t[1], t[2]}));
    return out;
  }
  const VertexPieces merged = hertel_mehlhorn_of_triangles(rings, *triangles);
  out.chords = merged.diagonals;
  out.pieces.reserve(merged.pieces.size());
  for (const std::vector<std::size_t>& cycle : merged.pieces) out.pieces.push_back(without_straight_vertices(ring_of(cycle)));
  return out;
}

}  // namespace msum::decompose_detail
