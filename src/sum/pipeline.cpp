// SPDX-License-Identifier: Apache-2.0
// The steps after decomposition shared by both paths: all convex sums, their union, the statistics.
#include "sum/pipeline.hpp"

#include <string>

namespace msum::detail {

std::vector<ConvexPiece> all_convex_sums(const std::vector<ConvexPiece>& pp, const std::vector<ConvexPiece>& pq,
                                         SumStats* stats) {
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<ConvexPiece> sums;
  sums.reserve(pp.size() * pq.size());
  Stage stage("summing convex pairs", "pair");
  const std::vector<ConvexPiece> clean_p = cleaned(pp), clean_q = cleaned(pq);  // once, not per pair
  for (const ConvexPiece& a : clean_p) {
    for (const ConvexPiece& b : clean_q) {
      stage.at(sums.size() + 1, pp.size() * pq.size());
      sums.push_back(convex_sum_of_clean(a, b));
    }
  }
  if (stats) {
    stats->convex_sums = sums.size();
    stats->ms_convex_sums = ms_since(t0);
  }
  return sums;
}

std::vector<ConvexPiece> self_convex_sums(const std::vector<ConvexPiece>& pieces, SumStats* stats) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::size_t n = pieces.size();
  std::vector<ConvexPiece> sums;
  sums.reserve(n * (n + 1) / 2);
  Stage stage("summing convex pairs (P with itself)", "pair");
  const std::vector<ConvexPiece> clean = cleaned(pieces);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i; j < n; ++j) {
      stage.at(sums.size() + 1, n * (n + 1) / 2);
      sums.push_back(convex_sum_of_clean(clean[i], clean[j]));
    }
  }
  if (stats) {
    stats->convex_sums = sums.size();
    stats->ms_convex_sums = ms_since(t0);
  }
  return sums;
}

void unite_sums(const std::vector<ConvexPiece>& sums, const SumOptions& options, SumResult& result) {
  const auto t0 = std::chrono::steady_clock::now();
  SumStats& stats = result.stats;
  const std::string name = "taking the union (" + std::string(to_string(options.union_method)) + ")";
  const Stage stage(name);
  if (sums.size() == 1) {  // convex + convex: the sum is already canonical (convex_sum)
    result.polygons = {RatPolygonWithHoles{sums[0], {}}};
    stats.ms_union = ms_since(t0);
    return;
  }
  switch (options.union_method) {
    case UnionMethod::Arrangement:
      result.polygons = union_of_convex(sums, &stats, options.keep_details ? &result.arrangement_edges : nullptr);
      break;
    case UnionMethod::DivideConquer:
      result.polygons = union_divide_conquer(sums, &stats);
      break;
    case UnionMethod::Incremental:
      result.polygons = union_incremental(sums, &stats);
      break;
  }
  stats.ms_union = ms_since(t0);
}

void finish_stats(SumResult& result, const KernelCounters& counters) {
  SumStats& stats = result.stats;
  for (const RatPolygonWithHoles& poly : result.polygons) {
    stats.output_vertices += poly.outer.size();
    for (const RatRing& h : poly.holes) stats.output_vertices += h.size();
    stats.holes += poly.holes.size();
  }
  stats.predicates_filtered = counters.filtered;
  stats.predicates_exact = counters.exact;
  stats.constructions = counters.constructions;
}

}  // namespace msum::detail
