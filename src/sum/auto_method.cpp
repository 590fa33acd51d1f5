// SPDX-License-Identifier: Apache-2.0
// `--method auto`: reduced convolution unless its arrangement is predicted to cost more than a
// small-side angle-bisector or Hertel-Mehlhorn decomposition (a cost model fitted on bench/auto_corpus.py).
#include <algorithm>
#include <cmath>

#include "decompose/finish.hpp"
#include "sum/convolution.hpp"
#include "sum/pipeline.hpp"

namespace msum::detail {
namespace {

// Crossings among the segments, estimated from a sample: every stride-th segment is tested
// against all others in doubles (an estimate that only picks a method; every method is exact).
double estimated_crossings(const std::vector<WeightedSegment>& s) {
  constexpr std::size_t kSample = 64;
  const std::size_t k = s.size();
  if (k < 2) return 0;
  const std::size_t stride = std::max<std::size_t>(1, k / kSample);
  auto side = [](double ax, double ay, double bx, double by, double cx, double cy) {
    const double d = (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
    return d > 0 ? 1 : (d < 0 ? -1 : 0);
  };
  std::size_t sampled = 0, hits = 0;
  for (std::size_t i = 0; i < k; i += stride) {
    ++sampled;
    const double ax = s[i].source.fx(), ay = s[i].source.fy(), bx = s[i].target.fx(), by = s[i].target.fy();
    const double x0 = std::min(ax, bx), x1 = std::max(ax, bx), y0 = std::min(ay, by), y1 = std::max(ay, by);
    for (std::size_t j = 0; j < k; ++j) {
      const double cx = s[j].source.fx(), cy = s[j].source.fy(), dx = s[j].target.fx(), dy = s[j].target.fy();
      if (std::max(cx, dx) < x0 || std::min(cx, dx) > x1 || std::max(cy, dy) < y0 || std::min(cy, dy) > y1) continue;
      // Proper crossings only: segments that share an end are the convolution's chains.
      if (side(ax, ay, bx, by, cx, cy) * side(ax, ay, bx, by, dx, dy) < 0 &&
          side(cx, cy, dx, dy, ax, ay) * side(cx, cy, dx, dy, bx, by) < 0) {
        ++hits;
      }
    }
  }
  return static_cast<double>(k) * static_cast<double>(hits) / static_cast<double>(sampled) / 2;
}

// Reflex vertices and rings of a set (rings read with the interior on the left).
struct Shape {
  std::size_t vertices = 0, reflex = 0, holes = 0;
};
Shape shape_of(const PolygonSet& set) {
  Shape out;
  for (const PolygonWithHoles& poly : set.polygons()) {
    out.vertices += poly.vertex_count();
    out.reflex += decompose_detail::reflex_vertex_count(poly);
    out.holes += poly.holes().size();
  }
  return out;
}

}  // namespace

AutoChoice choose_method(const PolygonSet& p, const PolygonSet& q) {
  AutoChoice c;
  // Convex + convex: one convex sum, O(m + n), no arrangement at all.
  auto convex = [](const PolygonSet& s) {
    return s.polygons().size() == 1 && !s.polygons()[0].has_holes() && s.polygons()[0].outer().is_convex();
  };
  if (convex(p) && convex(q)) {
    c.method = SumMethod::Decomposition;
    c.decomposition = DecompositionMethod::None;
    return c;
  }
  c.segments = convolution_segments(p, q, ConvolutionKind::Reduced);
  const double k = static_cast<double>(c.segments.size());
  // Below this many segments the reduced convolution is cheap whatever its crossings.
  constexpr std::size_t kFewSegments = 1000;
  if (c.segments.size() < kFewSegments) return c;
  c.crossings = estimated_crossings(c.segments);
  // Costs in microseconds, fitted on bench/auto_corpus.py (docs/benchmarks.md, "auto"): the
  // arrangement costs ~0.6 per segment and ~2.2 per crossing; the small-side decomposition
  // ~0.12 n^2 per operand, and its union ~1.6 per edge of the convex sums, with about 0.7 r + 1 + h
  // pieces per set (r reflex vertices, h holes; small-side chords often resolve two reflex
  // vertices). Hertel-Mehlhorn on the swept triangulation costs ~6 n per operand and gives about
  // 1.1 r + 1 pieces (msum_decompose_bench's borders, docs/benchmarks.md, issue 8 item 6): on
  // large operands the small side's quadratic decomposition would dominate the sum, so the
  // cheaper of the two decompositions (with its union) is the one compared.
  const Shape sp = shape_of(p), sq = shape_of(q);
  const double m = static_cast<double>(sp.vertices), n = static_cast<double>(sq.vertices);
  auto union_cost = [&](double pp, double pq) { return 1.6 * (pq * (m + 2 * pp) + pp * (n + 2 * pq)); };
  auto small_side = [](const Shape& s) { return 0.7 * static_cast<double>(s.reflex) + 1 + static_cast<double>(s.holes); };
  auto hertel_mehlhorn = [](const Shape& s) { return 1.1 * static_cast<double>(s.reflex) + 1; };
  const double by_small_side = 0.12 * (m * m + n * n) + union_cost(small_side(sp), small_side(sq));
  const double by_hertel_mehlhorn = 6 * (m + n) + union_cost(hertel_mehlhorn(sp), hertel_mehlhorn(sq));
  c.convolution_cost = 0.6 * k + 2.2 * c.crossings;
  c.decomposition_cost = std::min(by_small_side, by_hertel_mehlhorn);
  if (by_hertel_mehlhorn < by_small_side) c.decomposition = DecompositionMethod::HertelMehlhorn;
  if (c.convolution_cost > c.decomposition_cost) {
    c.method = SumMethod::Decomposition;
    c.segments = {};
  }
  return c;
}

}  // namespace msum::detail
