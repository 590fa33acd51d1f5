// SPDX-License-Identifier: Apache-2.0
// The decomposition pipeline (paper Section 2): decompose, sum every pair of pieces, take the union.
#include <chrono>
#include <optional>

#include "msum/sum.hpp"
#include "sum/pipeline.hpp"
#include "sum/hole_filter.hpp"

namespace msum {

namespace {

bool is_convolution(SumMethod m) { return m == SumMethod::ReducedConvolution || m == SumMethod::FullConvolution; }

// An operand's error names it ("P" or "Q") for the caller to replace with a file name.
Error naming(Error e, const char* operand) {
  if (e.file.empty()) e.file = operand;
  return e;
}

// Decomposes both operands as options say; `mixed` (Section 5.2) chooses a decomposition
// against the other operand's.
std::optional<Error> decompose_both(const PolygonSet& p, const PolygonSet& q, const SumOptions& options,
                                    Result<Decomposition>& dp, Result<Decomposition>& dq) {
  const bool mixed_p = options.decomposition_p.method == DecompositionMethod::Mixed;
  const bool mixed_q = options.decomposition_q.method == DecompositionMethod::Mixed;
  std::optional<Stage> stage;
  if (mixed_p && mixed_q) {
    stage.emplace("decomposing P and Q together (mixed)");
    Result<MixedDecomposition> both = decompose_mixed(p, q);
    if (!both) return naming(both.error(), "P");
    dp = std::move(both.value().p);
    dq = std::move(both.value().q);
  } else if (mixed_p) {
    stage.emplace("decomposing Q");
    dq = decompose(q, options.decomposition_q);
    if (!dq) return naming(dq.error(), "Q");
    stage.reset();
    stage.emplace("decomposing P (mixed, against Q)");
    dp = decompose_mixed_against(p, q, dq.value());
    if (!dp) return naming(dp.error(), "P");
  } else {
    stage.emplace("decomposing P");
    dp = decompose(p, options.decomposition_p);
    if (!dp) return naming(dp.error(), "P");
    stage.reset();
    stage.emplace(mixed_q ? "decomposing Q (mixed, against P)" : "decomposing Q");
    dq = mixed_q ? decompose_mixed_against(q, p, dp.value()) : decompose(q, options.decomposition_q);
    if (!dq) return naming(dq.error(), "Q");
  }
  return std::nullopt;
}

// The same polygon set, ring for ring (the same file given twice, or a set summed with itself).
bool same_set(const PolygonSet& a, const PolygonSet& b) {
  if (&a == &b) return true;
  if (a.polygons().size() != b.polygons().size()) return false;
  for (std::size_t k = 0; k < a.polygons().size(); ++k) {
    const PolygonWithHoles &x = a.polygons()[k], &y = b.polygons()[k];
    if (x.outer().vertices() != y.outer().vertices() || x.holes().size() != y.holes().size()) return false;
    for (std::size_t h = 0; h < x.holes().size(); ++h) {
      if (x.holes()[h].vertices() != y.holes()[h].vertices()) return false;
    }
  }
  return true;
}

bool same_decomposition(const DecompositionOptions& a, const DecompositionOptions& b) {
  return a.method == b.method && a.method != DecompositionMethod::Mixed && a.direction == b.direction;
}

}  // namespace

Result<SumResult> minkowski_sum(const PolygonSet& p, const PolygonSet& q, const SumOptions& options) {
  SumResult result;
  SumStats& stats = result.stats;
  KernelCounters counters;
  const CounterScope counting(&counters);  // this call's predicates, on this thread
  const BudgetScope limits(options.budget);
  const Stage whole("computing P + Q");
  std::vector<ConvexPiece> pp, pq;  // the decompositions' pieces

  auto t0 = std::chrono::steady_clock::now();
  const std::optional<PolygonSet> p_fill = detail::fill_covered_holes(p, q, &stats.holes_filled);
  const PolygonSet& p_filled = p_fill ? *p_fill : p;
  const std::optional<PolygonSet> q_fill = detail::fill_covered_holes(q, p_filled, &stats.holes_filled);
  const PolygonSet& q_filled = q_fill ? *q_fill : q;
  // `auto` chooses the method, and for a decomposition the decompositions, per pair.
  SumOptions run = options;
  run.decomposition_p.metrics = run.decomposition_q.metrics = false;  // the sum needs the pieces only
  std::optional<detail::AutoChoice> choice;
  double ms_choice = 0;  // generating the reduced convolution and estimating its crossings
  if (options.method == SumMethod::Auto) {
    const auto t_choice = std::chrono::steady_clock::now();
    const Stage stage("choosing a method");
    choice = detail::choose_method(p_filled, q_filled);
    ms_choice = detail::ms_since(t_choice);
    run.method = choice->method;
    stats.auto_cost_convolution = choice->convolution_cost;
    stats.auto_cost_decomposition = choice->decomposition_cost;
    run.decomposition_p.method = run.decomposition_q.method = choice->decomposition;
  }
  stats.method_run = run.method;
  std::vector<ConvexPiece> sums;  // the decomposition methods' convex sums
  // The tight set needs the unfilled inputs (a hole that Q fits exactly holds a tight point).
  // The reduced convolution sums them to the same set and reads T off its own map. The full
  // convolution may not take them: its winding number at z is the Euler characteristic of
  // P meeting z - Q, zero where z - Q encloses a hole of P (the filter fills every such hole), so
  // it sums the filled inputs and T comes from the reduced convolution's map as for the
  // decompositions (regression: tests/fuzz/corpus/sum/pwh1+deg_square).
  const bool unfilled = options.tight_set && stats.holes_filled > 0;
  const bool tight_from_engine = run.method == SumMethod::ReducedConvolution;
  if (is_convolution(run.method)) {
    const bool raw = unfilled && tight_from_engine;
    SumOptions engine = options;
    engine.tight_set = options.tight_set && tight_from_engine;
    detail::sum_by_convolution(raw ? p : p_filled, raw ? q : q_filled, run.method, engine, result,
                               choice && !choice->segments.empty() && !raw ? &choice->segments : nullptr);
    stats.ms_convex_sums += ms_choice;  // auto generated the segments
  } else {
    stats.decomposition_p_run = run.decomposition_p.method;
    stats.decomposition_q_run = run.decomposition_q.method;
    // P + P (the same set, decomposed the same way): one decomposition, and each unordered pair
    // of pieces summed once.
    const bool self = same_decomposition(run.decomposition_p, run.decomposition_q) && same_set(p_filled, q_filled);
    Result<Decomposition> dp = Decomposition{}, dq = Decomposition{};
    if (self) {
      const Stage stage("decomposing P (Q is the same set)");
      dp = decompose(p_filled, run.decomposition_p);
      if (!dp) return naming(dp.error(), "P");
      dq = dp;
    } else if (std::optional<Error> e = decompose_both(p_filled, q_filled, run, dp, dq)) {
      return *e;
    }
    stats.ms_decompose = detail::ms_since(t0);
    pp = std::move(dp.value().pieces);
    pq = std::move(dq.value().pieces);
    stats.pieces_p = pp.size();
    stats.pieces_q = pq.size();
    sums = self ? detail::self_convex_sums(pp, &stats) : detail::all_convex_sums(pp, pq, &stats);
    detail::unite_sums(sums, run, result);
  }

  if (options.tight_set && !tight_from_engine) {
    // T does not depend on the method: every method reads it off the reduced convolution's
    // arrangement (docs/design/convolution.md). The hole filter keeps the set but can lose tight
    // placements (Q fitting a hole exactly), so T comes from the unfilled inputs; their convex
    // sums are the ones just made when no hole was filled.
    result.has_tight_set = true;
    t0 = std::chrono::steady_clock::now();
    const Stage tight("computing the tight set");
    const bool reuse = stats.holes_filled == 0 && !is_convolution(run.method);
    result.tight = detail::tight_set_by_convolution(p, q, reuse ? &sums : nullptr);
    stats.ms_tight = detail::ms_since(t0);
  }

  detail::finish_stats(result, counters);
  if (options.keep_details) {
    result.pieces_p = std::move(pp);
    result.pieces_q = std::move(pq);
  }
  return result;
}

}  // namespace msum
