// SPDX-License-Identifier: Apache-2.0
// Union of convex pieces by divide and conquer (paper Section 2, Remark 1) and incrementally.
//
// Divide and conquer: consecutive sums are first folded into groups (each sum merged into the
// running group while the group's boundary has at most kGroupVertices vertices), then the groups
// are united by halves; intersections inside a group's or a half's union are never built twice.
// A merge cuts and classifies only the edges near the other part (unite_regions,
// region_union.cpp): no faces, and edges far from it pass through untouched. The pipeline lists
// the sums P_i + Q_j with j varying fastest, so neighbours in the list overlap and share edges,
// and a sum inserted into its group touches the group only near its own edges. Measured
// (instructions of the union stage, bench/union_instructions.sh): groups of at most 192 vertices
// cost 0.36-1.12 (median 0.82) of halves all the way down to single sums on the bench pairs,
// and halves all the way down cost less than one planar map per group of 2, 4 or 8 sums.
// A Hilbert order, and kd orders of the sums or of the P pieces, cost more on most bench pairs.
// Incremental: add pieces one at a time to the running union, in a seeded random order (the
// paper's incremental union algorithm), by the same merge: each insertion cuts only the edges
// of the running union near the new piece. Edges keep their convex-sum lines throughout.
#include <algorithm>
#include <cmath>
#include <random>

#include "msum/sum.hpp"
#include "sum/union_boundary.hpp"

namespace msum {

namespace {

using detail::Boundary;

// The largest arrangement built (by vertices) and how many were built; also the progress
// shown by a limit's message ("merge 12").
struct MergeStats {
  detail::ArrangementSize largest;
  std::size_t merges = 0;
  Stage* stage = nullptr;
  RegionUnionWorkspace workspace;  // the merges' arrays, reused from merge to merge
  std::size_t total = 0;  // merges to come when known (incremental), else 0
  void note(const detail::ArrangementSize& s) {
    if (s.vertices > largest.vertices) largest = s;
    ++merges;
  }
  void starting() {
    if (stage) stage->at(merges + 1, total);
  }
};

Boundary merge(Boundary a, Boundary b, const detail::SumLines& lines, MergeStats& ms) {
  if (a.box.disjoint(b.box)) {
    // Disjoint boxes: the union's boundary is both boundaries as they are.
    a.append(b, 0);  // rings from both keep meeting at common vertices only
    return a;
  }
  detail::ArrangementSize size;
  ms.starting();
  Boundary out = detail::unite_two(a, b, lines, &size, &ms.workspace);
  ms.note(size);
  return out;
}

// Unites parts[lo, hi) by halves.
Boundary unite(std::vector<Boundary>& parts, const detail::SumLines& lines, std::size_t lo, std::size_t hi,
               MergeStats& ms) {
  if (hi - lo == 1) return std::move(parts[lo]);
  const std::size_t mid = lo + (hi - lo) / 2;
  return merge(unite(parts, lines, lo, mid, ms), unite(parts, lines, mid, hi, ms), lines, ms);
}

// A group takes the next sum while its boundary has at most this many vertices: an insertion
// copies the group's boundary, so this bounds the cost of each one.
constexpr std::size_t kGroupVertices = 192;

// Consecutive sums folded into groups, one sum at a time (each cuts only the group's edges near
// it), then the groups united by halves.
Boundary unite_sums(const std::vector<ConvexPiece>& pieces, const detail::SumLines& lines, MergeStats& ms) {
  std::vector<Boundary> groups;
  Boundary group = detail::piece_boundary(lines, pieces, 0);
  for (std::size_t k = 1; k < pieces.size(); ++k) {
    if (group.rings.vertices.size() > kGroupVertices) {
      groups.push_back(std::move(group));
      group = detail::piece_boundary(lines, pieces, k);
    } else {
      group = merge(std::move(group), detail::piece_boundary(lines, pieces, k), lines, ms);
    }
  }
  groups.push_back(std::move(group));
  return unite(groups, lines, 0, groups.size(), ms);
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
  const detail::SumLines lines(pieces);
  Stage stage("merging boundaries", "merge");
  Boundary boundary;
  {
    MergeStats ms;
    ms.stage = &stage;
    boundary = unite_sums(pieces, lines, ms);
    fill_stats(stats, pieces, ms);
  }  // the merges' workspace is freed before the final map is built
  return detail::boundary_polygons(boundary, lines);
}

std::vector<RatPolygonWithHoles> union_incremental(const std::vector<ConvexPiece>& pieces, SumStats* stats,
                                                   std::uint64_t seed) {
  if (pieces.empty()) return {};
  std::vector<std::size_t> order(pieces.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::mt19937_64 rng(seed);
  for (std::size_t i = order.size(); i > 1; --i) std::swap(order[i - 1], order[rng() % i]);
  const detail::SumLines lines(pieces);
  Stage stage("adding pieces", "piece");
  Boundary current = detail::piece_boundary(lines, pieces, order[0]);
  {
    MergeStats ms;
    for (std::size_t k = 1; k < order.size(); ++k) {
      stage.at(k + 1, order.size());
      current = merge(std::move(current), detail::piece_boundary(lines, pieces, order[k]), lines, ms);
    }
    fill_stats(stats, pieces, ms);
  }
  return detail::boundary_polygons(current, lines);
}

}  // namespace msum
