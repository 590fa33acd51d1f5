// SPDX-License-Identifier: Apache-2.0
// Private: the steps after decomposition that the grid and the rational paths share.
#pragma once

#include <chrono>
#include <functional>
#include <utility>
#include <vector>

#include "msum/arrangement.hpp"
#include "msum/sum.hpp"

namespace msum::detail {

inline double ms_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

/// P + Q by `method` (reduced or full convolution) into result: polygons, the segment count and
/// generation time (input_segments, ms_convex_sums), the arrangement's sizes, the collision tests
/// and ms_union (src/sum/convolution_sum.cpp); with options.tight_set also the tight set, from the
/// same arrangement (then P and Q must be the inputs before the hole filter). `segments`, when
/// given, are the convolution's segments already generated (auto's choice generates them).
void sum_by_convolution(const PolygonSet& p, const PolygonSet& q, SumMethod method, const SumOptions& options,
                        SumResult& result, std::vector<WeightedSegment>* segments = nullptr);

/// The tight set of P + Q from the reduced convolution's arrangement (cancelled edges kept), for
/// the methods that build no such map: P and Q before the hole filter; `sums`, when given, the
/// convex sums of decompositions of exactly these P and Q (else slab pieces are summed).
TightSet tight_set_by_convolution(const PolygonSet& p, const PolygonSet& q, const std::vector<ConvexPiece>* sums);

/// The tight set read off a planar map whose edges contain every tight point (the arrangement of
/// the convex sums, or of the reduced convolution with cancelled edges kept): edges with faces in
/// the sum on both sides and vertices with faces in the sum all around, whose points lie in no
/// open convex sum of `sums` (the sums of convex decompositions of the unfilled inputs: int P + Q
/// is their union). `both_ways_only`: only edges that segments run along in both directions can
/// be tight (true for the reduced convolution, docs/design/convolution.md).
TightSet tight_set_of_map(const PlanarMap& map, const std::vector<char>& in_sum, const std::vector<ConvexPiece>& sums,
                          bool both_ways_only);
/// The same, with int P + Q given by convex decompositions of the unfilled inputs, whose pair
/// sums are made only near the points tested (for the reduced convolution, which makes no sums).
/// `pieces` gives the two decompositions; it is called only when the map has candidates.
TightSet tight_set_of_map(const PlanarMap& map, const std::vector<char>& in_sum,
                          const std::function<std::pair<std::vector<ConvexPiece>, std::vector<ConvexPiece>>()>& pieces,
                          bool both_ways_only);

/// The tight set of the arrangement of `sums`, convex sums whose union is P + Q, when their
/// interiors do not make up int(P) + Q (an operand without interior): in_c(z) decides whether z
/// lies in int(P) + Q, after the cheap exclusion of points strictly inside some sum.
TightSet tight_set_of_convex(const std::vector<ConvexPiece>& sums, const std::function<bool(const RatPoint&)>& in_c);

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

/// convex_sum of pieces already without repeated or straight vertices (as cleaned() leaves them;
/// a two-vertex b is a segment): the same result without cleaning either again. For pieces that
/// take part in many sums, cleaned once.
ConvexPiece convex_sum_of_clean(const ConvexPiece& a, const ConvexPiece& b);
/// Each piece without repeated or straight vertices (two-vertex segments as they are).
std::vector<ConvexPiece> cleaned(const std::vector<ConvexPiece>& pieces);

/// Every P_i + Q_j, with j varying fastest (neighbours in the list overlap; the unions rely on
/// it). Fills convex_sums and ms_convex_sums.
std::vector<ConvexPiece> all_convex_sums(const std::vector<ConvexPiece>& pp, const std::vector<ConvexPiece>& pq,
                                         SumStats* stats = nullptr);
/// A polygon summed with itself (the same pieces on both sides): P_i + P_j = P_j + P_i, so only
/// the pairs i <= j, n (n + 1) / 2 sums instead of n^2, with the same union.
std::vector<ConvexPiece> self_convex_sums(const std::vector<ConvexPiece>& pieces, SumStats* stats = nullptr);

/// The union of the sums by options.union_method into result.polygons (and the arrangement's
/// edges with keep_details); fills ms_union and the union's sizes.
void unite_sums(const std::vector<ConvexPiece>& sums, const SumOptions& options, SumResult& result);

/// The output sizes and this call's kernel counts into result.stats.
void finish_stats(SumResult& result, const KernelCounters& counters);

}  // namespace msum::detail
