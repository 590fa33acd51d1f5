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
#include <cstdint>
#include <functional>
#include <unordered_map>

#include "msum/arrangement.hpp"
#include "msum/kernel_metrics.hpp"
#include "msum/sum.hpp"
#include "sum/exact_box.hpp"
#include "sum/pipeline.hpp"

namespace msum {

namespace {

// A convex piece strictly contains z.
bool strictly_inside(const ConvexPiece& p, const RatPoint& z) {
  for (std::size_t k = 0; k < p.size(); ++k) {
    if (orientation(p[k], p[(k + 1) % p.size()], z) != Sign::Positive) return false;
  }
  return true;
}

// A uniform grid of about n cells over n boxes (widened past the doubles' error); each cell lists
// the boxes that meet it, largest first (most queried points lie in some piece: big ones first).
class BoxGrid {
 public:
  explicit BoxGrid(const std::vector<ConvexPiece>& pieces) {
    for (const ConvexPiece& p : pieces) {
      boxes_.push_back(detail::box_of(p));
      all_.add(p);
    }
    all_ = all_.widened();
    n_ = std::max<std::size_t>(1, static_cast<std::size_t>(std::sqrt(static_cast<double>(pieces.size()))));
    cells_.resize(n_ * n_);
    for (std::size_t i = 0; i < boxes_.size(); ++i) {
      for_cells(boxes_[i], [&](std::vector<std::size_t>& cell) { cell.push_back(i); });
    }
    auto area = [&](std::size_t i) { return (boxes_[i].xhi - boxes_[i].xlo) * (boxes_[i].yhi - boxes_[i].ylo); };
    for (std::vector<std::size_t>& cell : cells_) {
      std::sort(cell.begin(), cell.end(), [&](std::size_t a, std::size_t b) { return area(a) > area(b); });
    }
    seen_.assign(boxes_.size(), 0);
  }

  const detail::Box& box(std::size_t i) const { return boxes_[i]; }
  const detail::Box& all() const { return all_; }

  /// The boxes of the cell holding (x, y), largest first.
  const std::vector<std::size_t>& at(double x, double y) const {
    const auto [cx, cy] = cell(x, y);
    return cells_[cx * n_ + cy];
  }

  /// Calls visit(i) once for every box i meeting `query` until it returns true; true if one did.
  template <class Visit>
  bool any_meeting(const detail::Box& query, Visit&& visit) {
    if (query.disjoint(all_)) return false;
    ++stamp_;
    bool found = false;
    for_cells(query, [&](std::vector<std::size_t>& cell) {
      for (std::size_t i : cell) {
        if (found || seen_[i] == stamp_) continue;  // met in an earlier cell of this query
        seen_[i] = stamp_;
        if (!query.disjoint(boxes_[i]) && visit(i)) found = true;
      }
    });
    return found;
  }

 private:
  std::pair<std::size_t, std::size_t> cell(double x, double y) const {
    auto index = [&](double v, double lo, double hi) {
      const double t = hi > lo ? (v - lo) / (hi - lo) : 0.0;
      return std::min(n_ - 1, static_cast<std::size_t>(std::max(0.0, std::min(1.0, t)) * static_cast<double>(n_)));
    };
    return {index(x, all_.xlo, all_.xhi), index(y, all_.ylo, all_.yhi)};
  }

  template <class F>
  void for_cells(const detail::Box& b, F&& f) {
    const auto [x0, y0] = cell(b.xlo, b.ylo);
    const auto [x1, y1] = cell(b.xhi, b.yhi);
    for (std::size_t x = x0; x <= x1; ++x)
      for (std::size_t y = y0; y <= y1; ++y) f(cells_[x * n_ + y]);
  }

  std::vector<detail::Box> boxes_;
  detail::Box all_;
  std::size_t n_ = 1;
  std::vector<std::vector<std::size_t>> cells_;
  std::vector<std::size_t> seen_;  // per box: the last query that met it
  std::size_t stamp_ = 0;
};

// Finds the pieces that may contain a point through the grid of their boxes.
class PieceGrid {
 public:
  explicit PieceGrid(const std::vector<ConvexPiece>& pieces) : pieces_(pieces), grid_(pieces) {}

  /// True when z lies strictly inside some piece.
  bool inside_some_piece(const RatPoint& z) const {
    if (!grid_.all().contains(z.fx(), z.fy())) return false;
    for (std::size_t i : grid_.at(z.fx(), z.fy())) {
      if (grid_.box(i).contains(z.fx(), z.fy()) && strictly_inside(pieces_[i], z)) return true;
    }
    return false;
  }

 private:
  const std::vector<ConvexPiece>& pieces_;
  BoxGrid grid_;
};

// The open sums int(P_i + Q_j) of two decompositions, made only where a query needs them: a
// point z can lie in P_i + Q_j only if z - box(P_i) meets box(Q_j), so each query visits the
// pieces of P and, through a grid over Q's piece boxes, only the pieces of Q near z - P_i; each
// sum is made once, when first needed (most queried points lie in the first sum tried, as the
// largest pieces go first). For the reduced convolution's map, whose candidates are few next to
// the |P| |Q| sums that PieceGrid would need.
class PairSums {
 public:
  PairSums(const std::vector<ConvexPiece>& pp, const std::vector<ConvexPiece>& pq)
      : pp_(detail::cleaned(pp)), pq_(detail::cleaned(pq)), grid_q_(pq) {
    for (const ConvexPiece& p : pp) bp_.push_back(detail::box_of(p));
    order_p_.resize(pp.size());
    for (std::size_t i = 0; i < pp.size(); ++i) order_p_[i] = i;
    auto area = [](const detail::Box& b) { return (b.xhi - b.xlo) * (b.yhi - b.ylo); };
    std::sort(order_p_.begin(), order_p_.end(), [&](std::size_t a, std::size_t b) { return area(bp_[a]) > area(bp_[b]); });
  }

  /// True when z lies strictly inside some P_i + Q_j.
  bool inside_some_sum(const RatPoint& z) {
    // Candidates come in vertex (lexicographic) order, so neighbours often share a sum: the last
    // few that held a point are tried first, most recent first.
    for (std::size_t k = 0; k < recent_count_; ++k) {
      if (strictly_inside(*recent_[k], z)) {
        std::rotate(recent_, recent_ + k, recent_ + k + 1);  // to the front
        return true;
      }
    }
    const double x = z.fx(), y = z.fy();
    for (std::size_t i : order_p_) {
      const detail::Box& b = bp_[i];
      // z - box(P_i), widened past the rounding of the subtractions (relative to their operands,
      // not to the result) and of z's own approximation.
      const double mx = (std::fabs(x) + std::fabs(b.xlo) + std::fabs(b.xhi)) * 0x1p-40 + 0x1p-1000;
      const double my = (std::fabs(y) + std::fabs(b.ylo) + std::fabs(b.yhi)) * 0x1p-40 + 0x1p-1000;
      const detail::Box near{x - b.xhi - mx, x - b.xlo + mx, y - b.yhi - my, y - b.ylo + my};
      const bool hit = grid_q_.any_meeting(near, [&](std::size_t j) {
        const ConvexPiece& s = sum(i, j);
        if (!strictly_inside(s, z)) return false;
        remember(&s);
        return true;
      });
      if (hit) return true;
    }
    return false;
  }

 private:
  std::uint64_t key(std::size_t i, std::size_t j) const { return static_cast<std::uint64_t>(i) * pq_.size() + j; }

  const ConvexPiece& sum(std::size_t i, std::size_t j) {
    auto it = made_.find(key(i, j));
    if (it == made_.end()) it = made_.emplace(key(i, j), detail::convex_sum_of_clean(pp_[i], pq_[j])).first;
    return it->second;  // a node's value stays where it is when the map rehashes
  }

  // The sum that held the last point goes to the front of the recent ones.
  void remember(const ConvexPiece* s) {
    if (recent_count_ < kRecent) ++recent_count_;
    std::copy_backward(recent_, recent_ + recent_count_ - 1, recent_ + recent_count_);
    recent_[0] = s;
  }

  const std::vector<ConvexPiece> pp_, pq_;  // cleaned once: each takes part in many sums
  std::vector<detail::Box> bp_;
  BoxGrid grid_q_;
  std::vector<std::size_t> order_p_;
  std::unordered_map<std::uint64_t, ConvexPiece> made_;
  static constexpr std::size_t kRecent = 4;
  const ConvexPiece* recent_[kRecent] = {};
  std::size_t recent_count_ = 0;
};

// What the map offers as tight: edges with the sum on both sides (for the reduced convolution,
// only edges that segments run along both ways) and vertices with the sum all around.
struct Candidates {
  std::vector<char> edge, vertex;
  std::size_t count = 0;
};

Candidates candidates_of(const PlanarMap& map, const std::vector<char>& in_sum, bool both_ways_only) {
  const auto& he = map.halfedges();
  Candidates c;
  c.edge.assign(map.edge_count(), 0);
  c.vertex.assign(map.vertices().size(), 0);
  std::vector<char> all_in(map.vertices().size(), 1);
  for (const auto& h : he) {
    c.vertex[h.origin] = 1;
    if (!in_sum[h.face]) all_in[h.origin] = 0;
  }
  for (std::size_t i = 0; i < c.vertex.size(); ++i) {
    c.vertex[i] = c.vertex[i] && all_in[i];
    c.count += c.vertex[i];
  }
  for (std::uint32_t e = 0; e < map.edge_count(); ++e) {
    if (!in_sum[he[2 * e].face] || !in_sum[he[2 * e + 1].face]) continue;
    if (both_ways_only && (map.forward(e, 0) == 0 || map.backward(e, 0) == 0)) continue;
    c.edge[e] = 1;
    ++c.count;
  }
  return c;
}

// The tight set among the candidates, with `inside` deciding whether a point lies in int(P) + Q.
template <class InsideSomeSum>
TightSet tight_of_map(const PlanarMap& map, Candidates c, InsideSomeSum&& inside) {
  const std::vector<RatPoint>& v = map.vertices();
  const auto& he = map.halfedges();
  std::vector<char> on_tight_edge(v.size(), 0);
  for (std::uint32_t e = 0; e < map.edge_count(); ++e) {
    if (!c.edge[e]) continue;
    const std::uint32_t a = he[2 * e].origin, b = he[2 * e + 1].origin;
    if (inside(midpoint(v[a], v[b]))) {
      c.edge[e] = 0;
      continue;
    }
    on_tight_edge[a] = on_tight_edge[b] = 1;
  }
  for (std::uint32_t i = 0; i < v.size(); ++i) c.vertex[i] = c.vertex[i] && !on_tight_edge[i] && !inside(v[i]);
  return map.points_and_segments(c.edge, c.vertex);
}

}  // namespace

namespace detail {

TightSet tight_set_of_map(const PlanarMap& map, const std::vector<char>& in_sum, const std::vector<ConvexPiece>& sums,
                          bool both_ways_only) {
  const PieceGrid grid(sums);
  return tight_of_map(map, candidates_of(map, in_sum, both_ways_only), [&](const RatPoint& z) { return grid.inside_some_piece(z); });
}

TightSet tight_set_of_map(const PlanarMap& map, const std::vector<char>& in_sum,
                          const std::function<std::pair<std::vector<ConvexPiece>, std::vector<ConvexPiece>>()>& pieces,
                          bool both_ways_only) {
  Candidates c = candidates_of(map, in_sum, both_ways_only);
  if (c.count == 0) return {};  // no decomposition needed
  const auto [pieces_p, pieces_q] = pieces();
  PairSums sums(pieces_p, pieces_q);
  return tight_of_map(map, std::move(c), [&](const RatPoint& z) { return sums.inside_some_sum(z); });
}

TightSet tight_set_of_convex(const std::vector<ConvexPiece>& sums, const std::function<bool(const RatPoint&)>& in_c) {
  if (sums.empty()) return {};
  std::vector<const RatRing*> rings;
  for (const ConvexPiece& p : sums) rings.push_back(&p);
  const Arrangement arr(rings, /*keep_cancelled=*/true);
  std::vector<char> covered(arr.faces().size());
  for (std::uint32_t f = 0; f < covered.size(); ++f) covered[f] = arr.winding(f, 0) > 0;
  const PieceGrid grid(sums);
  return tight_of_map(arr, candidates_of(arr, covered, false),
                      [&](const RatPoint& z) { return grid.inside_some_piece(z) || in_c(z); });
}

}  // namespace detail

TightSet tight_set_of_convex(const std::vector<ConvexPiece>& pieces) {
  // Operands with interiors: the open sums make up int(P) + Q, nothing more to test.
  return detail::tight_set_of_convex(pieces, [](const RatPoint&) { return false; });
}

}  // namespace msum
