// SPDX-License-Identifier: Apache-2.0
// Private: the steps after decomposition that the grid and the rational paths share.
#pragma once

#include <chrono>
#include <vector>

#include "msum/arrangement.hpp"
#include "msum/sum.hpp"

namespace msum::detail {

inline double ms_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

/// P + Q by `method` (reduced or full convolution) into result: polygons, the segment count and
/// generation time (input_segments, ms_convex_sums), the arrangement's sizes, the collision tests
/// and ms_union (src/sum/convolution_sum.cpp). `segments`, when given, are the convolution's
/// segments already generated (auto's choice generates them).
void sum_by_convolution(const PolygonSet& p, const PolygonSet& q, SumMethod method, bool keep_details,
                        SumResult& result, std::vector<WeightedSegment>* segments = nullptr);

/// What `auto` runs on a grid pair (src/sum/auto_method.cpp): one convex sum for two convex
/// polygons; otherwise reduced convolution, or the small-side angle-bisector decomposition where
/// the convolution's arrangement is predicted to cost more. Keeps the reduced convolution's segments for reuse.
struct AutoChoice {
  SumMethod method = SumMethod::ReducedConvolution;
  DecompositionMethod decomposition = DecompositionMethod::SmallSideAngleBisector;  ///< for Decomposition
  std::vector<WeightedSegment> segments;  ///< the reduced convolution (empty if not chosen)
  double crossings = 0;                   ///< estimated crossings among them (0 below 1000 segments)
  double convolution_cost = 0, decomposition_cost = 0;  ///< the model's estimates, microseconds
};
AutoChoice choose_method(const PolygonSet& p, const PolygonSet& q);

/// Every P_i + Q_j, with j varying fastest (neighbours in the list overlap; the unions rely on
/// it). Fills convex_sums and ms_convex_sums.
std::vector<ConvexPiece> all_convex_sums(const std::vector<ConvexPiece>& pp, const std::vector<ConvexPiece>& pq,
                                         SumStats* stats = nullptr);

/// The union of the sums by options.union_method into result.polygons (and the arrangement's
/// edges with keep_details); fills ms_union and the union's sizes.
void unite_sums(const std::vector<ConvexPiece>& sums, const SumOptions& options, SumResult& result);

/// The output sizes and this call's kernel counts into result.stats.
void finish_stats(SumResult& result, const KernelCounters& counters);

}  // namespace msum::detail
