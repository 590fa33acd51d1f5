// SPDX-License-Identifier: Apache-2.0
// The swept-robot checker of swept_collision.hpp: ear clipping and separating axes over mpq_class.
#include "support/swept_collision.hpp"

#include <stdexcept>

namespace msum::test {

namespace {

struct Q2 {
  mpq_class x, y;
};

Q2 q2(const RatPoint& p) { return {p.x(), p.y()}; }

mpq_class cross(const Q2& o, const Q2& a, const Q2& b) { return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x); }

// p in the closed triangle a, b, c (counter-clockwise).
bool in_triangle(const Q2& p, const Q2& a, const Q2& b, const Q2& c) {
  return sgn(cross(a, b, p)) >= 0 && sgn(cross(b, c, p)) >= 0 && sgn(cross(c, a, p)) >= 0;
}

// [min, max] of n . p over the points.
std::pair<mpq_class, mpq_class> project(const std::vector<Q2>& points, const Q2& n) {
  mpq_class lo = n.x * points[0].x + n.y * points[0].y, hi = lo;
  for (const Q2& p : points) {
    mpq_class v = n.x * p.x + n.y * p.y;
    if (v < lo) lo = v;
    if (v > hi) hi = v;
  }
  return {lo, hi};
}

void add_edge_normals(const std::vector<Q2>& ring, std::vector<Q2>& axes) {
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const Q2& a = ring[i];
    const Q2& b = ring[(i + 1) % ring.size()];
    axes.push_back({-(b.y - a.y), b.x - a.x});
  }
}

}  // namespace

std::vector<RatRing> ear_triangles(const RatRing& input) {
  std::vector<Q2> v;
  for (const RatPoint& p : input) v.push_back(q2(p));
  mpq_class twice_area = 0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const Q2& a = v[i];
    const Q2& b = v[(i + 1) % v.size()];
    twice_area += a.x * b.y - a.y * b.x;
  }
  std::vector<std::size_t> ring(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) ring[i] = sgn(twice_area) > 0 ? i : v.size() - 1 - i;
  std::vector<RatRing> out;
  while (ring.size() > 3) {
    bool clipped = false;
    for (std::size_t i = 0; i < ring.size() && !clipped; ++i) {
      const std::size_t ia = ring[(i + ring.size() - 1) % ring.size()], ib = ring[i], ic = ring[(i + 1) % ring.size()];
      const int turn = sgn(cross(v[ia], v[ib], v[ic]));
      if (turn < 0) continue;  // reflex
      if (turn == 0) {         // straight: drop the vertex, no triangle
        ring.erase(ring.begin() + static_cast<std::ptrdiff_t>(i));
        clipped = true;
        break;
      }
      bool ear = true;
      for (std::size_t j : ring) {
        if (j == ia || j == ib || j == ic) continue;
        const Q2& p = v[j];
        if ((p.x == v[ia].x && p.y == v[ia].y) || (p.x == v[ic].x && p.y == v[ic].y)) continue;
        if (in_triangle(p, v[ia], v[ib], v[ic])) {
          ear = false;
          break;
        }
      }
      if (!ear) continue;
      out.push_back({input[ia], input[ib], input[ic]});
      ring.erase(ring.begin() + static_cast<std::ptrdiff_t>(i));
      clipped = true;
    }
    if (!clipped) throw std::logic_error("ear_triangles: no ear (not a simple ring)");
  }
  if (sgn(cross(v[ring[0]], v[ring[1]], v[ring[2]])) > 0) out.push_back({input[ring[0]], input[ring[1]], input[ring[2]]});
  return out;
}

SweptCollision::SweptCollision(const RatPolygonSet& robot, const RatPolygonSet& obstacles) {
  for (const RatPolygonWithHoles& p : robot) {
    if (!p.holes.empty()) throw std::invalid_argument("SweptCollision: a robot with holes");
    for (RatRing& t : ear_triangles(p.outer)) robot_.push_back(std::move(t));
  }
  for (const RatPolygonWithHoles& p : obstacles) {
    if (!p.holes.empty()) throw std::invalid_argument("SweptCollision: an obstacle with holes");
    for (RatRing& t : ear_triangles(p.outer)) obstacles_.push_back(std::move(t));
  }
}

bool SweptCollision::overlaps(const RatPoint& a, const RatPoint& b) const {
  const Q2 qa = q2(a), qb = q2(b);
  const Q2 d{qb.x - qa.x, qb.y - qa.y};
  for (const RatRing& t : robot_) {
    std::vector<Q2> piece, swept;
    for (const RatPoint& p : t) piece.push_back(q2(p));
    for (const Q2& p : piece) {
      swept.push_back({p.x + qa.x, p.y + qa.y});
      swept.push_back({p.x + qb.x, p.y + qb.y});
    }
    std::vector<Q2> sweep_axes;
    add_edge_normals(piece, sweep_axes);
    if (sgn(d.x) != 0 || sgn(d.y) != 0) sweep_axes.push_back({-d.y, d.x});
    for (const RatRing& o : obstacles_) {
      std::vector<Q2> obstacle;
      for (const RatPoint& p : o) obstacle.push_back(q2(p));
      std::vector<Q2> axes = sweep_axes;
      add_edge_normals(obstacle, axes);
      bool separated = false;
      for (const Q2& n : axes) {
        const auto [lo1, hi1] = project(swept, n);
        const auto [lo2, hi2] = project(obstacle, n);
        if (hi1 <= lo2 || hi2 <= lo1) {
          separated = true;
          break;
        }
      }
      if (!separated) return true;
    }
  }
  return false;
}

}  // namespace msum::test
