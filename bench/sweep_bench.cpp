// SPDX-License-Identifier: Apache-2.0
// Google Benchmark suite: BM_SweepPairs/<method>/<family>/<n> — intersecting_pairs against a bounding-box scan.
//
// Methods: "sweep" is detail::intersecting_pairs (Bentley–Ottmann, O((n + k) log n)); "boxscan"
// is the baseline written here: sort the segments by the left end of their (widened double)
// bounding box, test every later segment whose box starts before this box ends and overlaps it
// in y with segments_intersect, then sort the pairs by counting sort (the sweep's output is
// sorted the same way). It costs O(n log n + B) for B pairs of x-overlapping boxes: O(n^2) on
// long segments.
// Families (integer coordinates, k = reported pairs):
//   parallel  n long nearly parallel segments (0, 1000 i)-(10^6, 1000 i + 999): k = 0, B = n^2 / 2;
//   fan       n spikes from one centre, evenly spread directions: k = n^2 / 2;
//   short     n random segments of length about 2 * 10^6 / sqrt(n) in [0, 10^6]^2: k about n;
//   grid      n / 2 horizontal and n / 2 vertical long segments: k = n^2 / 4;
//   radial    the edges of two star-shaped polygons of n / 2 vertices each at random angles and radii
//             in [10^5, 10^6] (as the Boolean benchmark's random families): long, nearly radial
//             edges whose boxes overlap often but which rarely meet (k about 2n).
// Sizes 1000, 4000, 16000, every run registered (the longest, the sweep on the 16000 grid, takes
// about 20 s; the 16000 fan reports 1.3e8 pairs, 1 GB of output, and needs about 3 GB).
// Counters: pairs (k), and the kernel's filtered / exact predicate and construction counts per run.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "arrangement/sweep_pairs.hpp"
#include "msum/kernel.hpp"

namespace {

using namespace msum;
using detail::SweepSegment;
using Pairs = std::vector<std::pair<std::uint32_t, std::uint32_t>>;

struct Input {
  std::vector<RatPoint> points;
  std::vector<SweepSegment> segments;
  void add(Coord x0, Coord y0, Coord x1, Coord y1) {
    const auto i = static_cast<std::uint32_t>(points.size());
    points.emplace_back(Point{x0, y0});
    points.emplace_back(Point{x1, y1});
    segments.push_back({i, i + 1});
  }
};

Input parallel(int n) {
  Input in;
  for (Coord i = 0; i < n; ++i) in.add(0, 1000 * i, 1'000'000, 1000 * i + 999);
  return in;
}

Input fan(int n) {
  // Spike ends on a circle of radius 10^6 (rounded): distinct directions for n <= 16000.
  Input in;
  const double two_pi = 6.283185307179586;
  for (int i = 0; i < n; ++i) {
    const double t = two_pi * i / n;
    in.add(0, 0, std::llround(1e6 * std::cos(t)), std::llround(1e6 * std::sin(t)));
  }
  return in;
}

Input short_segments(int n) {
  std::mt19937_64 rng(20261217 + static_cast<std::uint64_t>(n));
  const Coord r = static_cast<Coord>(1e6 / std::sqrt(static_cast<double>(n)));
  auto uniform = [&rng](Coord lo, Coord hi) { return lo + static_cast<Coord>(rng() % static_cast<std::uint64_t>(hi - lo + 1)); };
  Input in;
  for (int i = 0; i < n; ++i) {
    const Coord x = uniform(0, 1'000'000), y = uniform(0, 1'000'000);
    Coord dx = uniform(-r, r), dy = uniform(-r, r);
    if (dx == 0 && dy == 0) dx = 1;
    in.add(x, y, x + dx, y + dy);
  }
  return in;
}

Input grid(int n) {
  Input in;
  const Coord m = n / 2, side = 2 * m + 1;
  for (Coord i = 0; i < m; ++i) in.add(0, 2 * i + 1, side, 2 * i + 1);
  for (Coord i = 0; i < m; ++i) in.add(2 * i + 1, 0, 2 * i + 1, side);
  return in;
}

Input radial(int n) {
  std::mt19937_64 rng(20261222 + static_cast<std::uint64_t>(n));
  Input in;
  const double two_pi = 6.283185307179586;
  for (int polygon = 0; polygon < 2; ++polygon) {
    std::vector<double> angles(static_cast<std::size_t>(n / 2));
    for (double& a : angles) a = two_pi * static_cast<double>(rng() % 1'000'000'007) / 1'000'000'007.0;
    std::sort(angles.begin(), angles.end());
    std::vector<Point> ring;
    for (double a : angles) {
      const double r = 1e5 + static_cast<double>(rng() % 900'001);
      ring.push_back({std::llround(r * std::cos(a)), std::llround(r * std::sin(a))});
    }
    for (std::size_t i = 0; i < ring.size(); ++i) {
      const Point &p = ring[i], &q = ring[(i + 1) % ring.size()];
      if (p != q) in.add(p.x, p.y, q.x, q.y);
    }
  }
  return in;
}

// The box-scan baseline (see the file comment).
double down(double v) { return v - std::fabs(v) * 0x1p-49 - 0x1p-1000; }
double up(double v) { return v + std::fabs(v) * 0x1p-49 + 0x1p-1000; }

// Two stable counting-sort passes (by second, then first index): O(k + n), like the sweep's.
void sort_pairs(Pairs& pairs, std::uint32_t n) {
  Pairs buffer(pairs.size());
  std::vector<std::size_t> start;
  auto pass = [&](const Pairs& from, Pairs& to, bool by_first) {
    start.assign(std::size_t{n} + 1, 0);
    for (const auto& q : from) ++start[(by_first ? q.first : q.second) + 1];
    for (std::size_t i = 1; i < start.size(); ++i) start[i] += start[i - 1];
    for (const auto& q : from) to[start[by_first ? q.first : q.second]++] = q;
  };
  pass(pairs, buffer, false);
  pass(buffer, pairs, true);
}

Pairs box_scan(const Input& in) {
  struct Box {
    double xlo, xhi, ylo, yhi;
    std::uint32_t seg;
  };
  std::vector<Box> boxes;
  boxes.reserve(in.segments.size());
  for (std::uint32_t s = 0; s < in.segments.size(); ++s) {
    const RatPoint &p = in.points[in.segments[s].a], &q = in.points[in.segments[s].b];
    boxes.push_back({down(std::min(p.fx(), q.fx())), up(std::max(p.fx(), q.fx())), down(std::min(p.fy(), q.fy())),
                     up(std::max(p.fy(), q.fy())), s});
  }
  std::sort(boxes.begin(), boxes.end(), [](const Box& a, const Box& b) { return a.xlo < b.xlo; });
  Pairs out;
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    const Box& bi = boxes[i];
    const RatPoint &a = in.points[in.segments[bi.seg].a], &b = in.points[in.segments[bi.seg].b];
    for (std::size_t j = i + 1; j < boxes.size() && boxes[j].xlo <= bi.xhi; ++j) {
      const Box& bj = boxes[j];
      if (bj.ylo > bi.yhi || bj.yhi < bi.ylo) continue;
      const RatPoint &c = in.points[in.segments[bj.seg].a], &d = in.points[in.segments[bj.seg].b];
      if (segments_intersect(a, b, c, d)) out.emplace_back(std::min(bi.seg, bj.seg), std::max(bi.seg, bj.seg));
    }
  }
  sort_pairs(out, static_cast<std::uint32_t>(in.segments.size()));
  return out;
}

void run(benchmark::State& state, std::shared_ptr<const Input> in, bool use_sweep) {
  std::size_t pairs = 0;
  KernelCounters c;
  const CounterScope counting(&c);
  std::uint64_t runs = 0;
  for (auto _ : state) {
    Pairs p = use_sweep ? detail::intersecting_pairs(in->points, in->segments) : box_scan(*in);
    pairs = p.size();
    benchmark::DoNotOptimize(p.data());
    ++runs;
  }
  const auto per_run = [runs](std::uint64_t v) { return static_cast<double>(v) / static_cast<double>(runs); };
  state.counters["pairs"] = static_cast<double>(pairs);
  state.counters["filtered"] = per_run(c.filtered);
  state.counters["exact"] = per_run(c.exact);
  state.counters["constructions"] = per_run(c.constructions);
}

void register_all() {
  struct Family {
    const char* name;
    Input (*make)(int);
  };
  const Family families[] = {{"parallel", parallel}, {"fan", fan}, {"short", short_segments}, {"grid", grid}, {"radial", radial}};
  for (const Family& f : families) {
    for (int n : {1000, 4000, 16000}) {
      auto in = std::make_shared<const Input>(f.make(n));
      for (bool use_sweep : {true, false}) {
        const std::string name = std::string("BM_SweepPairs/") + (use_sweep ? "sweep/" : "boxscan/") + f.name + "/" +
                                 std::to_string(n);
        benchmark::RegisterBenchmark(name.c_str(), run, in, use_sweep)->Unit(benchmark::kMillisecond);
      }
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
