// SPDX-License-Identifier: Apache-2.0
// Monotone partition of a polygon with holes by a plane sweep (de Berg et al., Section 3.2), O(n log n).
//
// Source: de Berg, Cheong, van Kreveld, Overmars, Computational Geometry: Algorithms and
// Applications, 3rd ed., Section 3.2 (MakeMonotone and its five vertex handlers). The sweep goes
// from top to bottom in the order of `above` (y, then smaller x first), which is the order of the
// plane sheared by an infinitesimal amount: no two vertices share a sweep line, horizontal edges
// need no special case. Holes are handled as they come: the handlers only look at the two ring
// neighbours of a vertex, and the region lies to the left of every ring edge on every ring.
//
// Steps: (1) sort the vertices by `above`; two at the same point mean touching rings (nothing is
// returned); (2) per vertex, its kind: start / split (both neighbours below, left / right turn),
// end / merge (both above), regular otherwise (a straight vertex is always regular: its
// neighbours lie on opposite sides); (3) the handlers, with a status of every edge crossing the
// sweep line ordered west to east, and for each downward edge (the region east of it) its helper.
// The status keeps the upward edges as well, only so that a vertex lying inside any edge is seen
// (touching rings: nothing is returned); the edge found west of a split, merge or right-chain
// vertex is always downward (the region lies just west of such a vertex).
//
// Predicates: the order of two edges crossing the sweep line, and of a vertex and an edge, is one
// grid orientation: for a downward edge a -> b and a point p strictly between them in the sweep
// order, p lies east of it exactly when orientation(a, b, p) > 0 (the shear keeps orientations).
// Of two edges the one whose upper end comes later is compared at that end. Exact in __int128.
// Complexity: O(n log n) time, O(n) space.
#include <algorithm>
#include <set>

#include "decompose/decompose_internal.hpp"
#include "decompose/monotone.hpp"
#include "kernel/budget_tick.hpp"

namespace msum::decompose_detail {

namespace {

struct Touching {};  // two rings meet: a vertex on an edge of another ring

enum class Kind { Start, Split, End, Merge, LeftChain, RightChain };

class Sweep {
 public:
  explicit Sweep(const RingVertices& rings)
      : rings_(rings), status_(EdgeOrder{this}), where_(rings.size()), helper_(rings.size(), 0), merge_(rings.size(), 0) {}

  std::optional<std::vector<VertexPair>> run() {
    const std::size_t n = rings_.size();
    std::vector<std::size_t> order(n);
    for (std::size_t v = 0; v < n; ++v) order[v] = v;
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return above(pt(a), pt(b)); });
    for (std::size_t k = 1; k < n; ++k) {
      if (pt(order[k - 1]) == pt(order[k])) return std::nullopt;  // rings touch at a vertex
    }
    try {
      for (std::size_t v : order) {
        detail::budget_tick();
        handle(v);
      }
    } catch (const Touching&) {
      return std::nullopt;
    }
    return std::move(diagonals_);
  }

 private:
  // Edge e runs from vertex e to next[e]; its upper and lower ends in the sweep order.
  std::size_t upper(std::size_t e) const { return above(pt(e), pt(rings_.next[e])) ? e : rings_.next[e]; }
  std::size_t lower(std::size_t e) const { return above(pt(e), pt(rings_.next[e])) ? rings_.next[e] : e; }
  bool downward(std::size_t e) const { return above(pt(e), pt(rings_.next[e])); }
  const Point& pt(std::size_t v) const { return rings_.points[v]; }

  // Sign of p against the edge directed downward: Positive when p lies east of it.
  Sign side(std::size_t e, const Point& p) const { return orientation(pt(upper(e)), pt(lower(e)), p); }

  struct EdgeOrder {
    using is_transparent = void;
    const Sweep* sweep;
    bool operator()(std::size_t e, std::size_t f) const { return sweep->west_of(e, f); }
    // Point queries: an edge strictly west of the point, or the point strictly west of the edge.
    bool operator()(std::size_t e, const Point& p) const { return sweep->side(e, p) == Sign::Positive; }
    bool operator()(const Point& p, std::size_t e) const { return sweep->side(e, p) == Sign::Negative; }
  };

  // Both edges cross the current sweep line and do not cross each other.
  bool west_of(std::size_t e, std::size_t f) const {
    if (e == f) return false;
    const std::size_t ue = upper(e), uf = upper(f);
    bool west = false;
    if (ue == uf) {
      west = check(side(f, pt(lower(e)))) == Sign::Negative;  // same upper end: the lower ends decide
    } else if (above(pt(uf), pt(ue))) {
      west = check(side(f, pt(ue))) == Sign::Negative;  // e starts later: its upper end against f
    } else {
      west = check(side(e, pt(uf))) == Sign::Positive;  // f starts later: its upper end against e
    }
    return west;
  }
  // A vertex on the line of an edge it lies beside in the sweep order lies on that edge.
  static Sign check(Sign s) {
    if (s == Sign::Zero) throw Touching{};
    return s;
  }

  Kind kind(std::size_t v) const {
    const Point &u = pt(rings_.prev[v]), &p = pt(v), &w = pt(rings_.next[v]);
    const bool u_above = above(u, p), w_above = above(w, p);
    if (u_above != w_above) return u_above ? Kind::LeftChain : Kind::RightChain;
    const Sign turn = orientation(u, p, w);
    MSUM_CHECK(turn != Sign::Zero);  // both neighbours on one side and collinear: a spike (invalid input)
    if (u_above) return turn == Sign::Positive ? Kind::End : Kind::Merge;
    return turn == Sign::Positive ? Kind::Start : Kind::Split;
  }

  void insert(std::size_t e) { where_[e] = status_.insert(e).first; }
  void erase(std::size_t e) { status_.erase(where_[e]); }
  void diagonal(std::size_t a, std::size_t b) { diagonals_.emplace_back(std::min(a, b), std::max(a, b)); }
  void connect_if_merge(std::size_t v, std::size_t e) {
    if (merge_[helper_[e]]) diagonal(v, helper_[e]);
  }

  // The downward edge directly west of v (after the edges ending at v left the status). Also
  // throws Touching when v lies on an edge of the status.
  std::size_t west_edge(std::size_t v) {
    const Point& p = pt(v);
    auto it = status_.lower_bound(p);
    if (it != status_.end() && side(*it, p) == Sign::Zero) throw Touching{};
    MSUM_CHECK(it != status_.begin());
    const std::size_t e = *std::prev(it);
    MSUM_CHECK(downward(e));
    return e;
  }
  void check_free(std::size_t v) {
    const Point& p = pt(v);
    auto it = status_.lower_bound(p);
    if (it != status_.end() && side(*it, p) == Sign::Zero) throw Touching{};
  }

  void handle(std::size_t v) {
    const std::size_t in = rings_.prev[v];  // the edge prev -> v
    const std::size_t out = v;              // the edge v -> next
    switch (kind(v)) {
      case Kind::Start:
        check_free(v);
        insert(in);
        insert(out);
        helper_[out] = v;
        break;
      case Kind::Split: {
        const std::size_t j = west_edge(v);
        diagonal(v, helper_[j]);
        helper_[j] = v;
        insert(in);
        insert(out);
        helper_[out] = v;
        break;
      }
      case Kind::End:
        connect_if_merge(v, in);
        erase(in);
        erase(out);
        check_free(v);
        break;
      case Kind::Merge: {
        merge_[v] = 1;
        connect_if_merge(v, in);
        erase(in);
        erase(out);
        const std::size_t j = west_edge(v);
        connect_if_merge(v, j);
        helper_[j] = v;
        break;
      }
      case Kind::LeftChain:  // the region lies east of v: `in` comes down to v, `out` leaves down
        connect_if_merge(v, in);
        erase(in);
        check_free(v);
        insert(out);
        helper_[out] = v;
        break;
      case Kind::RightChain: {  // the region lies west of v: `out` comes down to v from above
        erase(out);
        const std::size_t j = west_edge(v);
        connect_if_merge(v, j);
        helper_[j] = v;
        insert(in);
        break;
      }
    }
  }

  const RingVertices& rings_;
  std::set<std::size_t, EdgeOrder> status_;
  std::vector<std::set<std::size_t, EdgeOrder>::iterator> where_;
  std::vector<std::size_t> helper_;
  std::vector<char> merge_;
  std::vector<VertexPair> diagonals_;
};

}  // namespace

RingVertices ring_vertices(const PolygonWithHoles& polygon) {
  RingVertices rv;
  auto add = [&rv](const Ring& ring) {
    const std::size_t base = rv.points.size(), n = ring.size();
    for (std::size_t i = 0; i < n; ++i) {
      rv.points.push_back(ring[i]);
      rv.next.push_back(base + (i + 1) % n);
      rv.prev.push_back(base + (i + n - 1) % n);
    }
  };
  add(polygon.outer().vertices());
  for (const Polygon& hole : polygon.holes()) add(hole.vertices());
  return rv;
}

std::optional<std::vector<VertexPair>> monotone_diagonals(const RingVertices& rings) { return Sweep(rings).run(); }

}  // namespace msum::decompose_detail
