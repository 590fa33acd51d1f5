// SPDX-License-Identifier: Apache-2.0
// Convex pieces: removing redundant vertices, the exact convexity test, and the output checks.
//
// Convexity (is_convex_ccw): no right turn, every straight vertex strictly between its
// neighbours (no spike), and the edge directions, compared by angle (kernel compare_angle),
// decrease exactly once around the ring, i.e. the ring turns through 360 degrees exactly once.
// Complexity O(k) predicates for a ring of k vertices; check_pieces adds O(total size) exact
// area arithmetic (twice_signed_area from the polygon module).
#include "decompose/decompose_internal.hpp"

namespace msum::decompose_detail {


bool is_convex_ccw(const RatRing& ring) {
  const std::size_t n = ring.size();
  if (n < 3) return false;
  std::size_t descents = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const RatPoint& a = ring[i];
    const RatPoint& b = ring[(i + 1) % n];
    const RatPoint& c = ring[(i + 2) % n];
    if (a == b || b == c) return false;
    const Sign turn = orientation(a, b, c);
    if (turn == Sign::Negative) return false;
    if (turn == Sign::Zero) {
      if (!in_segment_interior(b, a, c)) return false;  // a spike
      continue;                                         // same direction: no descent
    }
    // Direction of a->b, translated to start at b, against the direction of b->c.
    const RatPoint ahead = b + (b - a);
    if (compare_angle(b, ahead, c) == Sign::Positive) ++descents;
  }
  return descents == 1;
}

void check_pieces(const PolygonWithHoles& polygon, const std::vector<RatRing>& pieces) {
  mpq_class total = 0;
  for (const RatRing& piece : pieces) {
    MSUM_CHECK(is_convex_ccw(piece));
    total += twice_signed_area(piece);
  }
  MSUM_CHECK(total == 2 * polygon.area());
}

}  // namespace msum::decompose_detail
