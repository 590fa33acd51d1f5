// SPDX-License-Identifier: Apache-2.0
// Minimum total diagonal length convex decomposition without Steiner points (paper Appendix A.1).
//
// Theorem A.1: the chain dynamic programme of length_dp.cpp over the valid pairs (diagonals with
// a reflex end), with the monotone choice of g, in O(m^2 r^2) time in the worst case (m ring
// positions, r reflex), O(m + number of valid pairs) memory per run plus one stored base chain
// per valid pair. Among decompositions of minimum length it returns one with the fewest pieces.
// Exactness: costs are doubles with a proven relative error bound; every comparison the bound
// cannot decide is decided exactly on RootSum values of the two candidates' diagonals, so the
// result is exactly optimal. Collinear (180 degree) corners are convex (convex_turn).
// Holes: the polygon is bridged first (footnote 4), the bridges are fixed ring edges, and the
// result is optimal for the bridged ring only, not for the polygon with holes.
#include "decompose/decompose_internal.hpp"
#include "decompose/length_dp.hpp"

namespace msum::decompose_detail {

std::vector<Diagonal> min_length_convex(const VertexRing& ring, const DiagonalTable& reflex_diagonals) {
  return min_length_point(ring, reflex_diagonals).diagonals;
}

}  // namespace msum::decompose_detail
