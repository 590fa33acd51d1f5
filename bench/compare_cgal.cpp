// SPDX-License-Identifier: Apache-2.0
// msum_compare_cgal: msum against CGAL 5.5 on the same inputs in one run; prints a markdown table.
//
// For each shared pair: msum slab, angle-bisector, small-side angle-bisector, reduced and full
// convolution; CGAL's vertical decomposition, small-side angle-bisector (simple polygons only),
// reduced and full convolution (simple polygons only). Each timing is the sum computation alone
// (parsing and conversion into CGAL's types excluded; decomposition included), the median of K
// repeats interleaved round-robin so that machine noise hits every method alike. Ratios are
// CGAL / msum (> 1: msum faster): slab against vertical, reduced convolution against reduced
// convolution, and msum's fastest method against CGAL's fastest on the pair. The last column
// says whether msum's slab result equals CGAL's reduced convolution exactly (area and canonical
// boundary).
//
// msum `auto` (the default) is timed too and compared with CGAL's fastest method on the pair.
// --pairs FILE adds pairs, one "NAME FILE_A FILE_B" per line (bench/auto_corpus.py --pairs-out
// writes the corpus's pairs so).
//
// Usage: msum_compare_cgal [--repeat K] [--data DIR] [--pairs FILE]
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "msum/io.hpp"
#include "sum/convolution.hpp"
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

SumOptions convolution(SumMethod m) {
  SumOptions o;
  o.method = m;
  return o;
}

/// Milliseconds of one msum sum, or nullopt (with the error printed once by the caller).
std::optional<double> time_msum(const PolygonSet& p, const PolygonSet& q, const SumOptions& o,
                                std::vector<RatPolygonWithHoles>* out, std::string* error, std::string* ran = nullptr) {
  const auto t0 = std::chrono::steady_clock::now();
  Result<SumResult> r = minkowski_sum(p, q, o);
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  if (!r) {
    *error = r.error().describe();
    return std::nullopt;
  }
  if (out != nullptr) *out = r.value().polygons;
  if (ran != nullptr) {
    const SumStats& s = r.value().stats;
    *ran = s.method_run == SumMethod::Decomposition ? std::string(to_string(s.decomposition_p_run))
                                                    : std::string(to_string(s.method_run));
  }
  return ms;
}

/// CGAL's timing run in a child process: CGAL 5.5 crashes (SIGSEGV in Union_of_segment_cycles_2,
/// its full convolution) on some pairs, e.g. Austria + Slovenia; the table then says so.
CgalSum isolated_cgal_sum(const CgalPolygon& p, const CgalPolygon& q, CgalMethod m) {
  int fds[2];
  if (pipe(fds) != 0) return cgal_minkowski_sum(p, q, m, /*convert=*/false);
  const pid_t child = fork();
  if (child == 0) {
    close(fds[0]);
    const CgalSum s = cgal_minkowski_sum(p, q, m, /*convert=*/false);
    const double msg[2] = {s.ok ? 1.0 : 0.0, s.ms};
    (void)!write(fds[1], msg, sizeof msg);
    _exit(0);
  }
  close(fds[1]);
  double msg[2] = {0, 0};
  const bool got = read(fds[0], msg, sizeof msg) == static_cast<ssize_t>(sizeof msg);
  close(fds[0]);
  int status = 0;
  waitpid(child, &status, 0);
  CgalSum out;
  if (got && msg[0] == 1.0) {
    out.ok = true;
    out.ms = msg[1];
  } else if (WIFSIGNALED(status)) {
    out.error = "crashed (signal " + std::to_string(WTERMSIG(status)) + ")";
  } else {
    out.error = "failed";
  }
  return out;
}

/// The segment-sort floor: generating the reduced convolution's segments and sorting them by
/// their lexicographically smaller ends, what any convolution-based sum must do at least.
double segment_floor_ms(const PolygonSet& p, const PolygonSet& q) {
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<WeightedSegment> s = detail::convolution_segments(p, q, detail::ConvolutionKind::Reduced);
  auto low = [](const WeightedSegment& w) -> const RatPoint& {
    return compare_xy(w.source, w.target) == Sign::Negative ? w.source : w.target;
  };
  std::sort(s.begin(), s.end(), [&](const WeightedSegment& a, const WeightedSegment& b) {
    return compare_xy(low(a), low(b)) == Sign::Negative;
  });
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, v < 10 ? "%.2f" : "%.1f", v);
  return buf;
}

std::string cell(const std::vector<double>& v) { return v.empty() ? "—" : fmt(median(v)); }
std::string cell(const std::vector<double>& v, const std::string& error) {
  if (v.empty() && error.rfind("crashed", 0) == 0) return "**" + error + "**";
  return cell(v);
}
std::string ratio(const std::vector<double>& cgal, const std::vector<double>& mine) {
  if (cgal.empty() || mine.empty() || median(mine) <= 0) return "—";
  return fmt(median(cgal) / median(mine)) + "×";
}

}  // namespace

int main(int argc, char** argv) {
  int repeat = 5;
  std::string pairs_file;  // more pairs, one "NAME FILE_A FILE_B" per line
  std::string data = std::string(MSUM_TEST_DATA) + "/cgal/";
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--repeat") == 0 && i + 1 < argc) {
      repeat = std::max(1, std::atoi(argv[++i]));
    } else if (std::strcmp(argv[i], "--data") == 0 && i + 1 < argc) {
      data = std::string(argv[++i]) + "/";
    } else if (std::strcmp(argv[i], "--pairs") == 0 && i + 1 < argc) {
      pairs_file = argv[++i];
    } else {
      std::cerr << "usage: msum_compare_cgal [--repeat K] [--data DIR] [--pairs FILE]\n";
      return 2;
    }
  }
  struct Pair {
    std::string name, p, q;
  };
  std::vector<Pair> pairs;
  for (const char* f : {"chain", "comb", "fork", "knife", "random", "random2"})
    pairs.push_back({std::string("bench/") + f, data + "bench/" + f + ".dat:1", data + "bench/" + f + ".dat:2"});
  const std::vector<std::pair<std::string, std::string>> test_pairs = {
      {"comb_part1", "comb_part2"}, {"fork_part1", "fork_part2"}, {"knife_part1", "knife_part2"},
      {"random_part1", "random_part2"}, {"star_50_1", "star_50_2"}, {"pwh1", "pwh1"},
      {"pwh2", "pwh2"}, {"pwh1", "pwh2"}, {"pwh3", "pwh1"}, {"pwh3", "pwh2"}};
  for (const auto& [a, b] : test_pairs) pairs.push_back({a + "+" + b, data + "test/" + a + ".dat", data + "test/" + b + ".dat"});
  if (!pairs_file.empty()) {
    std::ifstream in(pairs_file);
    if (!in) {
      std::cerr << "cannot read " << pairs_file << "\n";
      return 2;
    }
    for (Pair pr; in >> pr.name >> pr.p >> pr.q;) pairs.push_back(pr);
  }

  struct MsumColumn {
    const char* name;
    SumOptions options;
  };
  std::vector<MsumColumn> msum_columns = {{"auto", SumOptions{}},
                                          {"slab", decomposition(DecompositionMethod::Slab)},
                                          {"AB", decomposition(DecompositionMethod::AngleBisector)},
                                          {"small-side AB", decomposition(DecompositionMethod::SmallSideAngleBisector)},
                                          {"reduced conv.", convolution(SumMethod::ReducedConvolution)},
                                          {"full conv.", convolution(SumMethod::FullConvolution)}};
  const std::vector<std::pair<const char*, CgalMethod>> cgal_columns = {
      {"vertical", CgalMethod::VerticalDecomposition},
      {"SSAB", CgalMethod::SmallSideAngleBisector},
      {"reduced conv.", CgalMethod::ReducedConvolution},
      {"full conv.", CgalMethod::FullConvolution}};
  std::cout << "Median of " << repeat << " runs, milliseconds; ratio = CGAL / msum (> 1: msum faster).\n\n";
  std::cout << "| pair | vertices |";
  for (const MsumColumn& c : msum_columns) std::cout << " msum " << c.name << " |";
  for (const auto& c : cgal_columns) std::cout << " CGAL " << c.first << " |";
  std::cout << " msum ran | ratio slab/vertical | ratio RC/RC | msum best | CGAL best | ratio best/best | ratio auto/CGAL best | RC segment floor | auto / floor | msum = CGAL |\n";
  std::cout << "|---|---:|";
  for (std::size_t k = 0; k < msum_columns.size() + cgal_columns.size() + 9; ++k) std::cout << "---:|";
  std::cout << ":---:|\n";
  for (const Pair& pr : pairs) {
    PolygonSet q;
    const std::optional<PolygonSet> p = read_pair(pr.p, pr.q, &q);
    if (!p || p->polygons().size() != 1 || q.polygons().size() != 1) {
      std::cout << "| " << pr.name << " | could not read |\n";
      continue;
    }
    const CgalPolygon cp(p->polygons()[0]), cq(q.polygons()[0]);
    const bool holes = cp.has_holes() || cq.has_holes();
    std::vector<std::vector<double>> mine(msum_columns.size()), theirs(cgal_columns.size());
    std::vector<std::string> mine_err(msum_columns.size()), cgal_err(cgal_columns.size());
    std::vector<RatPolygonWithHoles> slab_out;
    std::string auto_ran = "—";
    std::vector<double> floor;
    // Round-robin: every method once per round, so that machine noise hits all of them alike.
    // Each round starts at the next msum method: the first run after CGAL's pays for touching
    // memory again (measured: up to 2.5x on knife), and the median then ignores it.
    for (int k = 0; k < repeat; ++k) {
      for (std::size_t i = 0; i < msum_columns.size(); ++i) {
        const std::size_t c = (i + static_cast<std::size_t>(k)) % msum_columns.size();
        if (!mine_err[c].empty()) continue;
        std::vector<RatPolygonWithHoles>* out = k == 0 && c == 1 ? &slab_out : nullptr;
        if (auto ms = time_msum(*p, q, msum_columns[c].options, out, &mine_err[c], c == 0 ? &auto_ran : nullptr))
          mine[c].push_back(*ms);
      }
      floor.push_back(segment_floor_ms(*p, q));
      for (std::size_t c = 0; c < cgal_columns.size(); ++c) {
        if (!cgal_accepts(cgal_columns[c].second, holes) || !cgal_err[c].empty()) continue;
        const CgalSum s = isolated_cgal_sum(cp, cq, cgal_columns[c].second);
        if (s.ok) theirs[c].push_back(s.ms);
        else cgal_err[c] = s.error;
      }
    }
    std::string same = "—";
    if (!slab_out.empty()) {
      const CgalSum ref = cgal_minkowski_sum(cp, cq, CgalMethod::ReducedConvolution);
      if (ref.ok) same = compare_regions(region_of(slab_out), ref.region).equal() ? "yes" : "**no**";
    }
    auto best = [](const std::vector<std::vector<double>>& columns) {
      std::vector<double> b;
      for (const std::vector<double>& v : columns) {
        if (!v.empty() && (b.empty() || median(v) < median(b))) b = v;
      }
      return b;
    };
    const std::vector<double> mine_best = best(std::vector<std::vector<double>>(mine.begin() + 1, mine.end())), cgal_best = best(theirs);
    std::cout << "| " << pr.name << " | " << (p->vertex_count() + q.vertex_count()) << " |";
    for (const std::vector<double>& v : mine) std::cout << " " << cell(v) << " |";
    for (std::size_t c = 0; c < theirs.size(); ++c) std::cout << " " << cell(theirs[c], cgal_err[c]) << " |";
    std::cout << " " << auto_ran << " | " << ratio(theirs[0], mine[1]) << " | " << ratio(theirs[2], mine[4]) << " | "
              << cell(mine_best) << " | " << cell(cgal_best) << " | " << ratio(cgal_best, mine_best) << " | "
              << ratio(cgal_best, mine[0]) << " | " << cell(floor) << " | " << ratio(mine[0], floor) << " | " << same
              << " |\n";
    for (std::size_t c = 0; c < msum_columns.size(); ++c) {
      if (!mine_err[c].empty()) std::cerr << pr.name << ": msum " << msum_columns[c].name << ": " << mine_err[c] << "\n";
    }
    for (std::size_t c = 0; c < cgal_columns.size(); ++c) {
      if (!cgal_err[c].empty()) std::cerr << pr.name << ": CGAL " << cgal_columns[c].first << ": " << cgal_err[c] << "\n";
    }
    std::cout.flush();
  }
  std::cout << "\nCGAL exact number type: " << cgal_exact_type_name() << "; built with CGAL_NDEBUG.\n";
  return 0;
}
