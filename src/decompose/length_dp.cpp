// SPDX-License-Identifier: Apache-2.0
// The chain dynamic programme of paper Appendix A.1-A.2 (after Keil) for minimum diagonal length.
//
// Positions are rotated so that position 0 is a convex corner; the ring edge (n-1, 0) is then
// the root. Only ring edges and the table's valid pairs (a reflex end; two convex ends are never
// needed, since removing such a diagonal merges two convex pieces and shortens the total) are
// sides. For a pair (i, j), i < j, P_ij is the sub-polygon on positions i..j; its decomposition
// is the base piece C_ij, containing the side (i, j), with vertices i = u_0 < u_1 < ... < u_t = j,
// plus decompositions of the P_{u_s u_s+1} hanging off its diagonal sides. Hence (A.1)
//   F(i, j; k, l) = d(l, j) + f(l, j) + min_g F(i, l; k, g),  f(i, j) = min_{k,l} F(i, j; k, l),
// minimum over g with (g, l) a side and the angle (g, l, j) <= 180 degrees, and the angles at i
// and j of C_ij at most 180. Implementation ("runs"): for each i, from n-2 down to 0 (f of pairs
// with a larger first end is then known), chains are grown from i in increasing order of their
// last vertex l. A chain state is a side (g, l) with the best chains ending with it. A corner
// of C_ij at a convex vertex of the ring is convex automatically, so only reflex vertices
// constrain: at l, the admissible g for the next vertex j form a prefix of the sides into l in
// increasing g, growing with j (the monotonicity of g in the proof of Theorem A.1), so one
// pointer sweep per l serves all j. At i the angle depends on the first vertex k, so for reflex i
// each k gets its own run; for convex i one run takes all k. f(i, k) of a first side (i, k) is
// final once every chain with a first vertex below k has closed at k: runs go by increasing k,
// and the shared run starts the chains at k only after closing at k. Repeated points of a
// bridged ring (footnote 4) are handled where a corner would close to zero degrees: for convex i
// with a first vertex at a repeated point every k gets its own run (which checks that k and j
// differ), and a g at the same point as the next vertex is excluded.
// A.2: each state holds, instead of one value, the Pareto list of (pieces below the chain,
// length); extending by a side convolves it with f's list of that side (min-plus over counts),
// capped at `max_pieces`.
// Exactness: a cost is a double and a flag telling whether it is exact (a sum of integer
// lengths below 2^53). Every cost is a sum of at most n lengths (one decomposition's diagonals),
// each rounded with relative error below 2u (u = 2^-53: the radicand to double, the square
// root), and summed with relative error below (n - 1) u, so every cost is within rho = (n + 8)
// 2^-52 of its value, relative. Comparisons whose intervals [v (1 - 2 rho), v (1 + 2 rho)]
// overlap are decided exactly: both candidates are expanded into their diagonals and compared as
// RootSum values. So the optimum is exact, not merely within a bound.
// Complexity: O(sum over runs of the sides among positions > i) transitions, i.e. O(m^2 r^2)
// in the worst case (m positions, r reflex), each O(1) for A.1 and O(list sizes^2) for A.2,
// plus O(m) per exact comparison. Predicates: convex_turn (exact, __int128) and point equality.
#include "decompose/length_dp.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <optional>

#include "kernel/budget_tick.hpp"

namespace msum::decompose_detail {

namespace {

using u32 = std::uint32_t;
constexpr u32 kNone = std::numeric_limits<u32>::max();

enum class ProvKind : std::uint8_t { State, Extension, Stored };

// Where a cost comes from, to rebuild its diagonals: a chain state entry of the current run
// (a = edge, b = entry; a = kNone for the empty chain), a state entry being formed (a, b = the
// predecessor state, c = the new side, d = the entry of f on that side), or an entry of a
// stored list f (a = slot, b = entry).
struct Prov {
  ProvKind kind = ProvKind::State;
  u32 a = kNone, b = 0, c = 0, d = 0;
};

struct Cand {
  u32 pieces = 0;
  double v = 0;
  bool exact = true;
  Prov prov;
};

class LengthDp {
 public:
  LengthDp(const VertexRing& ring, const DiagonalTable& table, bool curve, u32 cap)
      : n_(ring.size()), curve_(curve), cap_(cap) {
    choose_rotation(ring);
    build_edges(table);
    rho2_ = 2 * (static_cast<double>(n_) + 8) * 0x1p-52;
  }

  void solve() {
    for (std::size_t i = n_ - 1; i-- > 0;) solve_first_end(static_cast<u32>(i));
  }

  std::vector<LengthPoint> root_points() const {
    std::vector<LengthPoint> out;
    for (u32 t = 0; t < f_[root_slot()].size(); ++t) {
      const FEntry& entry = f_[root_slot()][t];
      LengthPoint point;
      point.pieces = entry.pieces;
      point.approx = entry.v;
      std::vector<u32> edges;
      collect({ProvKind::Stored, root_slot(), t, 0, 0}, edges);
      for (u32 e : edges) {
        point.length.add(1, radicand_[e]);
        const std::size_t a = real(from_[e]), b = real(to_[e]);
        point.diagonals.emplace_back(std::min(a, b), std::max(a, b));
      }
      std::sort(point.diagonals.begin(), point.diagonals.end());
      out.push_back(std::move(point));
    }
    return out;
  }

  LengthDpStats stats;

 private:
  struct Side {
    u32 edge;
    u32 entry;
  };
  struct FEntry {
    u32 pieces = 0;
    double v = 0;
    bool exact = true;
    std::vector<Side> sides;  // the diagonal sides of the base piece, with the entry of f used
  };
  struct StateEntry {
    u32 pieces;
    double v;
    bool exact;
    u32 pred_edge, pred_entry, f_entry;
  };
  enum class StartRule { Any, AngleAtI, DistinctPoint };

  // ---- Set-up ---------------------------------------------------------------------------------

  void choose_rotation(const VertexRing& ring) {
    shift_ = 0;
    for (std::size_t t = 0; t < n_; ++t) {
      const Point& a = ring.points[ring.prev(t)];
      const Point& b = ring.points[t];
      const Point& c = ring.points[ring.next(t)];
      if (!ring.reflex[t] && orientation(a, b, c) == Sign::Positive) {
        shift_ = t;
        break;
      }
    }
    MSUM_CHECK(!ring.reflex[shift_]);
    p_.resize(n_);
    reflex_.resize(n_);
    for (std::size_t t = 0; t < n_; ++t) {
      p_[t] = ring.points[real(t)];
      reflex_[t] = ring.reflex[real(t)];
    }
    std::vector<u32> order(n_);
    std::iota(order.begin(), order.end(), 0u);
    std::sort(order.begin(), order.end(), [&](u32 a, u32 b) { return p_[a] < p_[b]; });
    twin_.assign(n_, false);
    for (std::size_t k = 1; k < n_; ++k) {
      if (p_[order[k]] == p_[order[k - 1]]) twin_[order[k]] = twin_[order[k - 1]] = true;
    }
  }

  std::size_t real(std::size_t t) const { return (t + shift_) % n_; }

  void build_edges(const DiagonalTable& table) {
    out_begin_.assign(n_ + 1, 0);
    in_.assign(n_, {});
    for (u32 a = 0; a < n_; ++a) {
      out_begin_[a] = static_cast<u32>(from_.size());
      if (a + 1 >= n_) continue;
      for (u32 b = a + 1; b < n_; ++b) {
        if (b != a + 1 && !table(real(a), real(b))) continue;
        const u32 e = static_cast<u32>(from_.size());
        from_.push_back(a);
        to_.push_back(b);
        const bool diagonal = b != a + 1;
        diagonal_.push_back(diagonal);
        const detail::UInt128 sq = diagonal ? squared_distance(p_[a], p_[b]) : 0;
        radicand_.push_back(sq);
        const std::optional<std::uint64_t> root = exact_integer_sqrt(sq);
        length_exact_.push_back(root.has_value());
        length_.push_back(root ? static_cast<double>(*root) : std::sqrt(static_cast<double>(sq)));
        in_[b].push_back(e);
      }
    }
    out_begin_[n_] = static_cast<u32>(from_.size());
    const std::size_t edges = from_.size();
    f_.assign(edges + 1, {});
    off_.assign(edges, 0);
    count_.assign(edges, 0);
    closing_edge_.assign(n_, kNone);
  }

  u32 root_slot() const { return static_cast<u32>(from_.size()); }

  // ---- Costs ----------------------------------------------------------------------------------

  static bool exact_sum(double v, bool a, bool b) { return a && b && v <= 0x1p53; }

  // Sign of x.v - y.v (exact), then, for A.1, fewer pieces first.
  int compare(const Cand& x, const Cand& y) {
    int by_value;
    if (x.exact && y.exact) {
      by_value = x.v < y.v ? -1 : (x.v > y.v ? 1 : 0);
    } else if (x.v * (1 + rho2_) < y.v * (1 - rho2_)) {
      by_value = -1;
    } else if (y.v * (1 + rho2_) < x.v * (1 - rho2_)) {
      by_value = 1;
    } else {
      ++stats.exact_comparisons;
      by_value = static_cast<int>(msum::compare(exact_value(x.prov), exact_value(y.prov)));
    }
    if (by_value != 0 || curve_) return by_value;
    return x.pieces < y.pieces ? -1 : (x.pieces > y.pieces ? 1 : 0);
  }

  RootSum exact_value(const Prov& prov) const {
    std::vector<u32> edges;
    collect(prov, edges);
    RootSum sum;
    for (u32 e : edges) sum.add(1, radicand_[e]);
    return sum;
  }

  // The diagonals (edge ids) of the decomposition a provenance stands for.
  void collect(const Prov& start, std::vector<u32>& edges) const {
    std::vector<Prov> stack{start};
    while (!stack.empty()) {
      const Prov p = stack.back();
      stack.pop_back();
      switch (p.kind) {
        case ProvKind::State: {
          if (p.a == kNone) break;
          const StateEntry& s = pool_[off_[p.a] + p.b];
          if (diagonal_[p.a]) {
            edges.push_back(p.a);
            stack.push_back({ProvKind::Stored, p.a, s.f_entry, 0, 0});
          }
          stack.push_back({ProvKind::State, s.pred_edge, s.pred_entry, 0, 0});
          break;
        }
        case ProvKind::Extension:
          if (diagonal_[p.c]) {
            edges.push_back(p.c);
            stack.push_back({ProvKind::Stored, p.c, p.d, 0, 0});
          }
          stack.push_back({ProvKind::State, p.a, p.b, 0, 0});
          break;
        case ProvKind::Stored:
          for (const Side& side : f_[p.a][p.b].sides) {
            edges.push_back(side.edge);
            stack.push_back({ProvKind::Stored, side.edge, side.entry, 0, 0});
          }
          break;
      }
    }
  }

  // Pareto list by pieces (curve) or the single best (A.1), in place.
  void normalize(std::vector<Cand>& cands) {
    if (cands.size() <= 1) return;
    if (!curve_) {
      std::size_t best = 0;
      for (std::size_t k = 1; k < cands.size(); ++k) {
        if (compare(cands[k], cands[best]) < 0) best = k;
      }
      cands[0] = cands[best];
      cands.resize(1);
      return;
    }
    std::stable_sort(cands.begin(), cands.end(), [](const Cand& a, const Cand& b) { return a.pieces < b.pieces; });
    std::size_t kept = 0;
    for (std::size_t k = 0; k < cands.size();) {
      std::size_t best = k, next = k + 1;
      for (; next < cands.size() && cands[next].pieces == cands[k].pieces; ++next) {
        if (compare(cands[next], cands[best]) < 0) best = next;
      }
      if (kept == 0 || compare(cands[best], cands[kept - 1]) < 0) cands[kept++] = cands[best];
      k = next;
    }
    cands.resize(kept);
  }

  // ---- Chain states ---------------------------------------------------------------------------

  void append_state_list(u32 edge, u32 extra_pieces, std::vector<Cand>& out) const {
    for (u32 t = 0; t < count_[edge]; ++t) {
      const StateEntry& s = pool_[off_[edge] + t];
      out.push_back({s.pieces + extra_pieces, s.v, s.exact, {ProvKind::State, edge, t, 0, 0}});
    }
  }

  // The list of chains `prefix` extended by the side `edge` (with f of that side), into pool.
  void extend_and_store(const std::vector<Cand>& prefix, u32 edge) {
    scratch_.clear();
    const bool diagonal = diagonal_[edge];
    const std::vector<FEntry>& below = diagonal ? f_[edge] : ring_edge_f_;
    const double d = length_[edge];
    const bool d_exact = length_exact_[edge];
    for (const Cand& m : prefix) {
      for (u32 t = 0; t < below.size(); ++t) {
        const u32 pieces = m.pieces + below[t].pieces;
        if (pieces > cap_) break;  // lists are sorted by pieces
        const double v = m.v + below[t].v + d;
        const bool exact = exact_sum(v, m.exact, below[t].exact && d_exact);
        scratch_.push_back({pieces, v, exact, {ProvKind::Extension, m.prov.a, m.prov.b, edge, t}});
      }
    }
    normalize(scratch_);
    off_[edge] = static_cast<u32>(pool_.size());
    count_[edge] = static_cast<u32>(scratch_.size());
    for (const Cand& c : scratch_) pool_.push_back({c.pieces, c.v, c.exact, c.prov.a, c.prov.b, c.prov.d});
    ++stats.transitions;
  }

  // Merges chains closing at the pair stored in `slot` into its list f.
  void merge_into_f(u32 slot, std::vector<Cand>& cands) {
    std::vector<FEntry>& list = f_[slot];
    for (u32 t = 0; t < list.size(); ++t) {
      cands.push_back({list[t].pieces, list[t].v, list[t].exact, {ProvKind::Stored, slot, t, 0, 0}});
    }
    normalize(cands);
    std::vector<FEntry> merged;
    for (const Cand& c : cands) {
      if (c.prov.kind == ProvKind::Stored) {
        merged.push_back(std::move(list[c.prov.b]));
        continue;
      }
      FEntry entry{c.pieces, c.v, c.exact, {}};
      for (u32 e = c.prov.a, t = c.prov.b; e != kNone;) {
        const StateEntry& s = pool_[off_[e] + t];
        if (diagonal_[e]) entry.sides.push_back({e, s.f_entry});
        e = s.pred_edge;
        t = s.pred_entry;
      }
      merged.push_back(std::move(entry));
    }
    list = std::move(merged);
  }

  // ---- Runs -----------------------------------------------------------------------------------

  void solve_first_end(u32 i) {
    // Closings: the valid pairs (i, j), and for i = 0 also the root (n-1, 0).
    u32 j_max = 0;
    closings_.clear();
    for (u32 e = out_begin_[i]; e < out_begin_[i + 1]; ++e) {
      if (!diagonal_[e]) continue;
      closing_edge_[to_[e]] = e;
      closings_.push_back(to_[e]);
      j_max = std::max(j_max, to_[e]);
    }
    if (i == 0) {
      closing_edge_[n_ - 1] = root_slot();
      closings_.push_back(static_cast<u32>(n_ - 1));
      j_max = static_cast<u32>(n_ - 1);
    }
    if (!closings_.empty()) {
      // f(i, k) of a start side (i, k) is final once every chain with a first vertex below k
      // has closed at k: runs go by increasing k, and one shared run creates a start state only
      // after closing at its k.
      std::vector<u32> starts;
      bool separate = reflex_[i];
      for (u32 e = out_begin_[i]; e < out_begin_[i + 1]; ++e) {
        if (to_[e] > j_max) continue;
        starts.push_back(e);
        separate = separate || twin_[to_[e]];
      }
      if (separate) {
        for (u32 e : starts) {
          const StartRule rule = reflex_[i] ? StartRule::AngleAtI : (twin_[to_[e]] ? StartRule::DistinctPoint : StartRule::Any);
          run(i, {e}, j_max, rule);
        }
      } else {
        run(i, starts, j_max, StartRule::Any);
      }
    }
    for (u32 j : closings_) closing_edge_[j] = kNone;
  }

  // One run: chains from i whose first side is one of `starts` (increasing second end).
  void run(u32 i, const std::vector<u32>& starts, u32 j_max, StartRule rule) {
    ++stats.runs;
    pool_.clear();
    for (u32 e = out_begin_[i]; e < out_begin_[i + 1]; ++e) count_[e] = 0;
    const std::vector<Cand> empty_chain{Cand{0, 0, true, {ProvKind::State, kNone, 0, 0, 0}}};
    const u32 k_min = to_[starts.front()];
    const u32 k = k_min;  // the first vertex, for the single-start rules
    std::size_t next_start = 0;
    for (u32 l = k_min; l <= j_max; ++l) {
      detail::budget_tick();
      gather_in_states(i, k_min, l);
      if (closing_edge_[l] != kNone && closes_at_i(i, k, l, rule)) close(i, l);
      if (next_start < starts.size() && to_[starts[next_start]] == l) {
        const u32 e = starts[next_start++];
        extend_and_store(empty_chain, e);
        if (count_[e] > 0) ins_.insert(ins_.begin(), e);  // g = i comes first
      }
      if (l < j_max) extend_from(l, j_max);
    }
  }

  bool closes_at_i(u32 i, u32 k, u32 j, StartRule rule) const {
    switch (rule) {
      case StartRule::Any: return true;
      case StartRule::AngleAtI: return convex_turn(p_[j], p_[i], p_[k]);
      case StartRule::DistinctPoint: return p_[j] != p_[k];
    }
    return false;
  }

  // The sides (g, l), i < g, whose states belong to this run, in increasing g.
  void gather_in_states(u32 i, u32 k_min, u32 l) {
    ins_.clear();
    for (u32 e : in_[l]) {
      const u32 g = from_[e];
      if (g <= i || g < k_min || count_[e] == 0) continue;
      ins_.push_back(e);
    }
  }

  void close(u32 i, u32 j) {
    closing_cands_.clear();
    for (u32 e : ins_) {
      const u32 g = from_[e];
      if (!convex_turn(p_[g], p_[j], p_[i])) continue;
      append_state_list(e, 1, closing_cands_);
    }
    if (closing_cands_.empty()) return;
    normalize(closing_cands_);
    merge_into_f(closing_edge_[j], closing_cands_);
  }

  void extend_from(u32 l, u32 j_max) {
    prefix_.clear();
    std::size_t next_in = 0;
    for (u32 e = out_begin_[l]; e < out_begin_[l + 1] && to_[e] <= j_max; ++e) {
      const u32 j = to_[e];
      while (next_in < ins_.size()) {
        const u32 g = from_[ins_[next_in]];
        if (!convex_turn(p_[g], p_[l], p_[j]) && p_[g] != p_[j]) break;
        append_state_list(ins_[next_in++], 0, prefix_);
        normalize(prefix_);
      }
      if (twin_[j] && excludes_same_point(next_in, j)) {
        std::vector<Cand> without;
        for (std::size_t q = 0; q < next_in; ++q) {
          if (p_[from_[ins_[q]]] != p_[j]) append_state_list(ins_[q], 0, without);
        }
        normalize(without);
        store_or_clear(without, e);
        continue;
      }
      store_or_clear(prefix_, e);
    }
  }

  // A side with no admissible predecessor gets an empty list (its count may be stale).
  void store_or_clear(const std::vector<Cand>& prefix, u32 edge) {
    if (prefix.empty()) {
      count_[edge] = 0;
    } else {
      extend_and_store(prefix, edge);
    }
  }

  bool excludes_same_point(std::size_t admitted, u32 j) const {
    for (std::size_t q = 0; q < admitted; ++q) {
      if (p_[from_[ins_[q]]] == p_[j]) return true;
    }
    return false;
  }

  std::size_t n_;
  bool curve_;
  u32 cap_;
  std::size_t shift_ = 0;
  double rho2_ = 0;
  std::vector<Point> p_;
  std::vector<bool> reflex_, twin_;
  // Sides: ring edges (a, a+1) and valid pairs, numbered by first end, then second.
  std::vector<u32> from_, to_;
  std::vector<bool> diagonal_, length_exact_;
  std::vector<detail::UInt128> radicand_;
  std::vector<double> length_;
  std::vector<u32> out_begin_;
  std::vector<std::vector<u32>> in_;  // sides into each position, increasing first end
  // f per side (and the root at root_slot()).
  std::vector<std::vector<FEntry>> f_;
  const std::vector<FEntry> ring_edge_f_{FEntry{0, 0, true, {}}};
  // The current run.
  std::vector<StateEntry> pool_;
  std::vector<u32> off_, count_;
  std::vector<u32> closing_edge_, closings_, ins_;
  std::vector<Cand> prefix_, scratch_, closing_cands_;
};

}  // namespace

LengthPoint min_length_point(const VertexRing& ring, const DiagonalTable& reflex_diagonals, LengthDpStats* stats) {
  LengthDp dp(ring, reflex_diagonals, false, std::numeric_limits<u32>::max());
  dp.solve();
  std::vector<LengthPoint> points = dp.root_points();
  MSUM_CHECK(points.size() == 1);
  if (stats != nullptr) *stats = dp.stats;
  return std::move(points.front());
}

std::vector<LengthPoint> min_length_curve(const VertexRing& ring, const DiagonalTable& reflex_diagonals,
                                          std::size_t max_pieces, LengthDpStats* stats) {
  LengthDp dp(ring, reflex_diagonals, true, static_cast<u32>(std::min<std::size_t>(max_pieces, kNone - 1)));
  dp.solve();
  std::vector<LengthPoint> points = dp.root_points();
  if (stats != nullptr) *stats = dp.stats;
  return points;
}

}  // namespace msum::decompose_detail
