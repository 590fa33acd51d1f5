// SPDX-License-Identifier: Apache-2.0
// msum_compare_cgal: msum against CGAL 5.5 on the same inputs in one run; prints a markdown table.
//
// For each shared pair: msum slab vs CGAL's Polygon_vertical_decomposition_2, msum angle-bisector
// and msum small-side-angle-bisector (the paper's Section 5.3 method CGAL implements) vs CGAL's
// Small_side_angle_bisector_decomposition_2 (simple polygons only), and CGAL's reduced
// convolution as a reference. Each timing is the sum computation alone (parsing and conversion
// into CGAL's types excluded; decomposition included), the median of K repeats interleaved
// round-robin so that machine noise hits every method alike. Ratios are CGAL / msum (> 1: msum
// faster). The last column says whether msum's slab result equals CGAL's reduced convolution
// exactly (area and canonical boundary).
//
// Usage: msum_compare_cgal [--repeat K] [--data DIR]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "msum/io.hpp"
#include "msum/sum.hpp"
#include "oracle/cgal_bridge.hpp"
#include "support/exact_region.hpp"
#include "support/median.hpp"

namespace {

using namespace msum;
using namespace msum::oracle;

using test::median;

std::optional<PolygonSet> read_pair(const std::string& a_spec, const std::string& b_spec, PolygonSet* q) {
  Result<ParsedInput> a = parse_polygon_file(a_spec);
  Result<ParsedInput> b = parse_polygon_file(b_spec);
  if (!a || !b) {
    std::cerr << (!a ? a.error().describe() : b.error().describe()) << "\n";
    return std::nullopt;
  }
  Result<GridMapping> grid = choose_grid({&a.value(), &b.value()}, GridOptions{});
  if (!grid) {
    std::cerr << grid.error().describe() << "\n";
    return std::nullopt;
  }
  Result<PolygonSet> p = to_polygon_set(a.value(), grid.value());
  Result<PolygonSet> qq = to_polygon_set(b.value(), grid.value());
  if (!p || !qq) {
    std::cerr << (!p ? p.error().describe() : qq.error().describe()) << "\n";
    return std::nullopt;
  }
  *q = std::move(qq).take();
  return std::move(p).take();
}

SumOptions decomposition(DecompositionMethod m) {
  SumOptions o;
  o.method = SumMethod::Decomposition;
  o.decomposition_p.method = m;
  o.decomposition_q.method = m;
  return o;
}

/// Milliseconds of one msum sum, or nullopt (with the error printed once by the caller).
std::optional<double> time_msum(const PolygonSet& p, const PolygonSet& q, const SumOptions& o,
                                std::vector<RatPolygonWithHoles>* out, std::string* error) {
  const auto t0 = std::chrono::steady_clock::now();
  Result<SumResult> r = minkowski_sum(p, q, o);
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  if (!r) {
    *error = r.error().describe();
    return std::nullopt;
  }
  if (out != nullptr) *out = r.value().polygons;
  return ms;
}

std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, v < 10 ? "%.2f" : "%.1f", v);
  return buf;
}

std::string cell(const std::vector<double>& v) { return v.empty() ? "—" : fmt(median(v)); }
std::string ratio(const std::vector<double>& cgal, const std::vector<double>& mine) {
  if (cgal.empty() || mine.empty() || median(mine) <= 0) return "—";
  return fmt(median(cgal) / median(mine)) + "×";
}

}  // namespace

int main(int argc, char** argv) {
  int repeat = 5;
  std::string data = std::string(MSUM_TEST_DATA) + "/cgal/";
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--repeat") == 0 && i + 1 < argc) {
      repeat = std::max(1, std::atoi(argv[++i]));
    } else if (std::strcmp(argv[i], "--data") == 0 && i + 1 < argc) {
      data = std::string(argv[++i]) + "/";
    } else {
      std::cerr << "usage: msum_compare_cgal [--repeat K] [--data DIR]\n";
      return 2;
    }
  }
  struct Pair {
    std::string name, p, q;
  };
  std::vector<Pair> pairs;
  for (const char* f : {"chain", "comb", "fork", "knife", "random", "random2"})
    pairs.push_back({std::string("bench/") + f, std::string("bench/") + f + ".dat:1", std::string("bench/") + f + ".dat:2"});
  const std::vector<std::pair<std::string, std::string>> test_pairs = {
      {"comb_part1", "comb_part2"}, {"fork_part1", "fork_part2"}, {"knife_part1", "knife_part2"},
      {"random_part1", "random_part2"}, {"star_50_1", "star_50_2"}, {"pwh1", "pwh1"},
      {"pwh2", "pwh2"}, {"pwh1", "pwh2"}, {"pwh3", "pwh1"}, {"pwh3", "pwh2"}};
  for (const auto& [a, b] : test_pairs) pairs.push_back({a + "+" + b, "test/" + a + ".dat", "test/" + b + ".dat"});

  std::cout << "Median of " << repeat << " runs, milliseconds; ratio = CGAL / msum (> 1: msum faster).\n\n";
  std::cout << "| pair | vertices | msum slab | CGAL vertical | ratio | msum angle-bisector | msum small-side AB | "
               "CGAL SSAB | ratio AB | ratio small-side | CGAL reduced conv. | msum = CGAL |\n";
  std::cout << "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|:---:|\n";
  for (const Pair& pr : pairs) {
    PolygonSet q;
    const std::optional<PolygonSet> p = read_pair(data + pr.p, data + pr.q, &q);
    if (!p || p->polygons().size() != 1 || q.polygons().size() != 1) {
      std::cout << "| " << pr.name << " | could not read | | | | | | | | | | |\n";
      continue;
    }
    const CgalPolygon cp(p->polygons()[0]), cq(q.polygons()[0]);
    const bool holes = cp.has_holes() || cq.has_holes();
    std::vector<double> slab, ab, ss, vert, ssab, rc;
    std::string slab_err, ab_err, ss_err, cgal_err;
    std::vector<RatPolygonWithHoles> slab_out;
    const SumOptions slab_opt = decomposition(DecompositionMethod::Slab);
    const SumOptions ab_opt = decomposition(DecompositionMethod::AngleBisector);
    const SumOptions ss_opt = decomposition(DecompositionMethod::SmallSideAngleBisector);
    for (int k = 0; k < repeat; ++k) {
      if (slab_err.empty())
        if (auto ms = time_msum(*p, q, slab_opt, k == 0 ? &slab_out : nullptr, &slab_err)) slab.push_back(*ms);
      if (ab_err.empty())
        if (auto ms = time_msum(*p, q, ab_opt, nullptr, &ab_err)) ab.push_back(*ms);
      if (ss_err.empty())
        if (auto ms = time_msum(*p, q, ss_opt, nullptr, &ss_err)) ss.push_back(*ms);
      for (auto [m, sink] : {std::pair{CgalMethod::VerticalDecomposition, &vert},
                             std::pair{CgalMethod::SmallSideAngleBisector, &ssab},
                             std::pair{CgalMethod::ReducedConvolution, &rc}}) {
        if (!cgal_accepts(m, holes)) continue;
        const CgalSum s = cgal_minkowski_sum(cp, cq, m, /*convert=*/false);
        if (s.ok) sink->push_back(s.ms);
        else cgal_err = s.error;
      }
    }
    std::string same = "—";
    if (!slab_out.empty()) {
      const CgalSum ref = cgal_minkowski_sum(cp, cq, CgalMethod::ReducedConvolution);
      if (ref.ok) same = compare_regions(region_of(slab_out), ref.region).equal() ? "yes" : "**no**";
    }
    std::cout << "| " << pr.name << " | " << (p->vertex_count() + q.vertex_count()) << " | " << cell(slab) << " | "
              << cell(vert) << " | " << ratio(vert, slab) << " | " << cell(ab) << " | " << cell(ss) << " | "
              << cell(ssab) << " | " << ratio(ssab, ab) << " | " << ratio(ssab, ss) << " | " << cell(rc) << " | " << same
              << " |\n";
    if (!slab_err.empty()) std::cerr << pr.name << ": msum slab: " << slab_err << "\n";
    if (!ab_err.empty()) std::cerr << pr.name << ": msum angle-bisector: " << ab_err << "\n";
    if (!ss_err.empty()) std::cerr << pr.name << ": msum small-side-angle-bisector: " << ss_err << "\n";
    if (!cgal_err.empty()) std::cerr << pr.name << ": " << cgal_err << "\n";
    std::cout.flush();
  }
  std::cout << "\nCGAL exact number type: " << cgal_exact_type_name() << "; built with CGAL_NDEBUG.\n";
  return 0;
}
