// SPDX-License-Identifier: Apache-2.0
// Minimum number of convex pieces without Steiner points (paper Section 3.2): Keil's dynamic program.
//
// Keil (1985), with the narrowest-pair idea of Keil and Snoeyink (2002). Positions of the vertex
// ring are counter-clockwise; a piece's corner at a position is convex when convex_turn holds
// (a 180-degree corner is convex, a reflex position of the ring is one whose corner exceeds 180).
// Only diagonals with a reflex end are used: one between two convex positions can be dropped,
// merging its two convex pieces (their angles at each end add up to at most that convex corner),
// so some minimum decomposition avoids them all. Positions are rotated so that position 0 is
// reflex; pairs, views and links are described in keil.hpp.
//
// Sub-problems. For a pair (i, j) (a usable diagonal, or the root (0, n-1)) a decomposition of
// P_ij uses usable diagonals with both ends in [i, j]. Its base piece B = (i = a_0 < a_1 < ... <
// a_t = j) has a step (ring edge or usable diagonal) as every side but j -> i, and each step that is
// a diagonal carries its own, independent, decomposition. Weight = number of pieces. The
// signature is (a, b) = (a_1, a_t-1). Around a position, the step ends are ordered by angle as by
// position (see ring_pieces.cpp), so a larger a makes B narrower at i and a smaller b makes it
// narrower at j; a merge across (i, j) needs convex_turn(x, i, a) (resp. convex_turn(b, j, x)),
// which stays true when B gets narrower. At a convex end the merged corner is at most the ring's
// corner, so there the signature never matters. front(i, j) holds w(i, j), the minimum weight,
// and the signatures of minimum-weight decompositions not dominated by another such (a' >= a
// when i is reflex, b' <= b when j is reflex): one entry, or a staircase when both ends are reflex.
//
// Recurrence, fanning B out from a reflex end i (when only j is reflex, the mirrored view turns j
// into the first end). The side of B after i runs along one line through i, a_1, ..., a_p
// (p >= 1 maximal: the forward link); the vertices a_q, ..., a_t-1 before j on the line j -> i form
// the backward chain (q = t when there is none; d = a_q). Each a_s with p < s < q lies on neither
// line through i, so the open segment i a_s is inside B: a diagonal with a reflex end, in the table.
//   (A) q = p + 1: B is the triangle (i, c = a_p, d) with straight vertices on its sides at i:
//       weight 1 + W(link i..c) + W(c, d) + W(chain d..j).
//   (B) q > p + 1: l = a_q-1 is such a vertex; B = B_l + S, where B_l = (i, a_1, ..., g, l) is the
//       base of a decomposition of P_il and S = (i, l, d, ..., j) is a triangle with straight
//       vertices on the side d -> i: weight w(i, l) + W(l, d) + W(chain d..j).
// W is 0 for a ring edge and w for a diagonal, summed over the steps of a link or chain. B is
// convex iff orientation(i, c, d) > 0 in (A); in (B) iff orientation(i, l, d) > 0 and the merged
// corners are convex: convex_turn(g, l, d) and convex_turn(j, i, a_1). The signature is (a_1, b),
// b the vertex before j (d's chain neighbour, or c resp. l when d = j). Candidates of minimum
// weight, reduced to non-dominated signatures, form front(i, j); w(root) is the answer.
//
// Why minimum-weight prefixes suffice (Keil's lemma). In (B), let D_l be the part of a
// decomposition D of P_ij inside P_il. If weight(D_l) > w(i, l), use a minimum decomposition of
// P_il instead and keep the diagonal (i, l): the new decomposition has at most
// w(i, l) + 1 <= weight(D_l) pieces there (its base is S), so it is no heavier than D, and its
// signature (l, b) dominates (a_1, b) strictly since l > a_1. A non-minimal prefix can thus save
// at most the one diagonal (i, l) by merging, never more, and every non-dominated signature of a
// minimum decomposition of P_ij comes from a minimum-weight prefix. Replacing a prefix signature
// by one that dominates it in front(i, l) keeps both merged corners convex and gives a signature
// at least as good. By induction on j - i every front is exact, and so is w(root).
//
// Complexity. O(n^2) for the views' neighbour lists, then per pair (i, j) fanned from i: for each
// chain vertex d (only j, unless collinear vertices continue the ray i -> j), each step (l, d)
// with a scan of front(i, l). Steps into a convex j come only from reflex positions, so this is
// O(r^2 n F L) overall, F the largest staircase (at most the degree of a reflex position;
// measured: 1.1 on average, at most 5 to 18) and L the longest chain (1 without collinear
// vertices), after the O(r n^2) table; memory O(n^2). Measured on star-like polygons with r = n/5
// notches: about 0.1 s of program at n = 500 and 0.4 s at n = 1000 (the table takes as long
// again). Keil and Snoeyink's bound, O(n + r^2 min(r^2, n)), is not reached by this simpler
// version. Predicates: grid orientations (degree 2, exact in __int128) through convex_turn and
// orientation, and primitive directions (gcd) for the collinear links. Holes are bridged first
// (vertex_ring.cpp, paper footnote 4): the result is the minimum for the bridged ring, not
// necessarily for the polygon with holes.
#include "decompose/keil.hpp"

#include <algorithm>
#include <climits>
#include <numeric>

#include "kernel/budget_tick.hpp"

namespace msum::decompose_detail {

namespace keil {

RingView::RingView(const VertexRing& ring, const DiagonalTable& table, std::size_t shift, bool mirrored)
    : n_(static_cast<int>(ring.size())), mirrored_(mirrored), ring_(&ring), table_(&table) {
  const std::size_t n = ring.size();
  points_.resize(n);
  reflex_.resize(n);
  ring_of_.resize(n);
  for (std::size_t v = 0; v < n; ++v) {
    const std::size_t canonical = mirrored ? n - 1 - v : v;
    ring_of_[v] = (canonical + shift) % n;
    const Point& p = ring.points[ring_of_[v]];
    points_[v] = mirrored ? Point{-p.x, p.y} : p;
    reflex_[v] = ring.reflex[ring_of_[v]] ? 1 : 0;
  }
  lower_.resize(n);
  upper_.resize(n);
  directions_.resize(n);
  for (int u = 0; u < n_; ++u) {
    for (int v = u + 1; v < n_; ++v) {
      if (v == u + 1 || diagonal(u, v)) {
        upper_[static_cast<std::size_t>(u)].push_back(v);
        lower_[static_cast<std::size_t>(v)].push_back(u);
      }
    }
  }
  for (int v = 0; v < n_; ++v) {
    auto& dirs = directions_[static_cast<std::size_t>(v)];
    for (const auto* side : {&lower_[static_cast<std::size_t>(v)], &upper_[static_cast<std::size_t>(v)]}) {
      for (int w : *side) dirs.emplace_back(primitive_direction(point(w) - point(v)), w);
    }
    std::sort(dirs.begin(), dirs.end());
  }
}

bool RingView::usable(std::size_t a, std::size_t b) const {
  return (*table_)(a, b) && (ring_->reflex[a] || ring_->reflex[b]);
}

int RingView::toward(int v, const Point& direction) const {
  const Point key = primitive_direction(direction);
  const auto& dirs = directions_[static_cast<std::size_t>(v)];
  auto it = std::lower_bound(dirs.begin(), dirs.end(), std::make_pair(key, INT_MIN));
  return it != dirs.end() && it->first == key ? it->second : -1;
}

std::size_t first_reflex(const VertexRing& ring) {
  std::size_t s = 0;
  while (s < ring.size() && !ring.reflex[s]) ++s;
  return s;
}

PairIndex::PairIndex(const RingView& forward) : n_(static_cast<std::size_t>(forward.size())), id_(n_ * n_, -1) {
  const int n = forward.size();
  for (int len = 2; len < n; ++len) {
    for (int i = 0; i + len < n; ++i) {
      if (forward.diagonal(i, i + len)) pairs_.emplace_back(i, i + len);
    }
  }
  pairs_.emplace_back(0, n - 1);
  for (std::size_t k = 0; k < pairs_.size(); ++k) {
    id_[static_cast<std::size_t>(pairs_[k].first) * n_ + static_cast<std::size_t>(pairs_[k].second)] = static_cast<int>(k);
  }
}

Links straight_links(const RingView& view, int apex) {
  Links links;
  links.first.assign(static_cast<std::size_t>(view.size()), -1);
  links.prev.assign(static_cast<std::size_t>(view.size()), -1);
  for (int first : view.upper(apex)) {
    int prev = apex, cur = first;
    for (;;) {
      links.first[static_cast<std::size_t>(cur)] = first;
      links.prev[static_cast<std::size_t>(cur)] = prev;
      const int next = view.toward(cur, view.point(cur) - view.point(prev));
      if (next <= cur) break;  // none (-1), or the line turns back in ring order: no piece side
      prev = cur;
      cur = next;
    }
  }
  return links;
}

int chain_next(const RingView& view, int i, int j, int d) {
  const int w = view.toward(d, view.point(j) - view.point(i));
  return w > i && w < d ? w : -1;
}

}  // namespace keil

namespace {

using keil::Links;
using keil::PairIndex;
using keil::RingView;

bool left_turn(const Point& a, const Point& b, const Point& c) { return orientation(a, b, c) == Sign::Positive; }

// One non-dominated signature of front(i, j) and how it was built (view positions of the view
// that computed the pair): type (A) when prefix < 0 (link i..x, step x -> d), else type (B)
// (entry `prefix` of front(i, x), step x -> d); then the chain d..j.
struct Entry {
  int a = -1, b = -1;
  int x = -1, d = -1;
  int prefix = -1;
};

struct Candidate {
  int weight;
  Entry entry;
};

class MinConvex {
 public:
  MinConvex(const VertexRing& ring, const DiagonalTable& table, std::size_t shift)
      : views_{RingView(ring, table, shift, false), RingView(ring, table, shift, true)},
        pairs_(views_[0]),
        weight_(static_cast<std::size_t>(pairs_.count()), -1),
        links_(2) {
    for (auto& f : fronts_) f.resize(static_cast<std::size_t>(pairs_.count()));
    for (auto& l : links_) l.resize(views_[0].size());
  }

  std::vector<Diagonal> run() {
    for (int id = 0; id < pairs_.count(); ++id) {
      detail::budget_tick();
      solve(id);
    }
    return diagonals();
  }

 private:
  int view_of(int id) const { return keil::fan_view(views_[0], pairs_, id); }
  std::pair<int, int> in_view(int id, int view) const { return keil::in_view(pairs_, id, view, views_[0].size()); }

  // W of the step u -> v (view positions, u < v).
  int step_weight(const RingView& view, int u, int v) const {
    if (view.ring_edge(u, v)) return 0;
    const int id = pairs_.id(view, u, v);
    MSUM_CHECK(id >= 0 && weight_[static_cast<std::size_t>(id)] >= 0);
    return weight_[static_cast<std::size_t>(id)];
  }

  struct LinkData {
    Links links;
    std::vector<int> weight;  // W of the link apex..x, memoised (-1: not yet)
  };

  LinkData& links(int view, int apex) {
    LinkData& data = links_[static_cast<std::size_t>(view)][static_cast<std::size_t>(apex)];
    if (data.weight.empty()) {
      data.links = keil::straight_links(views_[view], apex);
      data.weight.assign(static_cast<std::size_t>(views_[view].size()), -1);
    }
    return data;
  }

  // W of the link apex..x: its steps lie strictly inside any pair that asks, so they are solved.
  // Iterative (a link can have as many steps as the ring has vertices): walk back to the apex or
  // to the first memoised vertex, then fill the memos forward.
  int link_weight(int view, int apex, int x) {
    LinkData& data = links(view, apex);
    auto memo = [&](int v) -> int& { return data.weight[static_cast<std::size_t>(v)]; };
    auto prev = [&](int v) { return data.links.prev[static_cast<std::size_t>(v)]; };
    std::vector<int>& chain = chain_scratch_;
    chain.clear();
    for (int v = x; v != apex && memo(v) < 0; v = prev(v)) chain.push_back(v);
    for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
      const int p = prev(*it);
      memo(*it) = step_weight(views_[view], p, *it) + (p == apex ? 0 : memo(p));
    }
    return memo(x);
  }
  std::vector<int> chain_scratch_;

  void solve(int id) {
    const int view = view_of(id);
    const RingView& v = views_[view];
    const auto [i, j] = in_view(id, view);
    std::vector<Candidate> candidates;
    int best = INT_MAX;
    auto offer = [&](int weight, const Entry& e) {
      if (weight > best) return;
      if (weight < best) {
        best = weight;
        candidates.clear();
      }
      candidates.push_back({weight, e});
    };
    LinkData& from_i = links(view, i);
    const Point& pi = v.point(i);
    int chain_weight = 0;    // W(chain d..j)
    int before_j = -1;       // the chain vertex next to j
    for (int d = j; d >= 0;) {
      const Point& pd = v.point(d);
      for (int x : v.lower(d)) {
        if (x <= i || !left_turn(pi, v.point(x), pd)) continue;
        const int tail = step_weight(v, x, d) + chain_weight;
        const int b = d == j ? x : before_j;
        if (from_i.links.first[static_cast<std::size_t>(x)] >= 0) {  // (A)
          offer(1 + link_weight(view, i, x) + tail, {from_i.links.first[static_cast<std::size_t>(x)], b, x, d, -1});
        }
        if (v.diagonal(i, x)) {  // (B)
          const int prefix_id = pairs_.id(v, i, x);
          const std::vector<Entry>& front = fronts_[view][static_cast<std::size_t>(prefix_id)];
          int pick = -1;
          for (std::size_t k = 0; k < front.size(); ++k) {
            const Entry& e = front[k];
            if (convex_turn(v.point(e.b), v.point(x), pd) && convex_turn(pd, pi, v.point(e.a)) &&
                (pick < 0 || e.a > front[static_cast<std::size_t>(pick)].a)) {
              pick = static_cast<int>(k);
            }
          }
          if (pick >= 0) {
            offer(weight_[static_cast<std::size_t>(prefix_id)] + tail,
                  {front[static_cast<std::size_t>(pick)].a, b, x, d, pick});
          }
        }
      }
      const int next = keil::chain_next(v, i, j, d);
      if (next < 0) break;
      chain_weight += step_weight(v, next, d);
      if (d == j) before_j = next;
      d = next;
    }
    MSUM_CHECK(!candidates.empty());  // every sub-polygon has a convex decomposition
    weight_[static_cast<std::size_t>(id)] = best;
    store(id, view, non_dominated(candidates, id == pairs_.root() ? false : v.reflex(j)));
  }

  // Minimum-weight candidates with the largest a, and for a reflex j the staircase over (a, b).
  static std::vector<Entry> non_dominated(std::vector<Candidate>& candidates, bool care_b) {
    std::sort(candidates.begin(), candidates.end(), [](const Candidate& p, const Candidate& q) {
      return p.entry.a != q.entry.a ? p.entry.a > q.entry.a : p.entry.b < q.entry.b;
    });
    std::vector<Entry> out;
    for (const Candidate& c : candidates) {
      if (out.empty() || (care_b && c.entry.b < out.back().b)) out.push_back(c.entry);
    }
    return out;
  }

  void store(int id, int view, std::vector<Entry> entries) {
    const int n = views_[0].size();
    std::vector<Entry> other = entries;
    for (Entry& e : other) {
      e = {n - 1 - e.b, n - 1 - e.a, -1, -1, -1};  // signatures only: rebuilt in `view`
    }
    fronts_[view][static_cast<std::size_t>(id)] = std::move(entries);
    fronts_[1 - view][static_cast<std::size_t>(id)] = std::move(other);
  }

  // Walks the choices down from the root: a step that is a diagonal is output and its pair
  // expanded (any entry: all have minimum weight); a type (B) prefix is expanded in place.
  std::vector<Diagonal> diagonals() {
    std::vector<Diagonal> out;
    std::vector<std::pair<int, int>> work{{pairs_.root(), 0}};  // (pair, entry)
    while (!work.empty()) {
      const auto [id, k] = work.back();
      work.pop_back();
      const int view = view_of(id);
      const RingView& v = views_[view];
      const auto [i, j] = in_view(id, view);
      const Entry& e = fronts_[view][static_cast<std::size_t>(id)][static_cast<std::size_t>(k)];
      auto step = [&](int s, int t) {
        if (v.ring_edge(s, t)) return;
        const std::size_t a = v.ring_position(s), b = v.ring_position(t);
        out.emplace_back(std::min(a, b), std::max(a, b));
        work.emplace_back(pairs_.id(v, s, t), 0);
      };
      if (e.prefix < 0) {
        const Links& l = links(view, i).links;
        for (int x = e.x; x != i; x = l.prev[static_cast<std::size_t>(x)]) step(l.prev[static_cast<std::size_t>(x)], x);
      } else {
        work.emplace_back(pairs_.id(v, i, e.x), e.prefix);
      }
      step(e.x, e.d);
      for (int d = j; d != e.d;) {
        const int next = keil::chain_next(v, i, j, d);
        MSUM_CHECK(next >= 0);
        step(next, d);
        d = next;
      }
    }
    std::sort(out.begin(), out.end());
    return out;
  }

  RingView views_[2];
  PairIndex pairs_;
  std::vector<int> weight_;
  std::vector<std::vector<Entry>> fronts_[2];
  std::vector<std::vector<LinkData>> links_;
};

}  // namespace

std::vector<Diagonal> min_convex(const VertexRing& ring, const DiagonalTable& reflex_diagonals) {
  const std::size_t shift = keil::first_reflex(ring);
  if (ring.size() < 4 || shift == ring.size()) return {};
  return MinConvex(ring, reflex_diagonals, shift).run();
}

}  // namespace msum::decompose_detail
