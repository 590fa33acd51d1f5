// SPDX-License-Identifier: Apache-2.0
// Private: cut weighted segments at all their mutual intersections into weighted edges.
#pragma once

#include <cstdint>
#include <vector>

#include "msum/arrangement.hpp"

namespace msum::detail {

/// An edge of the arrangement between vertices u < v (lexicographic order, which is also the
/// order of vertex indices); weight is coverage(left of u->v) - coverage(right).
struct SplitEdge {
  std::uint32_t u, v;
  std::int32_t weight;
};

struct SplitResult {
  std::vector<RatPoint> vertices;  ///< sorted lexicographically, distinct
  std::vector<SplitEdge> edges;    ///< sorted by (u, v), distinct, non-zero weight
  std::size_t candidate_pairs = 0;
  std::size_t crossings = 0;
};

/// A segment between two points of a pool, by index; weight as in WeightedSegment.
struct IndexedSegment {
  std::uint32_t source, target;
  std::int32_t weight;
};

/// Finds every intersection among the segments (bounding-box sweep over x, then exact tests),
/// splits the segments there, merges overlapping pieces by summing weights, and drops pieces
/// whose weights cancel unless `keep_cancelled`. `pool` holds the endpoints (it is consumed;
/// repeats are allowed).
SplitResult split_segments(std::vector<RatPoint> pool, const std::vector<IndexedSegment>& segments,
                           bool keep_cancelled = false);

}  // namespace msum::detail
