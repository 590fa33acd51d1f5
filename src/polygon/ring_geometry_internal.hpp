// SPDX-License-Identifier: Apache-2.0
// Grid-point helpers shared by validation and point location: segment meeting, edge sweep.
#pragma once

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <string>
#include <vector>

#include "msum/polygon.hpp"

namespace msum::detail {

/// How two closed grid segments [a, b] and [c, d] of positive length meet.
enum class Meet {
  Disjoint,
  Cross,    ///< one common point, interior to both segments
  Touch,    ///< one common point, an endpoint of at least one segment (then `at` is that point)
  Overlap,  ///< collinear with a common part of positive length
};

struct MeetResult {
  Meet kind = Meet::Disjoint;
  Point at;  ///< the common point for Touch
};

/// Exact: four grid orientations (kernel, __int128) and coordinate comparisons. Inputs must be
/// in the exact range (|c| <= kMaxAbsCoord).
MeetResult meet(const Point& a, const Point& b, const Point& c, const Point& d);

/// The same for rational segments (the exact rational validation of the slow path): filtered
/// kernel orientations, exact coordinate comparisons.
struct RatMeetResult {
  Meet kind = Meet::Disjoint;
  RatPoint at;
};
RatMeetResult meet(const RatPoint& a, const RatPoint& b, const RatPoint& c, const RatPoint& d);

/// True when q lies on the ray from p through r (q != p, r != p).
bool on_ray(const Point& p, const Point& r, const Point& q);
bool on_ray(const RatPoint& p, const RatPoint& r, const RatPoint& q);

/// Exact location of a grid point in a simple ring of either orientation (crossing number).
Location locate_point(const Ring& ring, const Point& p);
inline Location locate_point(const RatRing& ring, const RatPoint& p) { return locate(ring, p); }

/// "(x, y)"; rational coordinates exactly, e.g. "(7/2, -3)".
std::string point_text(const Point& p);
std::string point_text(const RatPoint& p);

/// Lexicographic order and equality, for grid and rational points alike.
inline bool point_less(const Point& a, const Point& b) { return a < b; }
inline bool point_less(const RatPoint& a, const RatPoint& b) { return compare_xy(a, b) == Sign::Negative; }
/// Polygon::from_ring's checks on an exact rational ring (no range check: every rational is
/// admissible), then counter-clockwise orientation with vertex 0 kept first.
Result<RatRing> validate_rat_ring(RatRing ring);

/// "i-j" for the edge from vertex i to vertex (i + 1) mod n.
std::string edge_text(std::size_t i, std::size_t n);

/// One edge of one ring, with its bounding box, for the sweep. Grid edges have exact integer
/// boxes; rational edges conservative double boxes (each bound widened past the rounding error
/// of RatPoint::fx, fy), so that every pair of edges that meets has overlapping boxes.
template <class P, class C>
struct BasicSweepEdge {
  int ring = 0;
  std::size_t index = 0;  ///< edge index = index of its first vertex
  P a, b;
  C xmin = 0, xmax = 0, ymin = 0, ymax = 0;
};
using SweepEdge = BasicSweepEdge<Point, Coord>;
using RatSweepEdge = BasicSweepEdge<RatPoint, double>;

inline SweepEdge make_sweep_edge(int ring, std::size_t index, const Point& a, const Point& b) {
  SweepEdge e;
  e.ring = ring;
  e.index = index;
  e.a = a;
  e.b = b;
  e.xmin = std::min(a.x, b.x);
  e.xmax = std::max(a.x, b.x);
  e.ymin = std::min(a.y, b.y);
  e.ymax = std::max(a.y, b.y);
  return e;
}

/// A rational edge with a box that contains it for sure: fx has relative error below 2^-51 in the
/// normal range and absolute error below 2^-1074 under it (kernel.hpp); infinite approximations
/// (coordinates beyond the double range) give infinite bounds.
RatSweepEdge make_sweep_edge(int ring, std::size_t index, const RatPoint& a, const RatPoint& b);

/// Calls visit(e, f) for every pair of edges whose bounding boxes intersect (closed boxes),
/// with e before f in (xmin, ring, index) order. The sweep goes over edges sorted by xmin and
/// keeps an active list of the edges whose x-range still reaches the sweep position: expected
/// O(n log n + k) for k box-overlapping pairs, O(n^2) only when many edges span one x.
/// Stops early and returns false as soon as visit returns false.
template <class Edge, class Visit>
bool sweep_edge_pairs(const std::vector<Edge>& edges, Visit&& visit) {
  std::vector<std::size_t> order(edges.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&](std::size_t i, std::size_t j) {
    const Edge& a = edges[i];
    const Edge& b = edges[j];
    if (a.xmin != b.xmin) return a.xmin < b.xmin;
    if (a.ring != b.ring) return a.ring < b.ring;
    return a.index < b.index;
  });
  std::vector<std::size_t> active;
  for (std::size_t k : order) {
    const Edge& e = edges[k];
    std::size_t kept = 0;
    for (std::size_t f : active) {
      if (edges[f].xmax >= e.xmin) active[kept++] = f;
    }
    active.resize(kept);
    for (std::size_t f : active) {
      const Edge& g = edges[f];
      if (g.ymax < e.ymin || e.ymax < g.ymin) continue;
      if (!visit(g, e)) return false;
    }
    active.push_back(k);
  }
  return true;
}

}  // namespace msum::detail
