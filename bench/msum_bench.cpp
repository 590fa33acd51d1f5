// SPDX-License-Identifier: Apache-2.0
// Google Benchmark suite: BM_MinkowskiSum/<method>/<family>/<n> over generated families and CGAL's pairs.
//
// <method> is the decomposition (slab, angle-bisector, kd, small-side-angle-bisector, min-convex)
// and the union: "-dc" (divide and conquer, the default), "-arr" (one arrangement of all convex
// sums, the paper's), "-inc" (incremental).
// Generated pairs sum family(n, seed 1) with family(max(2, n / 4), seed 2); CGAL's pairs are read
// from tests/data/cgal with msum's readers (parsing excluded from the timings). Counters come from
// SumStats of the last iteration: pieces, arrangement size, and predicate calls decided by the
// floating-point filter or by the exact fallback, which explain timings better than seconds do.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <iostream>
#include <memory>
#include <string>

#include "msum/io.hpp"
#include "msum/sum.hpp"
#include "support/generators.hpp"

namespace {

using namespace msum;

struct Input {
  PolygonSet p, q;
  bool holes = false;
};

bool any_holes(const PolygonSet& s) {
  for (const PolygonWithHoles& p : s.polygons())
    if (p.has_holes()) return true;
  return false;
}

SumOptions decomposition(DecompositionMethod method, UnionMethod u) {
  SumOptions options;
  options.method = SumMethod::Decomposition;
  options.decomposition_p.method = method;
  options.decomposition_q.method = method;
  options.union_method = u;
  return options;
}

void run_sum(benchmark::State& state, std::shared_ptr<const Input> in, SumOptions options) {
  SumStats stats;
  for (auto _ : state) {
    Result<SumResult> r = minkowski_sum(in->p, in->q, options);
    if (!r) {
      state.SkipWithError(r.error().describe().c_str());
      return;
    }
    stats = r.value().stats;
    benchmark::DoNotOptimize(r.value().polygons.data());
  }
  state.counters["vertices"] = static_cast<double>(in->p.vertex_count() + in->q.vertex_count());
  state.counters["pieces_p"] = static_cast<double>(stats.pieces_p);
  state.counters["pieces_q"] = static_cast<double>(stats.pieces_q);
  state.counters["convex_sums"] = static_cast<double>(stats.convex_sums);
  state.counters["arr_vertices"] = static_cast<double>(stats.arrangement_vertices);
  state.counters["arr_edges"] = static_cast<double>(stats.arrangement_edges);
  state.counters["out_vertices"] = static_cast<double>(stats.output_vertices);
  state.counters["pred_filtered"] = static_cast<double>(stats.predicates_filtered);
  state.counters["pred_exact"] = static_cast<double>(stats.predicates_exact);
  state.counters["constructions"] = static_cast<double>(stats.constructions);
  state.counters["segments"] = static_cast<double>(stats.input_segments);
  state.counters["decomposed"] = stats.method_run == SumMethod::Decomposition ? 1 : 0;  // auto's choice
}

// auto and the two convolutions, named like the decompositions: BM_MinkowskiSum/auto/star/32.
void register_methods(const std::string& family, std::size_t n, const std::shared_ptr<const Input>& in) {
  for (SumMethod m : {SumMethod::Auto, SumMethod::ReducedConvolution, SumMethod::FullConvolution}) {
    SumOptions options;
    options.method = m;
    const std::string name = "BM_MinkowskiSum/" + std::string(to_string(m)) + "/" + family + "/" + std::to_string(n);
    benchmark::RegisterBenchmark(name.c_str(), run_sum, in, options)->Unit(benchmark::kMillisecond);
  }
}

void register_pair(const std::string& family, std::size_t n, std::shared_ptr<const Input> in) {
  const std::pair<UnionMethod, const char*> unions[] = {
      {UnionMethod::DivideConquer, "dc"}, {UnionMethod::Arrangement, "arr"}, {UnionMethod::Incremental, "inc"}};
  // The methods worth timing in a sum (the triangulations are known to be slow, paper Section 4.2);
  // msum_decompose_bench times every method's decomposition alone.
  const std::vector<DecompositionMethod> implemented = all_decomposition_methods();
  for (DecompositionMethod m : {DecompositionMethod::Slab, DecompositionMethod::AngleBisector, DecompositionMethod::Kd,
                                DecompositionMethod::SmallSideAngleBisector, DecompositionMethod::MinConvex}) {
    if (std::find(implemented.begin(), implemented.end(), m) == implemented.end()) continue;
    for (const auto& [u, u_name] : unions) {
      const std::string name = "BM_MinkowskiSum/" + std::string(to_string(m)) + "-" + u_name + "/" + family + "/" +
                               std::to_string(n);
      benchmark::RegisterBenchmark(name.c_str(), run_sum, in, decomposition(m, u))->Unit(benchmark::kMillisecond);
    }
  }
  register_methods(family, n, in);
}

void register_generated() {
  struct Sizes {
    gen::Family family;
    std::vector<int> sizes;
  };
  const std::vector<Sizes> table = {
      {gen::Family::Star, {8, 16, 32}},         {gen::Family::Comb, {8, 16, 32}},
      {gen::Family::Fork, {4, 8, 16}},          {gen::Family::Knife, {8, 16, 32}},
      {gen::Family::RandomSimple, {16, 32, 64}}, {gen::Family::Holes, {4, 9, 16}},
  };
  for (const Sizes& s : table)
    for (int n : s.sizes) {
      auto in = std::make_shared<Input>();
      in->p = gen::to_polygon_set(gen::generate(s.family, n, 1));
      in->q = gen::to_polygon_set(gen::generate(s.family, std::max(2, n / 4), 2));
      in->holes = any_holes(in->p) || any_holes(in->q);
      register_pair(gen::to_string(s.family), static_cast<std::size_t>(n), in);
    }
  // Large seeded pairs (two polygons of about n vertices each): auto and the small-side
  // angle-bisector decomposition only. BM_MinkowskiSum/auto/random-large/1000 is the
  // issue's "two random 1000-gons".
  const std::vector<Sizes> large = {{gen::Family::RandomSimple, {250, 500, 1000}}, {gen::Family::Star, {250, 500, 1000}}};
  for (const Sizes& s : large)
    for (int n : s.sizes) {
      auto in = std::make_shared<Input>();
      in->p = gen::to_polygon_set(gen::generate(s.family, n, 3));
      in->q = gen::to_polygon_set(gen::generate(s.family, n, 4));
      const std::string family = std::string(gen::to_string(s.family)) + "-large";
      const std::string name = "BM_MinkowskiSum/small-side-angle-bisector-dc/" + family + "/" + std::to_string(n);
      benchmark::RegisterBenchmark(name.c_str(), run_sum, in,
                                   decomposition(DecompositionMethod::SmallSideAngleBisector, UnionMethod::DivideConquer))
          ->Unit(benchmark::kMillisecond);
      // Only auto: the convolutions' arrangements there have millions of vertices (the reduced
      // convolution of the random 500-gons took 107 s, the full 250-gons 27 s).
      SumOptions automatic;
      const std::string auto_name = "BM_MinkowskiSum/auto/" + family + "/" + std::to_string(n);
      benchmark::RegisterBenchmark(auto_name.c_str(), run_sum, in, automatic)->Unit(benchmark::kMillisecond);
    }
}

void register_cgal_pairs() {
  const std::string data = std::string(MSUM_TEST_DATA) + "/cgal/";
  const std::vector<std::pair<std::string, std::pair<std::string, std::string>>> pairs = {
      {"cgal-chain", {"bench/chain.dat:1", "bench/chain.dat:2"}},
      {"cgal-comb", {"bench/comb.dat:1", "bench/comb.dat:2"}},
      {"cgal-fork", {"bench/fork.dat:1", "bench/fork.dat:2"}},
      {"cgal-knife", {"bench/knife.dat:1", "bench/knife.dat:2"}},
      {"cgal-random", {"bench/random.dat:1", "bench/random.dat:2"}},
      {"cgal-random2", {"bench/random2.dat:1", "bench/random2.dat:2"}},
      {"cgal-star50", {"test/star_50_1.dat", "test/star_50_2.dat"}},
      {"cgal-pwh3-pwh1", {"test/pwh3.dat", "test/pwh1.dat"}},
  };
  for (const auto& [name, files] : pairs) {
    Result<ParsedInput> a = parse_polygon_file(data + files.first);
    Result<ParsedInput> b = parse_polygon_file(data + files.second);
    if (!a || !b) {
      std::cerr << "skipping " << name << ": " << (!a ? a.error().describe() : b.error().describe()) << "\n";
      continue;
    }
    Result<GridMapping> grid = choose_grid({&a.value(), &b.value()}, GridOptions{});
    if (!grid) {
      std::cerr << "skipping " << name << ": " << grid.error().describe() << "\n";
      continue;
    }
    Result<PolygonSet> p = to_polygon_set(a.value(), grid.value());
    Result<PolygonSet> q = to_polygon_set(b.value(), grid.value());
    if (!p || !q) {
      std::cerr << "skipping " << name << ": " << (!p ? p.error().describe() : q.error().describe()) << "\n";
      continue;
    }
    auto in = std::make_shared<Input>();
    in->p = std::move(p).take();
    in->q = std::move(q).take();
    in->holes = any_holes(in->p) || any_holes(in->q);
    register_pair(name, in->p.vertex_count() + in->q.vertex_count(), in);
  }
}

}  // namespace

int main(int argc, char** argv) {
  register_generated();
  register_cgal_pairs();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
