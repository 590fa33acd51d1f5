// SPDX-License-Identifier: Apache-2.0
// Minimum-length convex decompositions of a vertex ring, alone or per number of pieces (A.1, A.2).
#pragma once

#include <cstddef>
#include <vector>

#include "decompose/decompose_internal.hpp"
#include "msum/kernel_metrics.hpp"

namespace msum::decompose_detail {

/// One decomposition of a ring: its piece count, exact total diagonal length, diagonals.
struct LengthPoint {
  std::size_t pieces = 0;
  RootSum length;       ///< exact total length of the diagonals (bridges not included)
  double approx = 0;    ///< length, for display
  std::vector<Diagonal> diagonals;
};

/// Counters of one run of the dynamic programme (for measurements and tests).
struct LengthDpStats {
  std::size_t runs = 0;               ///< chain runs (one per start vertex set)
  std::size_t transitions = 0;        ///< chain states written
  std::size_t exact_comparisons = 0;  ///< comparisons the double bound left open
};

/// Appendix A.1: the convex decomposition without Steiner points of minimum total diagonal
/// length; among those, one with the fewest pieces. `reflex_diagonals` is the reflex_only table.
LengthPoint min_length_point(const VertexRing& ring, const DiagonalTable& reflex_diagonals,
                             LengthDpStats* stats = nullptr);

/// Appendix A.2: for every piece count a up to `max_pieces`, the minimum total diagonal length of
/// a decomposition into at most a pieces, as the Pareto curve of (pieces, length): pieces
/// strictly increasing, lengths strictly decreasing, each point with its diagonals. Counts that
/// are not on the curve have the length of the last point below them. Passing the piece count of
/// min_length_point gives the whole curve.
std::vector<LengthPoint> min_length_curve(const VertexRing& ring, const DiagonalTable& reflex_diagonals,
                                          std::size_t max_pieces, LengthDpStats* stats = nullptr);

}  // namespace msum::decompose_detail
