// SPDX-License-Identifier: Apache-2.0
// Exact collision test of P and a reflected, translated copy z - Q: is z in P + Q?
//
// Only z is a constructed point. An edge [a, b] of P meets the edge z - [c, d] of z - Q exactly
// when z lies in the parallelogram [a, b] + [c, d], whose corners are sums of input points: four
// filtered orientations against grid corners, nothing constructed; containment locates z in
// translated copies of the polygons, again with grid vertices only.
#include <algorithm>
#include <cmath>

#include "kernel/budget_tick.hpp"
#include "sum/convolution.hpp"

namespace msum::detail {
namespace {

// z in the closed segment sum [a, b] + [c, d].
bool in_segment_sum(const Point& a, const Point& b, const Point& c, const Point& d, const RatPoint& z) {
  const Point u = b - a, v = d - c;
  const Int128 turn = Int128{u.x} * v.y - Int128{u.y} * v.x;
  if (turn == 0) {  // parallel: the sum is the segment between the extreme corners
    Point corners[4] = {a + c, a + d, b + c, b + d};
    const auto [lo, hi] = std::minmax_element(std::begin(corners), std::end(corners));
    return on_segment(z, RatPoint(*lo), RatPoint(*hi));
  }
  // The parallelogram a + c, b + c, b + d, a + d turns the way of u x v.
  const Sign side = turn > 0 ? Sign::Positive : Sign::Negative;
  const RatPoint k[4] = {RatPoint(a + c), RatPoint(b + c), RatPoint(b + d), RatPoint(a + d)};
  for (int i = 0; i < 4; ++i) {
    if (orientation(k[i], k[(i + 1) % 4], z) == -side) return false;
  }
  return true;
}

}  // namespace

CollisionTest::CollisionTest(const PolygonSet& p, const PolygonSet& q) : p_(p), q_(q) {
  auto edges_of = [](const PolygonSet& set, std::vector<Edge>& out) {
    auto ring = [&](const Ring& r) {
      for (std::size_t i = 0; i < r.size(); ++i) {
        const Point& a = r[i];
        const Point& b = r[(i + 1) % r.size()];
        out.push_back({a, b, static_cast<double>(std::min(a.x, b.x)), static_cast<double>(std::max(a.x, b.x)),
                       static_cast<double>(std::min(a.y, b.y)), static_cast<double>(std::max(a.y, b.y))});
      }
    };
    for (const PolygonWithHoles& poly : set.polygons()) {
      ring(poly.outer().vertices());
      for (const Polygon& h : poly.holes()) ring(h.vertices());
    }
  };
  edges_of(p, p_edges_);
  edges_of(q, q_edges_);
  std::sort(p_edges_.begin(), p_edges_.end(), [](const Edge& s, const Edge& t) { return s.x0 < t.x0; });
}

bool CollisionTest::boundaries_meet(const RatPoint& z) {
  // The boxes of z - [c, d] in doubles, widened far beyond the error of z's approximation.
  const double zx = z.fx(), zy = z.fy();
  b_boxes_.clear();
  for (const Edge& e : q_edges_) {
    const double pad = 0x1p-40 * (1 + std::abs(zx) + std::abs(zy) + std::abs(e.x1) + std::abs(e.y1));
    b_boxes_.push_back({e.a, e.b, zx - e.x1 - pad, zx - e.x0 + pad, zy - e.y1 - pad, zy - e.y0 + pad});
  }
  std::sort(b_boxes_.begin(), b_boxes_.end(), [](const Edge& s, const Edge& t) { return s.x0 < t.x0; });
  // Sweep both lists in order of their boxes' west sides.
  active_p_.clear();
  active_b_.clear();
  std::size_t i = 0, j = 0;
  while (i < p_edges_.size() || j < b_boxes_.size()) {
    const bool take_p = j == b_boxes_.size() || (i < p_edges_.size() && p_edges_[i].x0 <= b_boxes_[j].x0);
    const Edge& e = take_p ? p_edges_[i++] : b_boxes_[j++];
    std::vector<const Edge*>& others = take_p ? active_b_ : active_p_;
    std::size_t kept = 0;
    for (const Edge* o : others) {
      budget_tick();
      if (o->x1 < e.x0) continue;  // west of everything still to come
      others[kept++] = o;
      if (o->y1 < e.y0 || e.y1 < o->y0) continue;
      const Edge& pe = take_p ? e : *o;
      const Edge& be = take_p ? *o : e;
      if (in_segment_sum(pe.a, pe.b, be.a, be.b, z)) return true;
    }
    others.resize(kept);
    (take_p ? active_p_ : active_b_).push_back(&e);
  }
  return false;
}

bool CollisionTest::meets(const RatPoint& z) {
  if (boundaries_meet(z)) return true;
  // The boundaries are disjoint: each polygon lies wholly inside or wholly outside the other set.
  // A polygon of z - Q is in P when z - c is, for c its first vertex, i.e. when z is in P + c; a
  // polygon of P is in z - Q when z - a is in Q, i.e. when z is in Q + a.
  for (const PolygonWithHoles& qq : q_.polygons()) {
    for (const PolygonWithHoles& pp : p_.polygons()) {
      if (locate(pp, qq.outer()[0], z) != Location::Outside) return true;
    }
  }
  for (const PolygonWithHoles& pp : p_.polygons()) {
    for (const PolygonWithHoles& qq : q_.polygons()) {
      if (locate(qq, pp.outer()[0], z) != Location::Outside) return true;
    }
  }
  return false;
}

}  // namespace msum::detail
