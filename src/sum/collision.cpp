// SPDX-License-Identifier: Apache-2.0
// Exact collision test of P and a reflected, translated copy z - Q: is z in P + Q?
#include <algorithm>
#include <cmath>

#include "kernel/budget_tick.hpp"
#include "sum/convolution.hpp"

namespace msum::detail {
namespace {

struct BoxedEdge {
  const RatPoint* a;
  const RatPoint* b;
  double x0, x1, y0, y1;  // a box containing the exact segment
  bool of_p;
};

// A box around the segment: exact for grid points, widened by far more than the doubles'
// relative error (2^-51) for constructed ones.
BoxedEdge boxed(const RatPoint& a, const RatPoint& b, bool of_p) {
  BoxedEdge e{&a, &b, std::min(a.fx(), b.fx()), std::max(a.fx(), b.fx()), std::min(a.fy(), b.fy()),
              std::max(a.fy(), b.fy()), of_p};
  if (!(a.is_small() && b.is_small())) {
    const double pad = 0x1p-40 * (1 + std::max({std::abs(e.x0), std::abs(e.x1), std::abs(e.y0), std::abs(e.y1)}));
    e.x0 -= pad;
    e.x1 += pad;
    e.y0 -= pad;
    e.y1 += pad;
  }
  return e;
}

// Does an edge of P meet an edge of B? A sweep over the edges sorted by the left side of their boxes.
bool boundaries_meet(std::vector<BoxedEdge>& edges) {
  std::sort(edges.begin(), edges.end(), [](const BoxedEdge& s, const BoxedEdge& t) { return s.x0 < t.x0; });
  std::vector<const BoxedEdge*> active_p, active_b;  // edges whose boxes may reach further east
  for (const BoxedEdge& e : edges) {
    std::vector<const BoxedEdge*>& others = e.of_p ? active_b : active_p;
    std::size_t kept = 0;
    for (const BoxedEdge* o : others) {
      budget_tick();
      if (o->x1 < e.x0) continue;  // left of everything still to come
      others[kept++] = o;
      if (o->y1 < e.y0 || e.y1 < o->y0) continue;
      if (segments_intersect(*o->a, *o->b, *e.a, *e.b)) return true;
    }
    others.resize(kept);
    (e.of_p ? active_p : active_b).push_back(&e);
  }
  return false;
}

bool inside_rat(const std::vector<RatRing>& rings, const RatPoint& v) {
  if (locate(rings[0], v) == Location::Outside) return false;
  for (std::size_t h = 1; h < rings.size(); ++h) {
    if (locate(rings[h], v) == Location::Inside) return false;
  }
  return true;
}

}  // namespace

bool meets_reflected(const PolygonSet& p, const PolygonSet& q, const RatPoint& z) {
  // B = z - Q, polygon by polygon, outer ring first.
  std::vector<std::vector<RatRing>> b;
  std::vector<RatRing> p_rings;
  for (const PolygonWithHoles& poly : q.polygons()) {
    std::vector<RatRing>& rings = b.emplace_back();
    auto reflect = [&](const Polygon& ring) {
      RatRing& out = rings.emplace_back();
      out.reserve(ring.size());
      for (const Point& v : ring.vertices()) out.push_back(z - RatPoint(v));
    };
    reflect(poly.outer());
    for (const Polygon& h : poly.holes()) reflect(h);
  }
  for (const PolygonWithHoles& poly : p.polygons()) {
    p_rings.push_back(to_rat_ring(poly.outer().vertices()));
    for (const Polygon& h : poly.holes()) p_rings.push_back(to_rat_ring(h.vertices()));
  }
  std::vector<BoxedEdge> edges;
  auto add = [&](const RatRing& ring, bool of_p) {
    for (std::size_t i = 0; i < ring.size(); ++i) edges.push_back(boxed(ring[i], ring[(i + 1) % ring.size()], of_p));
  };
  for (const RatRing& r : p_rings) add(r, true);
  for (const std::vector<RatRing>& poly : b) {
    for (const RatRing& r : poly) add(r, false);
  }
  if (boundaries_meet(edges)) return true;
  // The boundaries are disjoint: each polygon lies wholly inside or wholly outside the other set.
  for (const std::vector<RatRing>& poly : b) {
    for (const PolygonWithHoles& pp : p.polygons()) {
      if (locate(pp, poly[0][0]) != Location::Outside) return true;
    }
  }
  for (const PolygonWithHoles& pp : p.polygons()) {
    const RatPoint v(pp.outer()[0]);
    for (const std::vector<RatRing>& poly : b) {
      if (inside_rat(poly, v)) return true;
    }
  }
  return false;
}

}  // namespace msum::detail
