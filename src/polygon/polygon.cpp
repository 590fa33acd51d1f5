// SPDX-License-Identifier: Apache-2.0
// Polygon value types: signed area (the kernel's, kernel_metrics.hpp), convexity, reversal, vertex
// counts, conversion to rationals.
#include <algorithm>

#include "msum/kernel_metrics.hpp"
#include "msum/polygon.hpp"

namespace msum {

mpq_class twice_signed_area(const Ring& ring) { return twice_signed_area(std::span<const Point>(ring)); }

mpq_class twice_signed_area(const RatRing& ring) { return twice_signed_area(std::span<const RatPoint>(ring)); }

mpq_class Polygon::area() const {
  mpq_class a = twice_signed_area(vertices_) / 2;
  return abs(a);
}

bool Polygon::is_convex() const {
  const std::size_t n = vertices_.size();
  Sign turn = is_counter_clockwise() ? Sign::Negative : Sign::Positive;  // the forbidden turn
  for (std::size_t i = 0; i < n; ++i) {
    if (orientation(vertices_[(i + n - 1) % n], vertices_[i], vertices_[(i + 1) % n]) == turn) return false;
  }
  return true;
}

Polygon Polygon::reversed() const {
  Ring r(vertices_.rbegin(), vertices_.rend());
  if (!r.empty()) std::rotate(r.begin(), r.end() - 1, r.end());  // keep vertex 0 first
  return Polygon(std::move(r));
}

bool Polygon::is_counter_clockwise() const { return msum::is_counter_clockwise(vertices_); }

bool is_counter_clockwise(const Ring& ring) {
  // At the smallest vertex both neighbours lie to its right (or straight above), so a simple ring
  // turns there, and the turn is the ring's orientation (one degree-2 predicate, no area).
  const std::size_t n = ring.size();
  const std::size_t m = static_cast<std::size_t>(std::min_element(ring.begin(), ring.end()) - ring.begin());
  const Sign turn = orientation(ring[(m + n - 1) % n], ring[m], ring[(m + 1) % n]);
  if (turn != Sign::Zero) return turn == Sign::Positive;
  return sgn(twice_signed_area(ring)) > 0;  // a spike at the smallest vertex: not a simple ring
}

mpq_class PolygonWithHoles::area() const {
  mpq_class a = outer_.area();
  for (const Polygon& h : holes_) a -= h.area();
  return a;
}

std::size_t PolygonWithHoles::vertex_count() const {
  std::size_t n = outer_.size();
  for (const Polygon& h : holes_) n += h.size();
  return n;
}

std::size_t PolygonSet::vertex_count() const {
  std::size_t n = 0;
  for (const PolygonWithHoles& p : polygons_) n += p.vertex_count();
  return n;
}

RatRing to_rat_ring(const Ring& ring) { return RatRing(ring.begin(), ring.end()); }

RatPolygonWithHoles to_rat(const PolygonWithHoles& polygon) {
  RatPolygonWithHoles out;
  out.outer = to_rat_ring(polygon.outer().vertices());
  out.holes.reserve(polygon.holes().size());
  for (const Polygon& h : polygon.holes()) out.holes.push_back(to_rat_ring(h.vertices()));
  return out;
}

mpq_class area(const std::vector<RatPolygonWithHoles>& polygons) {
  mpq_class total = 0;
  for (const RatPolygonWithHoles& p : polygons) {
    total += abs(twice_signed_area(p.outer));
    for (const RatRing& h : p.holes) total -= abs(twice_signed_area(h));
  }
  return total / 2;
}

}  // namespace msum
