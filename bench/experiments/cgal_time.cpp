// SPDX-License-Identifier: Apache-2.0
// msum_experiments_cgal: times one of CGAL 5.5's Minkowski sum methods on two polygon files and prints one JSON line.
//
// Usage: msum_experiments_cgal A B METHOD [REPEAT]
//   METHOD: cgal-reduced-convolution, cgal-full-convolution, cgal-vertical, cgal-triangulation,
//   cgal-ssab, cgal-hertel-mehlhorn (tests/oracle/cgal_bridge.hpp). The inputs are read and put on
//   one grid as msum bench does; the time is minkowski_sum_2 alone, the median of REPEAT runs
//   (default 5). Built only with MSUM_CGAL_ORACLE; never linked into msum.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

#include "msum/io.hpp"
#include "oracle/cgal_bridge.hpp"
#include "support/median.hpp"

namespace {

using namespace msum;

int fail(const std::string& message, int code) {
  std::cerr << "msum_experiments_cgal: " << message << "\n";
  return code;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 4 || argc > 5) return fail("usage: msum_experiments_cgal A B METHOD [REPEAT]", 2);
  const std::string method_name = argv[3];
  const int repeat = argc == 5 ? std::max(1, std::atoi(argv[4])) : 5;
  oracle::CgalMethod method{};
  bool known = false;
  for (oracle::CgalMethod m : oracle::all_cgal_methods()) {
    if (method_name == oracle::to_string(m)) {
      method = m;
      known = true;
    }
  }
  if (!known) return fail("unknown method '" + method_name + "'", 2);
  Result<ParsedInput> a = parse_polygon_file(argv[1]);
  if (!a) return fail(a.error().describe(), 3);
  Result<ParsedInput> b = parse_polygon_file(argv[2]);
  if (!b) return fail(b.error().describe(), 3);
  Result<GridMapping> grid = choose_grid({&a.value(), &b.value()}, GridOptions{});
  if (!grid) return fail(grid.error().describe(), 3);
  Result<PolygonSet> p = to_polygon_set(a.value(), grid.value());
  Result<PolygonSet> q = to_polygon_set(b.value(), grid.value());
  if (!p) return fail(p.error().describe(), 3);
  if (!q) return fail(q.error().describe(), 3);
  if (p.value().polygons().size() != 1 || q.value().polygons().size() != 1)
    return fail("CGAL's Minkowski_sum_2 takes one polygon (with holes) per operand", 3);
  const oracle::CgalPolygon cp(p.value().polygons()[0]), cq(q.value().polygons()[0]);
  std::vector<double> ms;
  oracle::CgalSum last;
  for (int k = 0; k < repeat; ++k) {
    last = oracle::cgal_minkowski_sum(cp, cq, method, /*convert=*/false);
    if (!last.ok) return fail(last.error, 70);
    ms.push_back(last.ms);
  }
  std::printf("{\"method\":\"%s\",\"repeat\":%d,\"ms_median\":%.6f,\"ms_min\":%.6f,\"output_vertices\":%zu,\"holes\":%zu}\n",
              method_name.c_str(), repeat, test::median(ms), *std::min_element(ms.begin(), ms.end()), last.vertices,
              last.holes);
  return 0;
}
