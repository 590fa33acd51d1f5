// SPDX-License-Identifier: Apache-2.0
// P + q for an operand q without interior: a point (a translate of P) or a segment (P's convex
// pieces swept along it and united, paper Section 2 with a two-vertex Q).
//
// The segment's tight set: int(P) + q is not the union of the open sums int(P_i + q), because a
// segment has no interior of its own: z - q may lie along a chord between two pieces (inside P)
// while meeting neither piece's interior. So each candidate of the sums' arrangement that lies in
// no open sum is decided by an exact test of the segment z - q against int(P).
#include <algorithm>
#include <chrono>

#include "decompose/rational_slab.hpp"
#include "msum/boolean.hpp"
#include "msum/budget.hpp"
#include "msum/error.hpp"
#include "msum/kernel_metrics.hpp"
#include "msum/sum.hpp"
#include "sum/pipeline.hpp"

namespace msum {

namespace {

// Is z in the interior of U (members that meet at most at points, as a Boolean union's)?
bool inside(const RatPolygonSet& u, const RatPoint& z) {
  for (const RatPolygonWithHoles& p : u) {
    if (locate(p.outer, z) != Location::Inside) continue;
    if (std::all_of(p.holes.begin(), p.holes.end(), [&](const RatRing& h) { return locate(h, z) == Location::Outside; })) {
      return true;
    }
  }
  return false;
}

// Does the closed segment [a, b] meet int(U)? It is cut wherever it meets U's boundary; between
// two consecutive cuts it lies wholly inside U, outside or along the boundary, so the midpoint of
// each piece decides (and the ends for themselves). All exact; O(|U|) per piece.
bool meets_interior(const RatPolygonSet& u, const RatPoint& a, const RatPoint& b) {
  std::vector<RatPoint> cuts{a, b};
  auto ring = [&](const RatRing& r) {
    for (std::size_t i = 0; i < r.size(); ++i) {
      const SegmentIntersection x = intersect_segments(a, b, r[i], r[(i + 1) % r.size()]);
      if (x.kind == SegmentMeet::Disjoint) continue;
      cuts.push_back(x.first);
      if (x.kind == SegmentMeet::Overlap) cuts.push_back(x.second);
    }
  };
  for (const RatPolygonWithHoles& p : u) {
    ring(p.outer);
    for (const RatRing& h : p.holes) ring(h);
  }
  // Collinear points sort along the segment in lexicographic order.
  std::sort(cuts.begin(), cuts.end(), RatPointLess{});
  cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());
  if (inside(u, cuts.front()) || inside(u, cuts.back())) return true;
  for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
    if (inside(u, midpoint(cuts[k], cuts[k + 1]))) return true;
  }
  return false;
}

}  // namespace

Result<SumResult> minkowski_sum(const RatPolygonSet& p, const PointOrSegment& q, const SumOptions& options) {
  SumResult result;
  SumStats& stats = result.stats;
  stats.path = SumPath::Rational;
  stats.method_run = SumMethod::Decomposition;
  stats.decomposition_p_run = DecompositionMethod::Slab;
  KernelCounters counters;
  const CounterScope counting(&counters);
  const BudgetScope limits(options.budget);
  const Stage whole(q.is_point() ? "computing P + a point" : "computing P + a segment");

  // Members may overlap or share edges: the union's members meet at most at points, so its
  // interior is the union of theirs (the tight test needs that).
  auto t0 = std::chrono::steady_clock::now();
  const RatPolygonSet u = boolean_operation(p, {}, BooleanOp::Union).polygons;
  if (q.is_point()) {
    result.polygons = translated(u, q.a);  // translation keeps the canonical form
    stats.ms_union = detail::ms_since(t0);
    result.has_tight_set = options.tight_set;  // int(P + a) = int(P) + a: nothing is tight
    detail::finish_stats(result, counters);
    return result;
  }
  std::vector<ConvexPiece> pieces;
  for (const RatPolygonWithHoles& poly : u) {
    std::vector<ConvexPiece> more = decompose_detail::rational_slab(poly);
    pieces.insert(pieces.end(), std::make_move_iterator(more.begin()), std::make_move_iterator(more.end()));
  }
  stats.ms_decompose = detail::ms_since(t0);
  stats.pieces_p = pieces.size();
  stats.pieces_q = 1;

  t0 = std::chrono::steady_clock::now();
  const ConvexPiece segment{q.a, q.b};
  std::vector<ConvexPiece> sums;
  sums.reserve(pieces.size());
  for (const ConvexPiece& piece : pieces) sums.push_back(convex_sum(piece, segment));
  stats.convex_sums = sums.size();
  stats.ms_convex_sums = detail::ms_since(t0);

  detail::unite_sums(sums, options, result);
  if (options.tight_set) {
    result.has_tight_set = true;
    t0 = std::chrono::steady_clock::now();
    const Stage tight("computing the tight set");
    // z - q is the segment [z - b, z - a].
    result.tight = detail::tight_set_of_convex(sums, [&](const RatPoint& z) { return meets_interior(u, z - q.b, z - q.a); });
    stats.ms_tight = detail::ms_since(t0);
  }
  detail::finish_stats(result, counters);
  if (options.keep_details) {
    result.pieces_p = std::move(pieces);
    result.pieces_q = {segment};
  }
  return result;
}

}  // namespace msum
