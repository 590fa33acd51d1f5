// SPDX-License-Identifier: Apache-2.0
// The tight set T = int(P + Q) \ (int(P) + Q) of a sum, from the arrangement of the convex sums.
//
// int(P) + Q is the union of the open convex sums int(P_i + Q_j): z lies in it iff int(P) and
// int(z - Q) overlap, iff (the chords having no area) some int(P_i) and int(z - Q_j) overlap, iff
// z is in int(P_i) + int(Q_j) = int(P_i + Q_j). So a point is tight when it has covered faces all
// around it in the arrangement of the sums and lies in no sum's interior. Faces are never tight
// (their points are interior to the sums covering them); an open arrangement edge is tight or not
// as a whole (no sum's boundary crosses it), so its midpoint decides; vertices are tested
// themselves. Tight edges are joined into maximal segments; tight vertices on none of them are
// the isolated points. Edges whose weights cancel (two sums abutting along a segment) are kept in
// the arrangement: that is where tight segments live.
#include <algorithm>
#include <cmath>

#include "msum/arrangement.hpp"
#include "msum/kernel_metrics.hpp"
#include "msum/sum.hpp"
#include "sum/exact_box.hpp"
#include "sum/pipeline.hpp"

namespace msum {

namespace {

// Uniform grid over the pieces' boxes, to find the pieces that may contain a point.
class PieceGrid {
 public:
  explicit PieceGrid(const std::vector<ConvexPiece>& pieces) : pieces_(pieces) {
    for (const ConvexPiece& p : pieces) {
      boxes_.push_back(detail::box_of(p));
      all_.add(p);
    }
    all_ = all_.widened();
    n_ = std::max<std::size_t>(1, static_cast<std::size_t>(std::sqrt(static_cast<double>(pieces.size()))));
    cells_.resize(n_ * n_);
    for (std::size_t i = 0; i < pieces.size(); ++i) {
      const auto [x0, y0] = cell(boxes_[i].xlo, boxes_[i].ylo);
      const auto [x1, y1] = cell(boxes_[i].xhi, boxes_[i].yhi);
      for (std::size_t x = x0; x <= x1; ++x)
        for (std::size_t y = y0; y <= y1; ++y) cells_[x * n_ + y].push_back(i);
    }
    // Most queried points lie in some piece: try the pieces with the largest boxes first.
    auto box_area = [&](std::size_t i) { return (boxes_[i].xhi - boxes_[i].xlo) * (boxes_[i].yhi - boxes_[i].ylo); };
    for (std::vector<std::size_t>& cell : cells_) {
      std::sort(cell.begin(), cell.end(), [&](std::size_t a, std::size_t b) { return box_area(a) > box_area(b); });
    }
  }

  /// True when z lies strictly inside some piece.
  bool inside_some_piece(const RatPoint& z) const {
    if (!all_.contains(z.fx(), z.fy())) return false;
    const auto [x, y] = cell(z.fx(), z.fy());
    for (std::size_t i : cells_[x * n_ + y]) {
      if (!boxes_[i].contains(z.fx(), z.fy())) continue;
      const ConvexPiece& p = pieces_[i];
      bool inside = true;
      for (std::size_t k = 0; k < p.size() && inside; ++k) {
        inside = orientation(p[k], p[(k + 1) % p.size()], z) == Sign::Positive;
      }
      if (inside) return true;
    }
    return false;
  }

 private:
  std::pair<std::size_t, std::size_t> cell(double x, double y) const {
    auto index = [&](double v, double lo, double hi) {
      const double t = hi > lo ? (v - lo) / (hi - lo) : 0.0;
      return std::min(n_ - 1, static_cast<std::size_t>(std::max(0.0, t) * static_cast<double>(n_)));
    };
    return {index(x, all_.xlo, all_.xhi), index(y, all_.ylo, all_.yhi)};
  }

  const std::vector<ConvexPiece>& pieces_;
  std::vector<detail::Box> boxes_;
  detail::Box all_;
  std::size_t n_ = 1;
  std::vector<std::vector<std::size_t>> cells_;
};

}  // namespace

namespace detail {

TightSet tight_set_of_map(const PlanarMap& map, const std::vector<char>& in_sum, const std::vector<ConvexPiece>& sums,
                          bool both_ways_only) {
  const std::vector<RatPoint>& v = map.vertices();
  const auto& he = map.halfedges();
  const PieceGrid grid(sums);
  std::vector<char> all_in(v.size(), 1), has_edge(v.size(), 0);
  for (const auto& h : he) {
    has_edge[h.origin] = 1;
    if (!in_sum[h.face]) all_in[h.origin] = 0;
  }
  std::vector<char> tight_edge(map.edge_count(), 0), on_tight_edge(v.size(), 0);
  for (std::uint32_t e = 0; e < map.edge_count(); ++e) {
    if (!in_sum[he[2 * e].face] || !in_sum[he[2 * e + 1].face]) continue;
    if (both_ways_only && (map.forward(e, 0) == 0 || map.backward(e, 0) == 0)) continue;
    const std::uint32_t a = he[2 * e].origin, b = he[2 * e + 1].origin;
    if (grid.inside_some_piece(midpoint(v[a], v[b]))) continue;
    tight_edge[e] = 1;
    on_tight_edge[a] = on_tight_edge[b] = 1;
  }
  std::vector<char> tight_vertex(v.size(), 0);
  for (std::uint32_t i = 0; i < v.size(); ++i) {
    tight_vertex[i] = has_edge[i] && all_in[i] && !on_tight_edge[i] && !grid.inside_some_piece(v[i]);
  }
  return map.points_and_segments(tight_edge, tight_vertex);
}

}  // namespace detail

TightSet tight_set_of_convex(const std::vector<ConvexPiece>& pieces) {
  TightSet out;
  if (pieces.empty()) return out;
  std::vector<const RatRing*> rings;
  for (const ConvexPiece& p : pieces) rings.push_back(&p);
  const Arrangement arr(rings, /*keep_cancelled=*/true);
  std::vector<char> covered(arr.faces().size());
  for (std::uint32_t f = 0; f < covered.size(); ++f) covered[f] = arr.winding(f, 0) > 0;
  out = detail::tight_set_of_map(arr, covered, pieces, /*both_ways_only=*/false);
  return out;
}

}  // namespace msum
