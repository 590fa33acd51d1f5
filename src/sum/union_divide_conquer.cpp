// SPDX-License-Identifier: Apache-2.0
// Union of convex pieces by divide and conquer (paper Section 2, Remark 1) and incrementally.
//
// Divide and conquer: unite the two halves of the piece list recursively and merge their
// boundaries in one arrangement; intersections inside either half's union are never built.
// Groups of at most kLeafPieces pieces go into one arrangement directly. The pipeline lists the
// sums P_i + Q_j with j varying fastest, so neighbours in the list overlap (a Hilbert order of
// the pieces was tried and was slower on fork and star).
// Incremental: add pieces one at a time to the running union, in a seeded random order (the
// paper's incremental union algorithm). Both merge with the same exact arrangement as the
// arrangement algorithm, on the boundary rings only.
#include <algorithm>
#include <cmath>
#include <random>

#include "msum/sum.hpp"
#include "sum/union_rings.hpp"

namespace msum {

namespace {

// The largest arrangement built (by vertices) and how many were built.
struct MergeStats {
  detail::ArrangementSize largest;
  std::size_t merges = 0;
  void note(const detail::ArrangementSize& s) {
    if (s.vertices > largest.vertices) largest = s;
    ++merges;
  }
};

std::vector<RatRing> merge(std::vector<RatRing> a, std::vector<RatRing> b, MergeStats& ms) {
  if (detail::box_of(a).disjoint(detail::box_of(b))) {
    // Disjoint boxes: the union is both ring sets as they are.
    for (RatRing& r : b) a.push_back(std::move(r));
    return a;
  }
  std::vector<const RatRing*> all;
  all.reserve(a.size() + b.size());
  for (const RatRing& r : a) all.push_back(&r);
  for (const RatRing& r : b) all.push_back(&r);
  detail::ArrangementSize size;
  std::vector<RatRing> out = detail::union_rings(all, &size);
  ms.note(size);
  return out;
}

// Below this many pieces, one arrangement of all of them is cheaper than more merges.
constexpr std::size_t kLeafPieces = 4;

std::vector<RatRing> unite(const std::vector<ConvexPiece>& pieces, std::size_t lo, std::size_t hi, MergeStats& ms) {
  if (hi - lo == 1) return {pieces[lo]};  // a convex sum is already its own boundary
  if (hi - lo <= kLeafPieces) {
    std::vector<const RatRing*> group;
    for (std::size_t i = lo; i < hi; ++i) group.push_back(&pieces[i]);
    detail::ArrangementSize size;
    std::vector<RatRing> out = detail::union_rings(group, &size);
    ms.note(size);
    return out;
  }
  const std::size_t mid = lo + (hi - lo) / 2;
  return merge(unite(pieces, lo, mid, ms), unite(pieces, mid, hi, ms), ms);
}

void fill_stats(SumStats* stats, const std::vector<ConvexPiece>& pieces, const MergeStats& ms) {
  if (!stats) return;
  std::size_t total = 0;
  for (const ConvexPiece& p : pieces) total += p.size();
  stats->input_segments = total;
  stats->arrangement_vertices = ms.largest.vertices;
  stats->arrangement_edges = ms.largest.edges;
  stats->arrangement_faces = ms.largest.faces;
  stats->union_merges = ms.merges;
}

}  // namespace

std::vector<RatPolygonWithHoles> union_divide_conquer(const std::vector<ConvexPiece>& pieces, SumStats* stats) {
  if (pieces.empty()) return {};
  MergeStats ms;
  std::vector<RatRing> rings = unite(pieces, 0, pieces.size(), ms);
  fill_stats(stats, pieces, ms);
  return detail::assemble_polygons(std::move(rings));
}

std::vector<RatPolygonWithHoles> union_incremental(const std::vector<ConvexPiece>& pieces, SumStats* stats,
                                                   std::uint64_t seed) {
  if (pieces.empty()) return {};
  std::vector<std::size_t> order(pieces.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::mt19937_64 rng(seed);
  for (std::size_t i = order.size(); i > 1; --i) std::swap(order[i - 1], order[rng() % i]);
  MergeStats ms;
  std::vector<RatRing> current = detail::union_rings({&pieces[order[0]]});
  for (std::size_t k = 1; k < order.size(); ++k) current = merge(std::move(current), {pieces[order[k]]}, ms);
  fill_stats(stats, pieces, ms);
  return detail::assemble_polygons(std::move(current));
}

}  // namespace msum
