// SPDX-License-Identifier: Apache-2.0
// Decomposition values from pieces: the checks and metrics every decomposition reports.
#pragma once

#include <cstddef>
#include <vector>

#include "msum/decompose.hpp"
#include "msum/polygon.hpp"

namespace msum::decompose_detail {

/// Vertices of a ring (grid or rational) where it turns right: with outer rings counter-clockwise
/// and holes clockwise, the corners whose interior angle exceeds 180 degrees.
template <class RingT>
std::size_t reflex_count(const RingT& ring) {
  const std::size_t n = ring.size();
  std::size_t r = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (orientation(ring[(i + n - 1) % n], ring[i], ring[(i + 1) % n]) == Sign::Negative) ++r;
  }
  return r;
}

/// Ring vertices of the input with a right turn (interior angle above 180 degrees).
std::size_t reflex_vertex_count(const PolygonWithHoles& polygon);

/// True when decompose() takes its convex shortcut: no holes and no reflex vertex.
bool takes_convex_shortcut(const PolygonWithHoles& polygon);

/// The shortcut's single piece: the outer ring without straight vertices.
RatRing convex_shortcut_piece(const PolygonWithHoles& polygon);
/// The decomposition of a polygon that takes the convex shortcut: its piece and its metrics,
/// without the checks and the graph that finish_decomposition builds (O(n)).
Decomposition convex_shortcut_decomposition(const PolygonWithHoles& polygon);

/// The Decomposition decompose() would report for these pieces of `polygon`: check_pieces
/// (throws InternalError on a non-convex piece or a wrong total area), reflex vertices, Steiner
/// points, graph metrics, largest piece; `chords` as given; milliseconds left at 0.
Decomposition finish_decomposition(const PolygonWithHoles& polygon, std::vector<RatRing> pieces, std::size_t chords);

/// Adds a component's decomposition to a set's as decompose(const PolygonSet&, ...) does
/// (pieces concatenated, counts summed, maxima taken); milliseconds are left alone.
void add_component(Decomposition& total, Decomposition&& part);

}  // namespace msum::decompose_detail
