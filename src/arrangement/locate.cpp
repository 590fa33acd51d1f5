// SPDX-License-Identifier: Apache-2.0
// Planar map queries: ray shooting, exact point location, certified interior points of faces.
#include <algorithm>
#include <cmath>
#include <numeric>

#include "arrangement/planar_map_internal.hpp"
#include "msum/error.hpp"
#include "msum/kernel_metrics.hpp"

namespace msum {

namespace detail {

namespace {

// RatPoint approximations are within 2^-51 relative of the exact value (2^-49 leaves room).
double down(double v) { return v - std::fabs(v) * 0x1p-49 - 0x1p-1000; }
double up(double v) { return v + std::fabs(v) * 0x1p-49 + 0x1p-1000; }

struct RayEdge {
  std::uint32_t lo, hi;  // vertex indices, lo below hi
  std::uint32_t down;    // halfedge hi -> lo
  double xlo, xhi;       // x range, widened
};

// True when edge a is hit before edge b by the ray west from p (its crossing is further east),
// both crossing the ray west of p.
bool nearer(const std::vector<RatPoint>& v, const RayEdge& a, const RayEdge& b, const RatPoint& p) {
  if (a.xlo > b.xhi) return true;
  if (a.xhi < b.xlo) return false;
  const Sign s = compare_x_at_y(v[a.lo], v[a.hi], v[b.lo], v[b.hi], p);
  if (s != Sign::Zero) return s == Sign::Positive;
  // They meet at height p.y, at their common lower end: compare just above it.
  MSUM_CHECK(a.lo == b.lo);
  return orientation(v[a.lo], v[b.hi], v[a.hi]) == Sign::Negative;
}

}  // namespace

bool yx_less(const RatPoint& a, const RatPoint& b) {
  const Sign s = compare_y(a, b);
  return s != Sign::Zero ? s == Sign::Negative : compare_x(a, b) == Sign::Negative;
}

std::vector<std::uint32_t> shoot_west(const PlanarMap& map, const std::vector<RatPoint>& origins,
                                      std::vector<std::uint32_t>* on_edge) {
  const std::vector<RatPoint>& v = map.vertices();
  const auto& he = map.halfedges();
  // Only edges whose height range (widened past the approximation error) holds some origin's
  // height can ever be hit: the others are left out before the exact work (a map with a few
  // holes shoots a few rays, and most of its edges span none of their heights).
  std::vector<double> heights(origins.size());
  for (std::size_t k = 0; k < origins.size(); ++k) heights[k] = origins[k].fy();
  std::sort(heights.begin(), heights.end());
  std::vector<RayEdge> edges;
  for (std::uint32_t e = 0; e < map.edge_count(); ++e) {
    const std::uint32_t a = he[2 * e].origin, b = he[2 * e + 1].origin;
    const double ylo = down(std::min(v[a].fy(), v[b].fy())), yhi = up(std::max(v[a].fy(), v[b].fy()));
    const auto h = std::lower_bound(heights.begin(), heights.end(), ylo);
    if (h == heights.end() || *h > yhi) continue;
    const Sign dy = compare_y(v[a], v[b]);
    if (dy == Sign::Zero) continue;  // horizontal edges never count (half-open rule)
    const bool a_low = dy == Sign::Negative;
    RayEdge r;
    r.lo = a_low ? a : b;
    r.hi = a_low ? b : a;
    r.down = a_low ? 2 * e + 1 : 2 * e;
    r.xlo = down(std::min(v[a].fx(), v[b].fx()));
    r.xhi = up(std::max(v[a].fx(), v[b].fx()));
    edges.push_back(r);
  }
  std::sort(edges.begin(), edges.end(),
            [&](const RayEdge& x, const RayEdge& y) { return compare_y(v[x.lo], v[y.lo]) == Sign::Negative; });
  std::vector<std::uint32_t> order(origins.size());
  std::iota(order.begin(), order.end(), 0u);
  std::sort(order.begin(), order.end(),
            [&](std::uint32_t x, std::uint32_t y) { return compare_y(origins[x], origins[y]) == Sign::Negative; });

  std::vector<std::uint32_t> hits(origins.size(), PlanarMap::kNone);
  if (on_edge) on_edge->assign(origins.size(), PlanarMap::kNone);
  std::vector<std::uint32_t> active;  // indices into edges
  std::size_t next = 0;
  for (std::uint32_t q : order) {
    const RatPoint& p = origins[q];
    while (next < edges.size() && compare_y(v[edges[next].lo], p) != Sign::Positive) active.push_back(next++);
    const RayEdge* best = nullptr;
    for (std::size_t k = 0; k < active.size();) {
      const RayEdge& r = edges[active[k]];
      if (compare_y(v[r.hi], p) != Sign::Positive) {  // ends at or below p.y: done for good
        active[k] = active.back();
        active.pop_back();
        continue;
      }
      ++k;
      if (r.xlo > p.fx() && compare_x(v[r.lo], p) == Sign::Positive && compare_x(v[r.hi], p) == Sign::Positive) continue;
      // Zero: p is on the edge's line, at or above its lower end and below its upper end: the
      // lower end itself (just above p the edge is at or east of p), or a point inside the edge.
      // Positive: p lies west of the edge.
      const Sign side = orientation(v[r.lo], v[r.hi], p);
      if (side == Sign::Zero && on_edge && (*on_edge)[q] == PlanarMap::kNone && compare_y(v[r.lo], p) == Sign::Negative) {
        (*on_edge)[q] = r.down / 2;
      }
      if (side != Sign::Negative) continue;
      if (!best || nearer(v, r, *best, p)) best = &r;
    }
    if (best) hits[q] = best->down;
  }
  return hits;
}

}  // namespace detail

MapLocation PlanarMap::locate(const RatPoint& p) const { return locate(std::vector<RatPoint>{p})[0]; }

std::vector<MapLocation> PlanarMap::locate(const std::vector<RatPoint>& points) const {
  std::vector<MapLocation> out(points.size());
  // Vertices by binary search (the vertices are sorted); the rest by one upward sweep.
  std::vector<RatPoint> rest;
  std::vector<std::uint32_t> rest_index;
  for (std::uint32_t k = 0; k < points.size(); ++k) {
    const RatPoint& p = points[k];
    const auto it = std::lower_bound(vertices_.begin(), vertices_.end(), p, RatPointLess{});
    if (it != vertices_.end() && compare_xy(*it, p) == Sign::Zero) {
      const auto vi = static_cast<std::uint32_t>(it - vertices_.begin());
      if (vertex_out_[vi] != kNone) {
        out[k] = {MapLocation::Kind::Vertex, vi};
        continue;
      }
    }
    rest.push_back(p);
    rest_index.push_back(k);
  }
  if (rest.empty()) return out;
  // Inside a horizontal edge: horizontal edges by height, then by west end (edges at one height
  // are interior-disjoint, so only the last one starting west of p can hold it).
  struct Flat {
    std::uint32_t west, east, edge;
  };
  std::vector<Flat> flats;
  for (std::uint32_t e = 0; e < edge_count(); ++e) {
    const std::uint32_t a = halfedges_[2 * e].origin, b = halfedges_[2 * e + 1].origin;  // a < b
    if (compare_y(vertices_[a], vertices_[b]) == Sign::Zero) flats.push_back({a, b, e});
  }
  std::sort(flats.begin(), flats.end(),
            [&](const Flat& x, const Flat& y) { return detail::yx_less(vertices_[x.west], vertices_[y.west]); });
  std::vector<std::uint32_t> on_edge;
  const std::vector<std::uint32_t> hits = detail::shoot_west(*this, rest, &on_edge);
  for (std::size_t k = 0; k < rest.size(); ++k) {
    const RatPoint& p = rest[k];
    MapLocation& where = out[rest_index[k]];
    if (on_edge[k] != kNone) {
      where = {MapLocation::Kind::Edge, on_edge[k]};
      continue;
    }
    // The last horizontal edge at or before (p.y, p.x).
    const auto after = std::upper_bound(flats.begin(), flats.end(), p,
                                        [&](const RatPoint& q, const Flat& f) { return detail::yx_less(q, vertices_[f.west]); });
    if (after != flats.begin()) {
      const Flat& f = *(after - 1);
      if (compare_y(vertices_[f.west], p) == Sign::Zero && compare_x(p, vertices_[f.east]) == Sign::Negative) {
        where = {MapLocation::Kind::Edge, f.edge};
        continue;
      }
    }
    where = {MapLocation::Kind::Face, hits[k] == kNone ? 0u : halfedges_[hits[k]].face};
  }
  return out;
}

RatPoint PlanarMap::interior_point(std::uint32_t face) const {
  MSUM_CHECK(face > 0 && face < faces_.size());
  // The lexicographically smallest vertex v of the outer cycle is a convex corner of the face.
  const std::uint32_t start = faces_[face].outer;
  std::uint32_t h_out = start;
  for (std::uint32_t g = halfedges_[start].next; g != start; g = halfedges_[g].next) {
    if (halfedges_[g].origin < halfedges_[h_out].origin) h_out = g;
  }
  std::uint32_t h_in = h_out;
  while (halfedges_[h_in].next != h_out) h_in = halfedges_[h_in].next;
  const std::uint32_t vi = halfedges_[h_out].origin, ai = target(h_out), bi = halfedges_[h_in].origin;
  const RatPoint &v = vertices_[vi], &a = vertices_[ai], &b = vertices_[bi];
  MSUM_CHECK(orientation(v, a, b) == Sign::Positive);
  // No edge crosses v-a or b-v, and no edge leaves v into the corner; an edge that meets the open
  // triangle v, a, b has an end in the closed triangle. With no end of an edge of f's boundary
  // there, the triangle lies in f. Otherwise the end c furthest from line a-b sees v: a boundary
  // edge of f that met the open segment v-c would have an end further from a-b than c, so v-c
  // stays in f and its midpoint is inside. Only f's own cycles are read: O(size of f).
  const RatPoint* c = nullptr;
  auto consider = [&](std::uint32_t w) {
    if (w == vi || w == ai || w == bi) return;
    const RatPoint& p = vertices_[w];
    if (orientation(v, a, p) == Sign::Negative || orientation(a, b, p) == Sign::Negative ||
        orientation(b, v, p) == Sign::Negative) {
      return;
    }
    if (!c || cross_sign(a, b, *c, p) == Sign::Positive) c = &p;
  };
  auto cycle = [&](std::uint32_t first) {
    std::uint32_t g = first;
    do {
      consider(halfedges_[g].origin);
      g = halfedges_[g].next;
    } while (g != first);
  };
  cycle(start);
  for (std::uint32_t k = 0; k < faces_[face].hole_count; ++k) cycle(hole_halfedges_[faces_[face].first_hole + k]);
  if (!c) return centroid(v, a, b);
  return midpoint(v, *c);
}

}  // namespace msum
