// SPDX-License-Identifier: Apache-2.0
// Boundary model for chord-based decompositions: touching rings, region corners, direction tests.
//
// Steps: (1) copy the rings (outer counter-clockwise, holes clockwise: the region is on the left
// of every edge); (2) when there are holes, split each edge at every vertex of another ring that
// lies inside it, so that rings meet only at common vertices; (3) at each boundary point sort the
// incident edge directions by angle: going counter-clockwise they alternate between an outgoing
// edge and a (reversed) incoming edge, and the region corners are the sectors from an outgoing
// edge to the next edge. At an ordinary vertex that is simply (next, previous).
// Complexity: O(n log n) plus O(n^2) grid orientations for step (2), run only with holes.
// Predicates: grid orientations (degree 2, exact in __int128) and the kernel's rational ones.
#include <algorithm>
#include <map>

#include "decompose/decompose_internal.hpp"

namespace msum::decompose_detail {

namespace {

// p strictly inside the grid segment [a, b].
bool inside_grid_segment(const Point& p, const Point& a, const Point& b) {
  if (orientation(a, b, p) != Sign::Zero) return false;
  if (a.x != b.x) return std::min(a.x, b.x) < p.x && p.x < std::max(a.x, b.x);
  return std::min(a.y, b.y) < p.y && p.y < std::max(a.y, b.y);
}

// Rings with each edge split at vertices of other rings lying inside it.
std::vector<Ring> split_touching(const std::vector<Ring>& rings) {
  std::vector<Ring> out;
  out.reserve(rings.size());
  for (std::size_t r = 0; r < rings.size(); ++r) {
    const Ring& ring = rings[r];
    Ring split;
    split.reserve(ring.size());
    for (std::size_t i = 0; i < ring.size(); ++i) {
      const Point& a = ring[i];
      const Point& b = ring[(i + 1) % ring.size()];
      split.push_back(a);
      std::vector<Point> on_edge;
      for (std::size_t s = 0; s < rings.size(); ++s) {
        if (s == r) continue;
        for (const Point& p : rings[s]) {
          if (inside_grid_segment(p, a, b)) on_edge.push_back(p);
        }
      }
      // Order from a toward b (lexicographic order is monotone along a segment).
      std::sort(on_edge.begin(), on_edge.end());
      on_edge.erase(std::unique(on_edge.begin(), on_edge.end()), on_edge.end());
      if (b < a) std::reverse(on_edge.begin(), on_edge.end());
      split.insert(split.end(), on_edge.begin(), on_edge.end());
    }
    out.push_back(std::move(split));
  }
  return out;
}

struct StarEntry {
  Point neighbour;
  bool outgoing;  // the edge apex -> neighbour of some ring (else the reversal of neighbour -> apex)
};

}  // namespace

Boundary make_boundary(const PolygonWithHoles& polygon) {
  std::vector<Ring> rings;
  rings.push_back(polygon.outer().vertices());
  for (const Polygon& hole : polygon.holes()) rings.push_back(hole.vertices());
  Boundary b;
  b.rings = polygon.has_holes() ? split_touching(rings) : std::move(rings);
  for (const Ring& ring : b.rings) {
    for (std::size_t i = 0; i < ring.size(); ++i) {
      b.edges.push_back({RatPoint(ring[i]), RatPoint(ring[(i + 1) % ring.size()])});
    }
  }
  return b;
}

std::vector<std::vector<Corner>> region_corners(const Boundary& boundary) {
  // Stars of the boundary points where more than one ring passes.
  std::map<Point, std::vector<StarEntry>> stars;
  if (boundary.rings.size() > 1) {
    std::map<Point, int> count;
    for (const Ring& ring : boundary.rings) {
      for (const Point& p : ring) ++count[p];
    }
    for (const Ring& ring : boundary.rings) {
      const std::size_t n = ring.size();
      for (std::size_t i = 0; i < n; ++i) {
        if (count[ring[i]] < 2) continue;
        std::vector<StarEntry>& star = stars[ring[i]];
        star.push_back({ring[(i + 1) % n], true});
        star.push_back({ring[(i + n - 1) % n], false});
      }
    }
    for (auto& [apex, star] : stars) {
      const RatPoint o(apex);
      std::sort(star.begin(), star.end(), [&](const StarEntry& a, const StarEntry& b) {
        return compare_angle(o, RatPoint(a.neighbour), RatPoint(b.neighbour)) == Sign::Negative;
      });
    }
  }
  std::vector<std::vector<Corner>> corners;
  for (const Ring& ring : boundary.rings) {
    const std::size_t n = ring.size();
    std::vector<Corner> rc;
    rc.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
      Corner c{ring[i], ring[(i + 1) % n], ring[(i + n - 1) % n]};
      auto it = stars.find(ring[i]);
      if (it != stars.end()) {
        const std::vector<StarEntry>& star = it->second;
        std::size_t k = 0;
        while (k < star.size() && !(star[k].outgoing && star[k].neighbour == c.out)) ++k;
        MSUM_CHECK(k < star.size());
        const StarEntry& next = star[(k + 1) % star.size()];
        MSUM_CHECK(!next.outgoing);  // valid input: outgoing and incoming edges alternate
        c.in = next.neighbour;
      }
      rc.push_back(c);
    }
    corners.push_back(std::move(rc));
  }
  return corners;
}

bool is_reflex(const Corner& corner) { return orientation(corner.apex, corner.out, corner.in) == Sign::Negative; }

namespace {

// The sector tests on any point type for which the kernel has an orientation.
template <class P>
bool points_into_sector(const P& apex, const P& out, const P& in, const P& toward) {
  const Sign turn = orientation(apex, out, in);          // cross(o, i)
  const Sign from_out = orientation(apex, out, toward);  // cross(o, d)
  const Sign to_in = orientation(apex, toward, in);      // cross(d, i)
  if (turn == Sign::Positive) return from_out == Sign::Positive && to_in == Sign::Positive;
  if (turn == Sign::Zero) return from_out == Sign::Positive;  // a straight angle
  // Reflex: inside unless d lies in the closed convex sector from i to o.
  return !(to_in != Sign::Positive && from_out != Sign::Positive);
}

// Both parts at most 180 degrees: o to d and d to i do not turn clockwise.
template <class P>
bool splits_sector_convex(const P& apex, const P& out, const P& in, const P& toward) {
  return orientation(apex, out, toward) != Sign::Negative && orientation(apex, toward, in) != Sign::Negative;
}

}  // namespace

bool points_into(const Corner& corner, const RatPoint& toward) {
  return points_into_sector(RatPoint(corner.apex), RatPoint(corner.out), RatPoint(corner.in), toward);
}

bool points_into(const Corner& corner, const Point& toward) {
  return points_into_sector(corner.apex, corner.out, corner.in, toward);
}

bool splits_convex(const Corner& corner, const RatPoint& toward) {
  return splits_sector_convex(RatPoint(corner.apex), RatPoint(corner.out), RatPoint(corner.in), toward);
}

bool splits_convex(const Corner& corner, const Point& toward) {
  return splits_sector_convex(corner.apex, corner.out, corner.in, toward);
}

}  // namespace msum::decompose_detail
