// SPDX-License-Identifier: Apache-2.0
// Private: the steps after decomposition that the grid and the rational paths share.
#pragma once

#include <chrono>
#include <optional>
#include <vector>

#include "msum/sum.hpp"

namespace msum::detail {

inline double ms_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

/// The Unsupported error for a method neither path implements yet (the convolutions), else none.
std::optional<Error> unsupported_method(const SumOptions& options);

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
