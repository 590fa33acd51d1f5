// SPDX-License-Identifier: Apache-2.0
// msum_compare_nfp: no-fit polygons of the ESICUP instances, msum against CGAL 5.5's reduced
// convolution (minkowski_sum_2) of A + -(B - b0) on every ordered pair of oriented items, in one
// run; then each instance's whole NFP set (no_fit_polygons, its cache and mirroring included)
// with 1 and 2 threads. Prints markdown.
//
// Per pair, msum's time is minkowski_sum of the two exact polygons with the tight set (the
// perfect fits that CGAL does not give); CGAL's is minkowski_sum_2 from prebuilt Epeck polygons
// (conversion excluded). Each is the median of K repeats, interleaved msum, CGAL, msum, ..., each
// timed call after an untimed 4 KiB allocation (neither library pays for the other's frees; see
// compare_booleans.cpp). Ratios are CGAL / msum (> 1: msum faster). Every msum NFP is compared
// with CGAL's exactly (area and canonical boundary); "equal" counts the pairs that agree.
//
// Usage: msum_compare_nfp [--repeat K] [--filter SUBSTRING] [--no-tight]
// (--no-tight times msum's sums without the tight set, like for like with CGAL)
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>

#include "msum/io.hpp"
#include "msum/nesting.hpp"
#include "oracle/cgal_bridge.hpp"
#include "support/exact_region.hpp"
#include "support/median.hpp"

namespace {

using namespace msum;
using namespace msum::oracle;

void consolidate_heap() {
  void* p = std::malloc(4096);
  asm volatile("" : : "g"(p) : "memory");
  std::free(p);
}

double ms_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, v < 10 ? "%.2f" : "%.1f", v);
  return buf;
}

// Integer grid rings for CGAL: every coordinate times the instance's common denominator.
Ring grid_ring(const RatRing& ring, const mpz_class& scale) {
  Ring out;
  for (const RatPoint& v : ring) {
    const mpq_class x = v.x() * scale, y = v.y() * scale;
    out.push_back({x.get_num().get_si(), y.get_num().get_si()});
  }
  return out;
}

RatPolygonSet scaled(RatPolygonSet set, const mpz_class& scale) {
  for (RatPolygonWithHoles& p : set) {
    for (RatRing* r : [&] {
           std::vector<RatRing*> rings{&p.outer};
           for (RatRing& h : p.holes) rings.push_back(&h);
           return rings;
         }()) {
      for (RatPoint& v : *r) v = RatPoint(v.x() * scale, v.y() * scale);
    }
  }
  return set;
}

struct Row {
  std::string name;
  std::size_t pairs = 0, equal = 0;
  std::vector<double> ratios;
  double msum_total = 0, cgal_total = 0;
  double set_1 = 0, set_2 = 0;
  std::size_t sums = 0;
};

}  // namespace

int main(int argc, char** argv) {
  int repeat = 5;
  std::string filter;
  bool tight = true;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--repeat") == 0 && i + 1 < argc) {
      repeat = std::max(1, std::atoi(argv[++i]));
    } else if (std::strcmp(argv[i], "--filter") == 0 && i + 1 < argc) {
      filter = argv[++i];
    } else if (std::strcmp(argv[i], "--no-tight") == 0) {
      tight = false;
    } else {
      std::cerr << "usage: msum_compare_nfp [--repeat K] [--filter SUBSTRING] [--no-tight]\n";
      return 2;
    }
  }
  std::vector<Row> rows;
  for (const char* name : {"albano", "shirts", "trousers"}) {
    if (!filter.empty() && std::string(name).find(filter) == std::string::npos) continue;
    auto instance = parse_nesting_file(std::string(MSUM_TEST_DATA) + "/esicup/" + name + ".json");
    if (!instance) {
      std::cerr << instance.error().describe() << '\n';
      return 1;
    }
    auto set = no_fit_polygons(instance.value());
    if (!set) {
      std::cerr << set.error().describe() << '\n';
      return 1;
    }
    const NfpSet& s = set.value();
    mpz_class scale = 1;
    for (const OrientedItem& o : s.oriented) {
      for (const RatPoint& v : o.shape) {
        mpz_lcm(scale.get_mpz_t(), scale.get_mpz_t(), v.x().get_den_mpz_t());
        mpz_lcm(scale.get_mpz_t(), scale.get_mpz_t(), v.y().get_den_mpz_t());
      }
    }
    Row row;
    row.name = name;
    row.sums = s.sums;
    for (const NoFitPolygon& nfp : s.nfps) {
      const RatRing& a = s.oriented[nfp.a].shape;
      RatRing b = s.oriented[nfp.b].shape;
      const RatPoint b0 = b[0];
      for (RatPoint& v : b) v = v - b0;
      const RatPolygonSet pa{{a, {}}}, pb = negated(RatPolygonSet{{b, {}}});
      Ring minus_b = grid_ring(b, scale);
      for (Point& v : minus_b) v = {-v.x, -v.y};
      const CgalPolygon ca(std::vector<Ring>{grid_ring(a, scale)}), cb(std::vector<Ring>{minus_b});
      SumOptions options;
      options.tight_set = tight;
      std::vector<double> tm, tc;
      for (int k = 0; k < repeat; ++k) {
        consolidate_heap();
        const auto t0 = std::chrono::steady_clock::now();
        auto r = minkowski_sum(pa, pb, options);
        tm.push_back(ms_since(t0));
        consolidate_heap();
        tc.push_back(cgal_minkowski_sum(ca, cb, CgalMethod::ReducedConvolution, false).ms);
        if (!r) return 1;
      }
      const CgalSum check = cgal_minkowski_sum(ca, cb, CgalMethod::ReducedConvolution);
      row.equal += check.ok && compare_regions(region_of(scaled(nfp.polygons, scale)), check.region).equal();
      const double m = test::median(tm), c = test::median(tc);
      row.ratios.push_back(c / m);
      row.msum_total += m;
      row.cgal_total += c;
      ++row.pairs;
    }
    for (unsigned threads : {1u, 2u}) {
      std::vector<double> t;
      for (int k = 0; k < repeat; ++k) {
        NfpOptions options;
        options.threads = threads;
        const auto t0 = std::chrono::steady_clock::now();
        auto again = no_fit_polygons(instance.value(), options);
        t.push_back(ms_since(t0));
        if (!again) return 1;
      }
      (threads == 1 ? row.set_1 : row.set_2) = test::median(t);
    }
    rows.push_back(std::move(row));
  }
  std::cout << "Per pair: median of " << repeat << " interleaved repeats; ratio = CGAL reduced convolution / msum ("
            << (tight ? "with" : "without") << " the tight set).\n\n"
            << "| instance | pairs | equal to CGAL | ratio median | ratio p10 | ratio min | ratio max | msum sum of pairs ms | CGAL sum of pairs ms | whole set, 1 thread ms | whole set, 2 threads ms | sums in the set |\n"
            << "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n";
  for (Row& r : rows) {
    std::sort(r.ratios.begin(), r.ratios.end());
    const double p10 = r.ratios[r.ratios.size() / 10];
    std::cout << "| " << r.name << " | " << r.pairs << " | " << r.equal << " | " << fmt(test::median(r.ratios)) << "x | " << fmt(p10)
              << "x | " << fmt(r.ratios.front()) << "x | " << fmt(r.ratios.back()) << "x | " << fmt(r.msum_total) << " | "
              << fmt(r.cgal_total) << " | " << fmt(r.set_1) << " | " << fmt(r.set_2) << " | " << r.sums << " |\n";
  }
  return 0;
}
