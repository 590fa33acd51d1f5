// SPDX-License-Identifier: Apache-2.0
// Canonical form of rational rings and polygon sets (DESIGN.md, "Exactness contract").
#include <algorithm>

#include "msum/polygon.hpp"

namespace msum {

namespace {

bool collinear(const RatPoint& a, const RatPoint& b, const RatPoint& c) { return orientation(a, b, c) == Sign::Zero; }

// Removes every vertex collinear with its two neighbours (this also drops repeated consecutive
// vertices and the tips of spikes), repeating until none is left; O(n) amortised: a stack pass,
// then the seam between the end and the start is fixed up.
void remove_collinear(RatRing& ring) {
  bool changed = true;
  while (changed && ring.size() >= 3) {
    changed = false;
    RatRing out;
    out.reserve(ring.size());
    for (RatPoint& p : ring) {
      out.push_back(std::move(p));
      while (out.size() >= 3 && collinear(out[out.size() - 3], out[out.size() - 2], out.back())) {
        out.erase(out.end() - 2);
        changed = true;
      }
    }
    // The seam: the last vertex (between out[n-2] and out[0]) and the first (out[n-1], out[1]).
    std::size_t front = 0;  // vertices removed from the front
    bool seam = true;
    while (seam && out.size() - front >= 3) {
      seam = false;
      std::size_t n = out.size();
      if (collinear(out[n - 2], out[n - 1], out[front])) {
        out.pop_back();
        seam = changed = true;
      } else if (collinear(out[n - 1], out[front], out[front + 1])) {
        ++front;
        seam = changed = true;
      }
    }
    out.erase(out.begin(), out.begin() + static_cast<std::ptrdiff_t>(front));
    ring = std::move(out);
  }
}

bool ring_less(const RatRing& a, const RatRing& b) {
  return std::lexicographical_compare(a.begin(), a.end(), b.begin(), b.end(), RatPointLess{});
}

bool polygon_less(const RatPolygonWithHoles& a, const RatPolygonWithHoles& b) {
  if (ring_less(a.outer, b.outer)) return true;
  if (ring_less(b.outer, a.outer)) return false;
  return std::lexicographical_compare(a.holes.begin(), a.holes.end(), b.holes.begin(), b.holes.end(), ring_less);
}

}  // namespace

bool is_counter_clockwise(const RatRing& ring) {
  // At the smallest vertex both neighbours lie to its right (or straight above): the turn there
  // is the ring's orientation unless the three are collinear (a spike), which only the area decides.
  const std::size_t n = ring.size();
  const std::size_t m = static_cast<std::size_t>(std::min_element(ring.begin(), ring.end(), RatPointLess{}) - ring.begin());
  const Sign turn = orientation(ring[(m + n - 1) % n], ring[m], ring[(m + 1) % n]);
  if (turn != Sign::Zero) return turn == Sign::Positive;
  return sgn(twice_signed_area(ring)) > 0;
}

void canonicalize(RatRing& ring, bool counter_clockwise) {
  remove_collinear(ring);
  if (ring.size() < 3) return;  // nothing left to orient: the ring had no area
  auto smallest = std::min_element(ring.begin(), ring.end(), RatPointLess{});
  std::rotate(ring.begin(), smallest, ring.end());
  if (is_counter_clockwise(ring) != counter_clockwise) std::reverse(ring.begin() + 1, ring.end());
}

RatRing without_straight_vertices(const RatRing& ring) {
  RatRing distinct;
  distinct.reserve(ring.size());
  for (const RatPoint& p : ring) {
    if (distinct.empty() || !(distinct.back() == p)) distinct.push_back(p);
  }
  while (distinct.size() > 1 && distinct.front() == distinct.back()) distinct.pop_back();
  const std::size_t n = distinct.size();
  if (n < 3) return distinct;
  RatRing out;
  out.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const RatPoint& u = distinct[(i + n - 1) % n];
    const RatPoint& w = distinct[(i + 1) % n];
    if (orientation(u, distinct[i], w) != Sign::Zero) out.push_back(distinct[i]);
  }
  return out.size() >= 3 ? out : distinct;
}

void canonicalize(std::vector<RatPolygonWithHoles>& polygons) {
  for (RatPolygonWithHoles& p : polygons) {
    canonicalize(p.outer, true);
    for (RatRing& h : p.holes) canonicalize(h, false);
    std::sort(p.holes.begin(), p.holes.end(), ring_less);
  }
  std::sort(polygons.begin(), polygons.end(), polygon_less);
}

}  // namespace msum
