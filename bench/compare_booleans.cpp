// SPDX-License-Identifier: Apache-2.0
// msum_compare_booleans: msum's boolean_operation against CGAL 5.5's Polygon_set_2 on the same
// inputs in one run; prints a markdown table.
//
// Inputs: neighbouring countries (shared borders), countries against copies of themselves moved
// by a grid unit, and seeded generated families at a few sizes. For each pair and operation, each
// timing is the median of K repeats interleaved round-robin (msum, CGAL, msum, ...) so that
// machine noise hits both alike. With --blocked, each library instead runs its K repeats in a
// row after one untimed call (as a benchmark loop of one library would): interleaved, the first
// large allocation of each call pays for consolidating the small blocks the other library has
// just freed (glibc's malloc_consolidate), which is then charged to the wrong library. With
// --consolidate, the runs stay interleaved but each timed call is preceded by an untimed large
// allocation, which consolidates whatever the previous call freed: neither library pays for the
// other's (nor for its own earlier) frees. msum's time is boolean_operation from its exact polygons; CGAL's
// is building both Polygon_set_2 values from prebuilt Epeck polygons, the operation, and reading
// the polygons with holes out (conversion into and out of CGAL's types excluded); "CGAL op" is
// the operation and read-out alone, both sets already built. Ratios are CGAL / msum (> 1: msum
// faster). The last column says whether the results are equal byte for byte once canonical.
//
// Usage: msum_compare_booleans [--repeat K] [--filter SUBSTRING] [--blocked | --consolidate]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <string>
#include <tuple>
#include <vector>

#include "msum/boolean.hpp"
#include "msum/io.hpp"
#include "oracle/cgal_bridge.hpp"
#include "support/boolean_oracle.hpp"
#include "support/generators.hpp"
#include "support/median.hpp"

namespace {

using namespace msum;
using namespace msum::oracle;

using test::median;

// An allocation in glibc's large-bin range consolidates every freed small block first.
void consolidate_heap() {
  void* p = std::malloc(4096);
  asm volatile("" : : "g"(p) : "memory");  // keep the pair from being optimised away
  std::free(p);
}

std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, v < 10 ? "%.2f" : "%.1f", v);
  return buf;
}

RatPolygonSet rat_set(const PolygonSet& s) {
  RatPolygonSet out;
  for (const PolygonWithHoles& p : s.polygons()) out.push_back(to_rat(p));
  return out;
}

RatPolygonSet shifted(const RatPolygonSet& s, Coord dx, Coord dy) {
  RatPolygonSet out = s;
  const mpq_class mx(mpz_class(std::to_string(dx))), my(mpz_class(std::to_string(dy)));
  auto move = [&](RatRing& r) {
    for (RatPoint& p : r) p = RatPoint(p.x() + mx, p.y() + my);
  };
  for (RatPolygonWithHoles& p : out) {
    move(p.outer);
    for (RatRing& h : p.holes) move(h);
  }
  return out;
}

struct Pair {
  std::string name;
  RatPolygonSet a, b;
};

/// Countries from tests/data/countries on one grid; empty on any error (printed).
std::vector<RatPolygonSet> countries(const std::vector<std::string>& codes) {
  std::vector<ParsedInput> parsed;
  for (const std::string& c : codes) {
    Result<ParsedInput> in = parse_polygon_file(std::string(MSUM_TEST_DATA) + "/countries/" + c + ".geojson");
    if (!in) {
      std::cerr << in.error().describe() << "\n";
      return {};
    }
    parsed.push_back(std::move(in).take());
  }
  std::vector<const ParsedInput*> ptrs;
  for (const ParsedInput& p : parsed) ptrs.push_back(&p);
  Result<GridMapping> grid = choose_grid(ptrs, GridOptions{});
  if (!grid) {
    std::cerr << grid.error().describe() << "\n";
    return {};
  }
  std::vector<RatPolygonSet> out;
  for (const ParsedInput& p : parsed) {
    Result<PolygonSet> s = to_polygon_set(p, grid.value());
    if (!s) {
      std::cerr << s.error().describe() << "\n";
      return {};
    }
    out.push_back(rat_set(s.value()));
  }
  return out;
}

/// Scale 2^20 (coordinates near 10^6) so that thousands of random vertices round to valid polygons.
RatPolygonSet generated(gen::Family f, int size, std::uint64_t seed, Coord scale = Coord{1} << 20) {
  const gen::Case c = gen::make_case(f, size, seed, scale);
  return rat_set(gen::to_polygon_set(c.rings));
}

std::size_t vertices(const RatPolygonSet& s) {
  std::size_t n = 0;
  for (const RatPolygonWithHoles& p : s) {
    n += p.outer.size();
    for (const RatRing& h : p.holes) n += h.size();
  }
  return n;
}

std::vector<Pair> pairs() {
  std::vector<Pair> out;
  for (const auto& [a, b] : std::vector<std::pair<std::string, std::string>>{
           {"ISR", "PSE"}, {"ISR", "JOR"}, {"LBN", "SYR"}, {"BDI", "RWA"}, {"SWZ", "ZAF"}, {"LSO", "ZAF"},
           {"AUT", "SVN"}, {"ALB", "MKD"}}) {
    const std::vector<RatPolygonSet> s = countries({a, b});
    if (s.size() == 2) out.push_back({a + "+" + b, s[0], s[1]});
  }
  for (const auto& [c, dx, dy] : std::vector<std::tuple<std::string, Coord, Coord>>{
           {"ISR", 1, 1}, {"SYR", 2, 1}, {"AUT", 1, 1}, {"ZAF", 1, 0}}) {
    const std::vector<RatPolygonSet> s = countries({c});
    if (s.size() == 1)
      out.push_back({c + "+" + c + "(" + std::to_string(dx) + "," + std::to_string(dy) + ")", s[0], shifted(s[0], dx, dy)});
  }
  using gen::Family;
  for (int n : {100, 1000, 5000}) {
    const std::string sz = std::to_string(n);
    out.push_back({"random" + sz + "+random" + sz, generated(Family::RandomSimple, n, 1), generated(Family::RandomSimple, n, 2)});
    out.push_back({"star" + sz + "+star" + sz + "(1,1)", generated(Family::Star, n / 2, 3),
                   shifted(generated(Family::Star, n / 2, 3), 1, 1)});
  }
  for (int teeth : {25, 250}) {
    const std::string sz = std::to_string(teeth);
    out.push_back({"collinear-comb" + sz + "+itself(1,0)", generated(Family::CollinearComb, teeth, 5),
                   shifted(generated(Family::CollinearComb, teeth, 5), 1, 0)});
  }
  for (int holes : {16, 100}) {
    const std::string sz = std::to_string(holes);
    out.push_back({"holes" + sz + "+star-holes" + sz, generated(Family::Holes, holes, 7), generated(Family::StarHoles, holes, 8)});
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  int repeat = 5;
  std::string filter;
  bool blocked = false, consolidate = false;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--repeat") == 0 && i + 1 < argc) {
      repeat = std::max(1, std::atoi(argv[++i]));
    } else if (std::strcmp(argv[i], "--filter") == 0 && i + 1 < argc) {
      filter = argv[++i];
    } else if (std::strcmp(argv[i], "--blocked") == 0) {
      blocked = true;
    } else if (std::strcmp(argv[i], "--consolidate") == 0) {
      consolidate = true;
    } else {
      std::cerr << "usage: msum_compare_booleans [--repeat K] [--filter SUBSTRING] [--blocked | --consolidate]\n";
      return 2;
    }
  }
  std::cout << "Median of " << repeat
            << (blocked       ? " runs in a row per library (after one untimed run)"
                : consolidate ? " interleaved runs, each after an untimed consolidating allocation"
                              : " interleaved runs")
            << ", milliseconds; ratio = CGAL / msum (> 1: msum faster).\n\n";
  std::cout << "| pair | vertices | op | msum | CGAL | CGAL op | ratio | result vertices | msum = CGAL |\n";
  std::cout << "|---|---:|---|---:|---:|---:|---:|---:|:---:|\n";
  std::vector<double> ratios;
  int unequal = 0;
  for (const Pair& pr : pairs()) {
    if (!filter.empty() && pr.name.find(filter) == std::string::npos) continue;
    const CgalPolygonSet ca(pr.a), cb(pr.b);
    for (BooleanOp op : kAllBooleanOps) {
      std::vector<double> mine, theirs, theirs_op;
      RatPolygonSet msum_out;
      std::string error;
      auto run_msum = [&](bool record) {
        if (consolidate) consolidate_heap();
        const auto t0 = std::chrono::steady_clock::now();
        BooleanResult r = boolean_operation(pr.a, pr.b, op);
        const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
        if (!record) return;
        mine.push_back(ms);
        if (mine.size() == 1) msum_out = std::move(r.polygons);
      };
      auto run_cgal = [&](bool record) {
        if (consolidate) consolidate_heap();
        const CgalBoolean c = cgal_boolean(ca, cb, op, /*convert=*/false);
        if (!c.ok) {
          error = c.error;
          return false;
        }
        if (record) {
          theirs.push_back(c.ms);
          theirs_op.push_back(c.ms_op);
        }
        return true;
      };
      if (blocked) {
        run_msum(false);
        for (int k = 0; k < repeat; ++k) run_msum(true);
        if (run_cgal(false)) {
          for (int k = 0; k < repeat && run_cgal(true); ++k) {
          }
        }
      } else {
        for (int k = 0; k < repeat; ++k) {
          run_msum(true);
          if (!run_cgal(true)) break;
        }
      }
      std::string same = "—";
      if (error.empty()) {
        const CgalBoolean ref = cgal_boolean(ca, cb, op);
        if (ref.ok) same = ref.polygons == msum_out ? "yes" : "**no**";
        if (!ref.ok) error = ref.error;
      }
      if (same == "**no**") ++unequal;
      const double ratio = median(mine) > 0 && !theirs.empty() ? median(theirs) / median(mine) : 0;
      if (ratio > 0) ratios.push_back(ratio);
      std::cout << "| " << pr.name << " | " << vertices(pr.a) + vertices(pr.b) << " | " << op_name(op) << " | "
                << fmt(median(mine)) << " | " << (theirs.empty() ? "—" : fmt(median(theirs))) << " | "
                << (theirs_op.empty() ? "—" : fmt(median(theirs_op))) << " | " << (ratio > 0 ? fmt(ratio) + "×" : "—")
                << " | " << vertices(msum_out) << " | " << same << " |\n";
      if (!error.empty()) std::cerr << pr.name << " " << op_name(op) << ": " << error << "\n";
      std::cout.flush();
    }
  }
  std::cout << "\nMedian ratio CGAL / msum over " << ratios.size() << " rows: " << fmt(median(ratios)) << "×";
  if (unequal > 0) std::cout << "; " << unequal << " rows where the results differ";
  std::cout << ".\nCGAL exact number type: " << cgal_exact_type_name() << "; built with CGAL_NDEBUG.\n";
  return 0;
}
