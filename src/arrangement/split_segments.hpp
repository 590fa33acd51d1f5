// SPDX-License-Identifier: Apache-2.0
// Private: cut labelled weighted segments at all their mutual intersections into map edges.
#pragma once

#include <cstdint>
#include <vector>

#include "msum/arrangement.hpp"

namespace msum::detail {

/// An edge between vertices u < v (lexicographic order, which is also the order of vertex
/// indices), lying on input segment `support`.
struct SplitEdge {
  std::uint32_t u, v;
  std::uint32_t support;
};

struct SplitResult {
  std::uint32_t labels = 1;
  std::vector<RatPoint> vertices;    ///< sorted lexicographically, distinct
  std::vector<SplitEdge> edges;      ///< sorted by (u, v), distinct
  /// Per edge and label: multiplicity u -> v, then v -> u (counts[(e * labels + l) * 2 + k]).
  std::vector<std::uint32_t> counts;
  /// The vertex of each pool point (filled only when asked for: split_segments' keep_pool_vertices).
  std::vector<std::uint32_t> pool_vertex;
  std::size_t candidate_pairs = 0;
  std::size_t crossings = 0;
};

inline constexpr std::uint32_t kSameLine = UINT32_MAX;

/// A segment between two points of a pool, by index, with the weight and label of
/// WeightedSegment. It lies on the line through pool points line0, line1 (kSameLine: its own
/// ends); orientation tests and crossings are computed from that line, so a piece of an input
/// edge (whose ends may be constructed rationals) keeps the input edge's small integers.
struct IndexedSegment {
  std::uint32_t source, target;
  std::int32_t weight = 1;
  std::uint32_t label = 0;
  std::uint32_t line0 = kSameLine, line1 = kSameLine;
  std::uint32_t group = SupportedRings::kNoGroup;  ///< see SupportedRings::groups
};

/// Finds every intersection among the segments (box scan or Bentley-Ottmann sweep, then exact tests),
/// splits the segments there and merges overlapping pieces, adding up each label's
/// multiplicities per direction. With `drop_cancelled`, pieces whose multiplicities cancel for
/// every label are dropped. `pool` holds the endpoints (it is consumed; repeats are allowed).
/// With `lines`, every segment's line0 and line1 index that table of points instead of the pool
/// (its points do not become vertices; a table of pointers, so callers need not copy points).
/// With `keep_pool_vertices`, SplitResult::pool_vertex says which vertex each pool point became.
SplitResult split_segments(std::vector<RatPoint> pool, const std::vector<IndexedSegment>& segments,
                           const PlanarMapOptions& options, const std::vector<const RatPoint*>* lines = nullptr,
                           bool keep_pool_vertices = false);

}  // namespace msum::detail
