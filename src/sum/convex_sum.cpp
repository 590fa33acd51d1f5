// SPDX-License-Identifier: Apache-2.0
// Convex + convex by merging edge sequences by angle, O(m + n) (paper Section 2, Step 2; [25]).
//
// Each piece is cleaned of repeated and collinear vertices and started at its lowest (then
// leftmost) vertex, where its edge directions begin at angle >= 0 and increase to < 2 pi. The
// two edge sequences are merged by angle (equal angles advance both); each vertex of the sum is
// the sum of the two current vertices, so only m + n points are constructed.
#include <algorithm>

#include "msum/error.hpp"
#include "msum/sum.hpp"
#include "sum/pipeline.hpp"

namespace msum {

namespace {

std::size_t lowest_vertex(const RatRing& r) {
  std::size_t best = 0;
  for (std::size_t i = 1; i < r.size(); ++i) {
    Sign dy = compare_y(r[i], r[best]);
    if (dy == Sign::Negative || (dy == Sign::Zero && compare_x(r[i], r[best]) == Sign::Negative)) best = i;
  }
  return best;
}

// A piece without repeated or straight vertices; a two-vertex piece is a segment and stays as it
// is: its two edges run there and back (angles in [0, pi) and [pi, 2 pi) from its lowest end),
// which the merge takes as any other edge sequence.
ConvexPiece clean(const ConvexPiece& p) { return p.size() == 2 ? p : without_straight_vertices(p); }

}  // namespace

ConvexPiece convex_sum(const ConvexPiece& a, const ConvexPiece& b) { return detail::convex_sum_of_clean(clean(a), clean(b)); }

namespace detail {

ConvexPiece convex_sum_of_clean(const ConvexPiece& a, const ConvexPiece& b) {
  MSUM_CHECK(a.size() >= 3 && (b.size() >= 3 || (b.size() == 2 && !(b[0] == b[1]))));
  const std::size_t sa = lowest_vertex(a), sb = lowest_vertex(b);
  const std::size_t na = a.size(), nb = b.size();
  ConvexPiece out;
  out.reserve(na + nb);
  // Walk both boundaries from their lowest vertices; the sum's vertex is always a[i] + b[j].
  std::size_t i = 0, j = 0;
  while (i < na || j < nb) {
    const RatPoint& ai = a[(sa + i) % na];
    const RatPoint& bj = b[(sb + j) % nb];
    out.push_back(ai + bj);
    Sign s = i == na   ? Sign::Positive
             : j == nb ? Sign::Negative
                       : compare_direction(ai, a[(sa + i + 1) % na], bj, b[(sb + j + 1) % nb]);
    if (s != Sign::Positive) ++i;
    if (s != Sign::Negative) ++j;
  }
  // Start at the lexicographically smallest vertex.
  std::size_t best = 0;
  for (std::size_t k = 1; k < out.size(); ++k) {
    if (compare_xy(out[k], out[best]) == Sign::Negative) best = k;
  }
  std::rotate(out.begin(), out.begin() + static_cast<std::ptrdiff_t>(best), out.end());
  return out;
}

std::vector<ConvexPiece> cleaned(const std::vector<ConvexPiece>& pieces) {
  std::vector<ConvexPiece> out;
  out.reserve(pieces.size());
  for (const ConvexPiece& p : pieces) out.push_back(clean(p));
  return out;
}

}  // namespace detail

}  // namespace msum
