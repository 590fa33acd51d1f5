// SPDX-License-Identifier: Apache-2.0
// The convolution segments of two polygon sets (Guibas, Ramshaw & Stolfi 1983; Behar & Lien 2011).
#include "sum/convolution.hpp"

#include <algorithm>

#include "kernel/budget_tick.hpp"

namespace msum::detail {
namespace {

// Directions are differences of input points (|d| <= 2^32): cross products need __int128.
Int128 cross(Point a, Point b) { return Int128{a.x} * b.y - Int128{a.y} * b.x; }

// 0 for angles in [0, pi), 1 for [pi, 2 pi).
int half(Point d) { return d.y < 0 || (d.y == 0 && d.x < 0) ? 1 : 0; }

// Strict order of directions by angle in [0, 2 pi) from the positive x axis.
bool angle_less(Point a, Point b) {
  const int ha = half(a), hb = half(b);
  if (ha != hb) return ha < hb;
  return cross(a, b) > 0;
}

struct Edge {
  Point from, to, dir;
};
struct Corner {
  Point at, in, out;  // the vertex and the directions of its incoming and outgoing edges
  Int128 turn;        // cross(in, out): > 0 convex, < 0 reflex
};

// Every edge and every corner that turns (straight vertices are skipped) of the set's rings,
// each ring read with the set's interior on its left.
void collect(const PolygonSet& set, std::vector<Edge>& edges, std::vector<Corner>& corners) {
  auto ring = [&](const Ring& r) {
    const std::size_t n = r.size();
    for (std::size_t i = 0; i < n; ++i) {
      const Point& prev = r[(i + n - 1) % n];
      const Point& v = r[i];
      const Point& next = r[(i + 1) % n];
      edges.push_back({v, next, next - v});
      const Point in = v - prev, out = next - v;
      const Int128 turn = cross(in, out);
      if (turn != 0) corners.push_back({v, in, out, turn});
    }
  };
  for (const PolygonWithHoles& poly : set.polygons()) {
    ring(poly.outer().vertices());
    for (const Polygon& h : poly.holes()) ring(h.vertices());
  }
}

// The edges sorted by direction, with the same order on a plain array of directions for
// binary search.
void sort_by_angle(std::vector<Edge>& edges) {
  std::sort(edges.begin(), edges.end(), [](const Edge& a, const Edge& b) { return angle_less(a.dir, b.dir); });
}

// First index whose direction is not before d (after_equal = false) or is after d (true).
std::size_t bound(const std::vector<Edge>& sorted, Point d, bool after_equal) {
  auto it = after_equal ? std::upper_bound(sorted.begin(), sorted.end(), d,
                                           [](Point x, const Edge& e) { return angle_less(x, e.dir); })
                        : std::lower_bound(sorted.begin(), sorted.end(), d,
                                           [](const Edge& e, Point x) { return angle_less(e.dir, x); });
  return static_cast<std::size_t>(it - sorted.begin());
}

// Adds corner + e for every edge e of `sorted` whose direction lies in the counter-clockwise
// range from `lo` to `hi` (less than pi wide), half-open as `open_at_lo` says: [lo, hi) when
// false, (lo, hi] when true.
void add_range(const std::vector<Edge>& sorted, Point at, Point lo, Point hi, bool open_at_lo, int weight,
               std::vector<WeightedSegment>& out) {
  const std::size_t i0 = bound(sorted, lo, open_at_lo), i1 = bound(sorted, hi, open_at_lo);
  auto emit = [&](std::size_t i) {
    budget_tick();
    const Edge& e = sorted[i];
    out.push_back({RatPoint(at + e.from), RatPoint(at + e.to), weight, 0});
  };
  if (!angle_less(hi, lo)) {  // no wrap through angle 0
    for (std::size_t i = i0; i < i1; ++i) emit(i);
  } else {
    for (std::size_t i = i0; i < sorted.size(); ++i) emit(i);
    for (std::size_t i = 0; i < i1; ++i) emit(i);
  }
}

}  // namespace

std::vector<WeightedSegment> convolution_segments(const PolygonSet& p, const PolygonSet& q, ConvolutionKind kind) {
  std::vector<Edge> ep, eq;
  std::vector<Corner> cp, cq;
  collect(p, ep, cp);
  collect(q, eq, cq);
  sort_by_angle(ep);
  sort_by_angle(eq);
  std::vector<WeightedSegment> out;
  // Q's directions count as turned by +epsilon: at a corner of P an edge of Q parallel to the
  // incoming edge is swept, one parallel to the outgoing edge is not; at a corner of Q the reverse.
  // A left turn sweeps counter-clockwise from `in` to `out` (weight +1), a right turn clockwise,
  // i.e. counter-clockwise from `out` to `in` (weight -1: the segment is traversed backwards).
  for (const Corner& c : cp) {
    if (c.turn > 0) {
      add_range(eq, c.at, c.in, c.out, false, +1, out);
    } else if (kind == ConvolutionKind::Full) {
      add_range(eq, c.at, c.out, c.in, false, -1, out);
    }
  }
  for (const Corner& c : cq) {
    if (c.turn > 0) {
      add_range(ep, c.at, c.in, c.out, true, +1, out);
    } else if (kind == ConvolutionKind::Full) {
      add_range(ep, c.at, c.out, c.in, true, -1, out);
    }
  }
  return out;
}

}  // namespace msum::detail
