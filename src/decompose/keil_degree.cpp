// SPDX-License-Identifier: Apache-2.0
// Minimum sum of squared degrees convex decomposition without Steiner points (paper Section 3.2).
//
// The paper modifies Keil's program by "replacing the cost". The objective sum_v d_v^2 (d_v = 2 +
// diagonals at v on a simple polygon) is not additive over sub-polygons, because the two ends of
// a sub-polygon collect diagonals from both sides, so here each partial solution carries the
// diagonal counts at its ends. Only diagonals with a reflex end are used: dropping one between
// two convex positions keeps every piece convex and lowers two degrees.
//
// Paths. A path runs along a piece from position u to position w > u over steps (keil.hpp); its
// cost is the sum of d^2 over the positions strictly between u and w (their diagonals all lie
// in the path's sub-polygons, so their degrees are final) and p, q count the diagonals at u and
// at w inside. A ring-edge step: cost 0, p = q = 0. A diagonal step (u, w) with a decomposition
// of P_uw of cost C and end counts (p', q'): cost C, p = p' + 1, q = q' + 1. Joining u..v and
// v..w fixes v: cost = cost_1 + cost_2 + (2 + q_1 + p_2)^2, p = p_1, q = q_2. Every cost is
// increasing in p and q, so smaller counts are always at least as good.
//
// front(i, j) lists the base paths of decompositions of P_ij (the base piece without its side
// j -> i) as (cost, p, q) with signature (a, b) = (first vertex after i, last before j), keeping
// those not dominated: cost, p, q no larger, a no smaller when i is reflex, b no larger when j is
// reflex (narrower, as in keil.cpp). The recurrence is keil.cpp's, fanning the base piece out from
// a reflex end i, with the same two cases and convexity tests:
//   (A) link i..c + step (c, d) + chain d..j,
//   (B) base path of front(i, l) (both merged corners convex) + step (l, d) + chain d..j,
// where links and chains (collinear steps) carry (cost, p, q) fronts of their own and each step
// takes any entry of its pair's front. Unlike the piece count, a costlier sub-solution may win
// here (a diagonal adds to the degrees at both its ends), so no front is cut to its minimum cost:
// exactness rests on dominance alone. Replacing any part (prefix, step, link, chain) by one that
// dominates it keeps B convex (narrower corners) and never raises the total, and every
// decomposition of P_ij splits into (A) or (B) as shown in keil.cpp; by induction on j - i each
// front contains, for every decomposition, an entry that dominates it. The answer is the least
// cost + (2 + p)^2 + (2 + q)^2 over the root's front (positions 0 and n-1 are its ends).
//
// Pruning by a bound. U = the objective of min_convex's decomposition (any convex decomposition
// would do). A path of P_ij with (cost, p, q) lies only in decompositions of the whole ring whose
// objective is at least cost + (2 + p)^2 + (2 + q)^2 + 4 per position outside [i, j] + 5 more per
// reflex one (every position keeps its two ring edges, and a reflex corner needs a diagonal).
// Candidates above U are dropped. That loses nothing: every part of an optimal decomposition, or
// the dominating part that replaces it (which leaves the whole optimal), has a bound at most the
// optimum <= U, so the induction above goes through; fronts of pairs that no decomposition within
// U uses may come out empty.
//
// Complexity: keil.cpp's loop over pairs, chain vertices and steps, times the product of the
// fronts joined per step (a prefix's or link's front times the step's and the chain's), then a
// sort and a dominance pass over the candidates of each pair; fronts are not polynomially bounded
// in terms of r alone. Measured (star-like polygons with notches, every 3rd position reflex, CPU
// time on the shared build machine): about 60 ms at n = 100 (r = 33), 0.3 to 1.4 s at n = 200
// (r = 67), 0.5 to 20 s at n = 300 (r = 100); the deeper the notches, the faster. Memory: one node
// per kept path. Predicates as keil.cpp (grid orientations in __int128, primitive directions).
// With holes the ring is bridged (footnote 4): d counts per ring position, and the result is
// optimal only for the bridged ring, not for the polygon with holes (a bridge end visited twice is
// two positions, whose degrees the metric adds up).
#include <algorithm>
#include <climits>
#include <cstdint>
#include <iterator>
#include <map>
#include <unordered_map>

#include "kernel/budget_tick.hpp"

#include "decompose/keil.hpp"

namespace msum::decompose_detail {

namespace {

using keil::Links;
using keil::PairIndex;
using keil::RingView;

using Cost = std::int64_t;

Cost square(Cost x) { return x * x; }

bool left_turn(const Point& a, const Point& b, const Point& c) { return orientation(a, b, c) == Sign::Positive; }

// A path stored with canonical orientation: p at the lower canonical end. Joins have children
// (lower part first); steps have none (pair < 0: a ring edge).
struct Node {
  Cost cost;
  int p, q;
  int left = -1, right = -1;
  int pair = -1, entry = -1;
};

// A path seen in one view: p at the lower view end.
struct Path {
  Cost cost;
  int p, q;
  int node;
};

// An entry of front(i, j) in the view of its copy: the base path and its signature.
struct Entry {
  Path path;
  int a, b;
};

bool dominates(const Path& x, const Path& y) { return x.cost <= y.cost && x.p <= y.p && x.q <= y.q; }

// Paths not dominated in (cost, p, q).
std::vector<Path> pareto(std::vector<Path> paths) {
  std::sort(paths.begin(), paths.end(), [](const Path& x, const Path& y) {
    return x.cost != y.cost ? x.cost < y.cost : (x.p != y.p ? x.p < y.p : x.q < y.q);
  });
  std::vector<Path> out;
  for (const Path& c : paths) {
    bool dominated = false;
    for (const Path& k : out) dominated = dominated || dominates(k, c);
    if (!dominated) out.push_back(c);
  }
  return out;
}

// Dominance among candidates offered by increasing cost: one is dropped when an admitted one has
// p, q no larger, a no smaller and (when b matters) b no larger. Admitted ones are bucketed by
// (p, q); per bucket the largest a, or the staircase of (a, b) (a up, b up) not dominated in the
// bucket. A query visits the buckets with smaller counts: few, as degrees are small.
class DominanceFilter {
 public:
  explicit DominanceFilter(bool care_b) : care_b_(care_b) {}

  bool admit(int p, int q, int a, int b) {
    for (const Bucket& k : buckets_) {
      if (k.p > p || k.q > q) continue;
      if (!care_b_) {
        if (k.max_a >= a) return false;
      } else {
        auto it = k.stair.lower_bound(a);
        if (it != k.stair.end() && it->second <= b) return false;
      }
    }
    Bucket* bucket = nullptr;
    for (Bucket& k : buckets_) {
      if (k.p == p && k.q == q) bucket = &k;
    }
    if (bucket == nullptr) {
      buckets_.push_back({p, q, -1, {}});
      bucket = &buckets_.back();
    }
    bucket->max_a = std::max(bucket->max_a, a);
    if (care_b_) {
      auto it = bucket->stair.lower_bound(a);
      if (it != bucket->stair.end() && it->first == a) it = bucket->stair.erase(it);  // b there is larger
      while (it != bucket->stair.begin() && std::prev(it)->second >= b) bucket->stair.erase(std::prev(it));
      bucket->stair.emplace(a, b);
    }
    return true;
  }

 private:
  struct Bucket {
    int p, q;
    int max_a;
    std::map<int, int> stair;
  };
  bool care_b_;
  std::vector<Bucket> buckets_;
};

class MinDegreeSquares {
 public:
  // `bound`: the objective of some convex decomposition (an upper bound on the optimum).
  MinDegreeSquares(const VertexRing& ring, const DiagonalTable& table, std::size_t shift, Cost bound)
      : views_{RingView(ring, table, shift, false), RingView(ring, table, shift, true)},
        pairs_(views_[0]),
        n_(views_[0].size()),
        bound_(bound),
        links_(2) {
    for (auto& f : fronts_) f.resize(static_cast<std::size_t>(pairs_.count()));
    for (auto& f : steps_) f.resize(static_cast<std::size_t>(pairs_.count()));
    for (auto& l : links_) l.resize(static_cast<std::size_t>(n_));
    for (int k = 0; k < 2; ++k) {
      reflex_before_[k].assign(static_cast<std::size_t>(n_) + 1, 0);
      for (int v = 0; v < n_; ++v) {
        reflex_before_[k][static_cast<std::size_t>(v) + 1] = reflex_before_[k][static_cast<std::size_t>(v)] + (views_[k].reflex(v) ? 1 : 0);
      }
    }
    nodes_.push_back({0, 0, 0});  // node 0: any ring edge
  }

  std::vector<Diagonal> run() {
    for (int id = 0; id < pairs_.root(); ++id) {
      detail::budget_tick();
      solve(id);
    }
    const std::vector<Candidate> root = candidates(pairs_.root());
    MSUM_CHECK(!root.empty());  // the decomposition behind the bound, or a better one, is there
    const Candidate* best = nullptr;
    Cost best_total = 0;
    for (const Candidate& c : root) {
      const Cost total = c.cost + square(2 + c.p) + square(2 + c.q);
      if (best == nullptr || total < best_total) best = &c, best_total = total;
    }
    MSUM_CHECK(best_total <= bound_);
    return diagonals(materialise(views_[0], *best).node);
  }

 private:
  // A base path for front(i, j): head (link or prefix) + step + tail (chain; -1: none), as nodes.
  struct Candidate {
    Cost cost;
    int p, q, a, b;
    int head, step, tail;
  };

  // A lower bound on the objective of any decomposition of the whole ring that contains this
  // path as the base of P_ij: its own cost, the ends' squares, and outside [i, j] at least 4 per
  // position and 9 per reflex position (it needs a diagonal).
  Cost objective_floor(int k, int i, int j, Cost cost, int p, int q) const {
    const std::vector<int>& before = reflex_before_[k];
    const Cost outside = n_ - (j - i + 1);
    const Cost reflex_outside = before.back() - (before[static_cast<std::size_t>(j) + 1] - before[static_cast<std::size_t>(i)]);
    return cost + square(2 + p) + square(2 + q) + 4 * outside + 5 * reflex_outside;
  }

  Path seen(const RingView& v, int node) const {
    const Node& n = nodes_[static_cast<std::size_t>(node)];
    return v.mirrored() ? Path{n.cost, n.q, n.p, node} : Path{n.cost, n.p, n.q, node};
  }

  // The path x..y followed by y..z, with a new node.
  Path join(const RingView& v, const Path& x, const Path& y) {
    const Cost cost = x.cost + y.cost + square(2 + x.q + y.p);
    Node n{cost, x.p, y.q, x.node, y.node};
    if (v.mirrored()) n = {cost, y.q, x.p, y.node, x.node};
    nodes_.push_back(n);
    return {cost, x.p, y.q, static_cast<int>(nodes_.size() - 1)};
  }

  // The options of the step u -> w (view positions u < w).
  const std::vector<Path>& step(const RingView& v, int u, int w) const {
    static const std::vector<Path> ring_edge{Path{0, 0, 0, 0}};
    if (v.ring_edge(u, w)) return ring_edge;
    return steps_[v.mirrored() ? 1 : 0][static_cast<std::size_t>(pairs_.id(v, u, w))];
  }

  // Front of a straight path u = s_0 < s_1 < ... < s_m = w (m >= 2) made by joining `xs` and
  // `ys` (the fronts of u..s_k and s_k..w), memoised by its canonical ends: given its ends the
  // path is unique, so the front does not depend on where it was split.
  std::vector<Path> straight(const RingView& v, int u, int w, const std::vector<Path>& xs, const std::vector<Path>& ys) {
    const int cu = v.canonical(u), cw = v.canonical(w);
    const int lo = std::min(cu, cw), hi = std::max(cu, cw);
    const std::uint64_t key = static_cast<std::uint64_t>(lo) * static_cast<std::uint64_t>(n_) + static_cast<std::uint64_t>(hi);
    auto it = straight_.find(key);
    if (it == straight_.end()) {
      std::vector<Path> joined;
      for (const Path& x : xs) {
        for (const Path& y : ys) joined.push_back(join(v, x, y));
      }
      std::vector<int> nodes;
      for (const Path& x : pareto(std::move(joined))) nodes.push_back(x.node);
      it = straight_.emplace(key, std::move(nodes)).first;
    }
    std::vector<Path> out;
    for (int node : it->second) out.push_back(seen(v, node));
    return out;
  }

  // The front of the link apex..x (links of the apex in view k): the front of apex..s_1 (one
  // step), then joined with each next step up to x. Iterative, since a link can have as many
  // steps as the ring has vertices.
  std::vector<Path> link(int k, int apex, int x) {
    const RingView& v = views_[k];
    const Links& l = links(k, apex);
    auto before = [&](int y) { return l.prev[static_cast<std::size_t>(y)]; };
    std::vector<int> chain;  // x, prev(x), ..., s_1 (whose prev is the apex)
    for (int y = x; y != apex; y = before(y)) chain.push_back(y);
    MSUM_CHECK(!chain.empty());
    std::vector<Path> front = step(v, apex, chain.back());
    for (std::size_t i = chain.size() - 1; i-- > 0;) {
      const int y = chain[i];
      front = straight(v, apex, y, front, step(v, before(y), y));
    }
    return front;
  }

  const Links& links(int k, int apex) {
    Links& l = links_[static_cast<std::size_t>(k)][static_cast<std::size_t>(apex)];
    if (l.first.empty()) l = keil::straight_links(views_[k], apex);
    return l;
  }

  std::vector<Candidate> candidates(int id) {
    const int k = keil::fan_view(views_[0], pairs_, id);
    const RingView& v = views_[k];
    const auto [i, j] = keil::in_view(pairs_, id, k, n_);
    const Links& from_i = links(k, i);
    const Point& pi = v.point(i);
    std::vector<Candidate> out;
    std::vector<Path> chain;  // front of the chain d..j (empty while d == j)
    int before_j = -1;
    for (int d = j; d >= 0;) {
      const Point& pd = v.point(d);
      for (int x : v.lower(d)) {
        if (x <= i || !left_turn(pi, v.point(x), pd)) continue;
        // Step x -> d followed by the chain, as (cost, p at x, q at j) with its parts.
        struct Tail {
          Cost cost;
          int p, q, step, chain;
        };
        std::vector<Tail> tails;
        for (const Path& s : step(v, x, d)) {
          if (d == j) {
            tails.push_back({s.cost, s.p, s.q, s.node, -1});
          } else {
            for (const Path& h : chain) tails.push_back({s.cost + h.cost + square(2 + s.q + h.p), s.p, h.q, s.node, h.node});
          }
        }
        std::sort(tails.begin(), tails.end(), [](const Tail& s, const Tail& t) { return s.cost < t.cost; });
        const int b = d == j ? x : before_j;
        const Cost floor = objective_floor(k, i, j, 4, 0, 0);  // the bound without this path's own terms
        // i and j by init-capture: clang 14 cannot capture structured bindings (P1091, clang 16).
        auto offer = [&, i = i, j = j](const Path& head, int a) {
          for (const Tail& t : tails) {
            if (head.cost + t.cost + floor > bound_) break;  // and so for every later tail
            const Cost cost = head.cost + t.cost + square(2 + head.q + t.p);
            if (objective_floor(k, i, j, cost, head.p, t.q) <= bound_) out.push_back({cost, head.p, t.q, a, b, head.node, t.step, t.chain});
          }
        };
        const int first = from_i.first[static_cast<std::size_t>(x)];
        if (first >= 0) {  // (A)
          for (const Path& head : link(k, i, x)) offer(head, first);
        }
        if (v.diagonal(i, x)) {  // (B)
          for (const Entry& e : fronts_[k][static_cast<std::size_t>(pairs_.id(v, i, x))]) {
            if (convex_turn(v.point(e.b), v.point(x), pd) && convex_turn(pd, pi, v.point(e.a))) offer(e.path, e.a);
          }
        }
      }
      const int next = keil::chain_next(v, i, j, d);
      if (next < 0) break;
      chain = d == j ? step(v, next, d) : straight(v, next, j, step(v, next, d), chain);
      if (d == j) before_j = next;
      d = next;
    }
    return out;
  }

  Path materialise(const RingView& v, const Candidate& c) {
    const Path head_step = join(v, seen(v, c.head), seen(v, c.step));
    return c.tail < 0 ? head_step : join(v, head_step, seen(v, c.tail));
  }

  void solve(int id) {
    const int k = keil::fan_view(views_[0], pairs_, id);
    const RingView& v = views_[k];
    const int j = keil::in_view(pairs_, id, k, n_).second;
    std::vector<Candidate> all = candidates(id);  // may be empty: no decomposition within the bound
    std::sort(all.begin(), all.end(), [](const Candidate& x, const Candidate& y) {
      if (x.cost != y.cost) return x.cost < y.cost;
      if (x.p != y.p) return x.p < y.p;
      if (x.q != y.q) return x.q < y.q;
      return x.a != y.a ? x.a > y.a : x.b < y.b;
    });
    DominanceFilter filter(v.reflex(j));
    std::vector<const Candidate*> kept;
    for (const Candidate& c : all) {
      if (filter.admit(c.p, c.q, c.a, c.b)) kept.push_back(&c);
    }
    std::vector<Entry> mine, other;
    for (const Candidate* c : kept) {
      const Path path = materialise(v, *c);
      mine.push_back({path, c->a, c->b});
      other.push_back({{path.cost, path.q, path.p, path.node}, n_ - 1 - c->b, n_ - 1 - c->a});
    }
    // Step options: diagonal nodes (canonical counts + 1), not dominated in (cost, p, q).
    std::vector<Path> options;
    const std::vector<Entry>& canonical = k == 0 ? mine : other;
    for (std::size_t e = 0; e < canonical.size(); ++e) {
      const Path& p = canonical[e].path;
      nodes_.push_back({p.cost, p.p + 1, p.q + 1, -1, -1, id, static_cast<int>(e)});
      options.push_back({p.cost, p.p + 1, p.q + 1, static_cast<int>(nodes_.size() - 1)});
    }
    for (const Path& o : pareto(std::move(options))) {
      steps_[0][static_cast<std::size_t>(id)].push_back(o);
      steps_[1][static_cast<std::size_t>(id)].push_back({o.cost, o.q, o.p, o.node});
    }
    fronts_[k][static_cast<std::size_t>(id)] = std::move(mine);
    fronts_[1 - k][static_cast<std::size_t>(id)] = std::move(other);
  }

  std::vector<Diagonal> diagonals(int root) const {
    std::vector<Diagonal> out;
    std::vector<int> work{root};
    while (!work.empty()) {
      const Node& n = nodes_[static_cast<std::size_t>(work.back())];
      work.pop_back();
      if (n.left >= 0) {
        work.push_back(n.left);
        work.push_back(n.right);
      } else if (n.pair >= 0) {
        const auto [u, w] = pairs_.pair(n.pair);
        const std::size_t a = views_[0].ring_position(u), b = views_[0].ring_position(w);
        out.emplace_back(std::min(a, b), std::max(a, b));
        work.push_back(fronts_[0][static_cast<std::size_t>(n.pair)][static_cast<std::size_t>(n.entry)].path.node);
      }
    }
    std::sort(out.begin(), out.end());
    return out;
  }

  RingView views_[2];
  PairIndex pairs_;
  int n_;
  Cost bound_;
  std::vector<int> reflex_before_[2];  // per view: reflex positions below v
  std::vector<Node> nodes_;
  std::vector<std::vector<Entry>> fronts_[2];
  std::vector<std::vector<Path>> steps_[2];  // per view and pair: the options of the diagonal step
  std::vector<std::vector<Links>> links_;
  std::unordered_map<std::uint64_t, std::vector<int>> straight_;
};

}  // namespace

std::vector<Diagonal> min_degree_squares_convex(const VertexRing& ring, const DiagonalTable& diagonals) {
  const std::size_t shift = keil::first_reflex(ring);
  if (ring.size() < 4 || shift == ring.size()) return {};
  // Upper bound: the objective of a minimum-count decomposition (same usable diagonals).
  std::vector<Cost> degree(ring.size(), 2);
  for (const Diagonal& d : min_convex(ring, diagonals)) ++degree[d.first], ++degree[d.second];
  Cost bound = 0;
  for (Cost d : degree) bound += square(d);
  return MinDegreeSquares(ring, diagonals, shift, bound).run();
}

}  // namespace msum::decompose_detail
