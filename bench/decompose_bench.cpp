// SPDX-License-Identifier: Apache-2.0
// Google Benchmark suite: BM_Decompose/<method>/notched/<n> — decomposition time against size.
//
// Inputs are gen::notched(n, r = n / 5) polygons (exactly n vertices, r reflex; "notched": deep
// notches, "shallow": shallow ones, where nearly every pair with a reflex end is a diagonal), the sizes the
// issue times: every method up to 1000 vertices except the dynamic programs, which run up to
// the size their complexity is meant for (min-convex and the triangulation DPs 500/100,
// min-length-convex 200/40, min-degree-squares-convex 100/20); BM_DecomposeMixed/<n> times
// decompose_mixed on two notched polygons of n vertices and n / 4 reflex (the 60/15).
// Counters: pieces, reflex vertices, degree squares and chord length of the last iteration.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "msum/decompose.hpp"
#include "msum/io.hpp"
#include "support/generators.hpp"

namespace {

using namespace msum;

void run_decompose(benchmark::State& state, std::shared_ptr<const PolygonSet> in, DecompositionMethod method) {
  DecompositionOptions options;
  options.method = method;
  DecompositionMetrics metrics;
  for (auto _ : state) {
    Result<Decomposition> d = decompose(*in, options);
    if (!d) {
      state.SkipWithError(d.error().describe().c_str());
      return;
    }
    metrics = d.value().metrics;
    benchmark::DoNotOptimize(d.value().pieces.data());
  }
  state.counters["vertices"] = static_cast<double>(in->vertex_count());
  state.counters["reflex"] = static_cast<double>(metrics.reflex_vertices);
  state.counters["pieces"] = static_cast<double>(metrics.pieces);
  state.counters["degree_squares"] = static_cast<double>(metrics.degree_squares);
  state.counters["chord_length"] = metrics.chord_length;
}

void run_mixed(benchmark::State& state, std::shared_ptr<const PolygonSet> p, std::shared_ptr<const PolygonSet> q) {
  double cost = 0;
  std::size_t kp = 0, kq = 0;
  for (auto _ : state) {
    Result<MixedDecomposition> d = decompose_mixed(*p, *q);
    if (!d) {
      state.SkipWithError(d.error().describe().c_str());
      return;
    }
    cost = d.value().cost;
    kp = d.value().p.pieces.size();
    kq = d.value().q.pieces.size();
  }
  state.counters["cost"] = cost;
  state.counters["pieces_p"] = static_cast<double>(kp);
  state.counters["pieces_q"] = static_cast<double>(kq);
}

int largest_size(DecompositionMethod m) {
  using M = DecompositionMethod;
  switch (m) {
    case M::MinConvex:
    case M::MinMaxDegreeTriangulation:
    case M::MinDegreeSquaresTriangulation: return 500;
    case M::MinLengthConvex: return 200;
    case M::MinDegreeSquaresConvex: return 100;
    case M::Mixed: return 60;
    default: return 1000;
  }
}

void register_all() {
  const std::vector<DecompositionMethod> implemented = all_decomposition_methods();
  for (const bool shallow : {false, true}) {
    for (DecompositionMethod m : implemented) {
      for (int n : {50, 100, 200, 500, 1000}) {
        if (n > largest_size(m)) continue;
        auto in = std::make_shared<const PolygonSet>(gen::to_polygon_set(gen::notched(n, n / 5, 1, shallow)));
        const std::string name = "BM_Decompose/" + std::string(to_string(m)) + (shallow ? "/shallow/" : "/notched/") +
                                 std::to_string(n);
        benchmark::RegisterBenchmark(name.c_str(), run_decompose, in, m)->Unit(benchmark::kMillisecond);
      }
    }
  }
  // Large borders: the mainland rings of India, Norway and Chile (scripts/experiments/data, 858,
  // 1063 and 510 vertices) as BM_Decompose/<method>/border/<A3>, and those of bench/data/borders
  // (Russia 4114, China 2829, Canada 1693 vertices; with their holes 4907 / 85, 3026 / 35 and
  // 2748 / 141) as BM_Decompose/<method>/border/<A3>-mainland and <A3>-holes.
  std::vector<std::pair<std::string, std::string>> borders;  // (name, file)
  for (const char* country : {"IND", "NOR", "CHL"}) {
    borders.emplace_back(country, std::string(MSUM_SOURCE_DIR) + "/scripts/experiments/data/" + country + "-mainland.geojson");
  }
  for (const char* country : {"RUS", "CHN", "CAN"}) {
    for (const char* part : {"-mainland", "-holes"}) {
      borders.emplace_back(std::string(country) + part,
                           std::string(MSUM_SOURCE_DIR) + "/bench/data/borders/" + country + part + ".geojson");
    }
  }
  for (const auto& [label, file] : borders) {
    Result<ParsedInput> parsed = parse_polygon_file(file);
    if (!parsed) continue;
    Result<GridMapping> grid = choose_grid({&parsed.value()}, GridOptions{});
    if (!grid) continue;
    Result<PolygonSet> set = to_polygon_set(parsed.value(), grid.value());
    if (!set) continue;
    auto in = std::make_shared<const PolygonSet>(std::move(set).take());
    for (DecompositionMethod m : {DecompositionMethod::NaiveTriangulation, DecompositionMethod::HertelMehlhorn,
                                  DecompositionMethod::GreedyConvex, DecompositionMethod::MinConvex,
                                  DecompositionMethod::Slab, DecompositionMethod::AngleBisector,
                                  DecompositionMethod::SmallSideAngleBisector}) {
      const std::string name = "BM_Decompose/" + std::string(to_string(m)) + "/border/" + label;
      benchmark::RegisterBenchmark(name.c_str(), run_decompose, in, m)->Unit(benchmark::kMillisecond);
    }
  }
  for (const bool shallow : {false, true}) {
    for (int n : {20, 40, 60}) {
      auto p = std::make_shared<const PolygonSet>(gen::to_polygon_set(gen::notched(n, n / 4, 1, shallow)));
      auto q = std::make_shared<const PolygonSet>(gen::to_polygon_set(gen::notched(n, n / 4, 2, shallow)));
      const std::string name = std::string("BM_DecomposeMixed/") + (shallow ? "shallow/" : "notched/") + std::to_string(n);
      benchmark::RegisterBenchmark(name.c_str(), run_mixed, p, q)->Unit(benchmark::kMillisecond);
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  register_all();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
