// SPDX-License-Identifier: Apache-2.0
// Holes bridged into one weakly simple ring (paper footnote 4) and the table of its diagonals.
//
// make_vertex_ring: (1) make_boundary splits edges where rings touch and region_corners gives
// the true region corners there; (2) rings sharing a point form one component; (3) components
// without the outer ring are taken by decreasing rightmost vertex h (largest x, then y) and
// joined by a bridge from h to the nearest visible vertex of the component already joined to
// the outer ring. That vertex exists: the ray from h to the right first meets a ring whose
// rightmost vertex lies further right, hence already joined, and the classic argument (the hit
// edge's end, or the reflex vertex of the joined part nearest the ray inside the triangle they
// span) gives a vertex visible from h in that part. (4) The single face of boundary + bridges is
// traced with the rule of subdivision.cpp: after arriving at v from u, leave along the edge just
// clockwise of v->u. Complexity: O(n log n) for (1)-(2) and (4); (3) is O(n) candidates times
// O(n) per visibility test per hole in the worst case, usually a few candidates.
// Predicates: the kernel's grid orientation, dot_sign, squared_distance and ring_orientation
// (kernel_metrics.hpp; all in __int128, exact for |c| <= 2^31 - 1).
#include <algorithm>
#include <map>
#include <numeric>

#include "decompose/decompose_internal.hpp"
#include "decompose/monotone.hpp"

namespace msum::decompose_detail {

namespace {


int orient(const Point& a, const Point& b, const Point& c) { return static_cast<int>(orientation(a, b, c)); }

// p on the closed grid segment [a, b].
bool on_closed_segment(const Point& p, const Point& a, const Point& b) {
  if (orient(a, b, p) != 0) return false;
  return std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= p.y &&
         p.y <= std::max(a.y, b.y);
}

struct UnionFind {
  std::vector<std::size_t> parent;
  explicit UnionFind(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  std::size_t find(std::size_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  }
  void join(std::size_t a, std::size_t b) { parent[find(a)] = find(b); }
};

struct Bridge {
  Point a, b;
};

// True when the open segment (h, v) meets no boundary edge nor bridge and leaves h and v into
// region corners.
bool bridge_is_visible(const Point& h, const Point& v, const std::vector<Ring>& rings,
                       const std::vector<std::vector<Corner>>& corners, const std::vector<Bridge>& bridges) {
  auto into_some_corner = [&](const Point& apex, const Point& toward) {
    for (std::size_t r = 0; r < rings.size(); ++r) {
      for (std::size_t k = 0; k < rings[r].size(); ++k) {
        const Corner& c = corners[r][k];
        if (c.apex == apex && points_into(c, toward)) return true;
      }
    }
    return false;
  };
  if (!into_some_corner(h, v) || !into_some_corner(v, h)) return false;
  for (const Ring& ring : rings) {
    for (std::size_t k = 0; k < ring.size(); ++k) {
      if (open_segment_meets(h, v, ring[k], ring[(k + 1) % ring.size()])) return false;
    }
  }
  for (const Bridge& b : bridges) {
    if (open_segment_meets(h, v, b.a, b.b)) return false;
  }
  return true;
}


}  // namespace

// The open segment (p, q) meets the closed segment [a, b].
bool open_segment_meets(const Point& p, const Point& q, const Point& a, const Point& b) {
  if (std::max(a.x, b.x) < std::min(p.x, q.x) || std::min(a.x, b.x) > std::max(p.x, q.x) ||
      std::max(a.y, b.y) < std::min(p.y, q.y) || std::min(a.y, b.y) > std::max(p.y, q.y)) {
    return false;
  }
  const int o1 = orient(p, q, a), o2 = orient(p, q, b);
  if (o1 * o2 > 0) return false;
  if (o1 == 0 && o2 == 0) {
    // Collinear: compare along the dominant axis of p->q.
    const bool by_x = p.x != q.x;
    const Coord sp = by_x ? p.x : p.y, sq = by_x ? q.x : q.y;
    const Coord sa = by_x ? a.x : a.y, sb = by_x ? b.x : b.y;
    const Coord lo = std::min(sp, sq), hi = std::max(sp, sq);
    return std::max(sa, sb) > lo && std::min(sa, sb) < hi;
  }
  const int o3 = orient(a, b, p), o4 = orient(a, b, q);
  if (o3 * o4 > 0) return false;
  // One common point; it is outside the open segment only when it is p or q.
  return !on_closed_segment(p, a, b) && !on_closed_segment(q, a, b);
}

bool points_into_corner(const VertexRing& ring, std::size_t i, std::size_t j) {
  // A ring corner is never a full turn (that needs a dangling edge), so corners.cpp's sector test,
  // which reads a zero turn as straight, applies.
  return points_into(Corner{ring.points[i], ring.points[ring.next(i)], ring.points[ring.prev(i)]}, ring.points[j]);
}

bool convex_turn(const Point& a, const Point& b, const Point& c) {
  const Sign turn = orientation(a, b, c);
  if (turn != Sign::Zero) return turn == Sign::Positive;
  // Collinear: straight on is convex (180 degrees); turning back (a spike) is not.
  return dot_sign(b, a, c) == Sign::Negative;
}

std::vector<VertexRing> make_vertex_rings(const PolygonWithHoles& polygon) {
  std::vector<VertexRing> out;
  const Boundary boundary = make_boundary(polygon);
  const std::vector<Ring>& rings = boundary.rings;
  const auto corners = region_corners(boundary);
  if (rings.size() == 1) {
    VertexRing ring;
    ring.points = rings[0];
    for (const Corner& c : corners[0]) ring.reflex.push_back(is_reflex(c));
    out.push_back(std::move(ring));
    return out;
  }

  // Components of rings sharing a point.
  UnionFind components(rings.size());
  std::map<Point, std::size_t> first_ring;
  for (std::size_t r = 0; r < rings.size(); ++r) {
    for (const Point& p : rings[r]) {
      auto [it, fresh] = first_ring.emplace(p, r);
      if (!fresh) components.join(r, it->second);
    }
  }
  // Rightmost vertex of each component.
  std::map<std::size_t, Point> rightmost;
  for (std::size_t r = 0; r < rings.size(); ++r) {
    const Point top = *std::max_element(rings[r].begin(), rings[r].end());
    auto [it, fresh] = rightmost.emplace(components.find(r), top);
    if (!fresh) it->second = std::max(it->second, top);
  }
  std::vector<std::pair<Point, std::size_t>> order;  // (rightmost vertex, component)
  for (const auto& [component, top] : rightmost) {
    if (component != components.find(0)) order.emplace_back(top, component);
  }
  std::sort(order.rbegin(), order.rend());

  std::vector<Bridge> bridges;
  for (const auto& [h, component] : order) {
    const std::size_t joined = components.find(0);
    std::vector<Point> candidates;
    for (std::size_t r = 0; r < rings.size(); ++r) {
      if (components.find(r) == joined) candidates.insert(candidates.end(), rings[r].begin(), rings[r].end());
    }
    // h by init-capture: clang 14 cannot capture structured bindings (P1091, clang 16).
    std::sort(candidates.begin(), candidates.end(), [&, h = h](const Point& a, const Point& b) {
      const detail::UInt128 da = squared_distance(h, a), db = squared_distance(h, b);
      return da != db ? da < db : a < b;
    });
    candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
    bool found = false;
    for (const Point& v : candidates) {
      if (bridge_is_visible(h, v, rings, corners, bridges)) {
        bridges.push_back({h, v});
        found = true;
        break;
      }
    }
    MSUM_CHECK(found);  // see the argument at the top of the file
    // Join every ring of the component.
    for (std::size_t r = 0; r < rings.size(); ++r) {
      if (components.find(r) == component) components.join(r, joined);
    }
  }

  // Halfedges: boundary edges (traceable one way), bridges (both ways); stars sorted by angle.
  struct StarEntry {
    Point neighbour;
    bool traceable;
  };
  std::map<Point, std::vector<StarEntry>> stars;
  std::size_t traceable_count = 0;
  for (const Ring& ring : rings) {
    for (std::size_t k = 0; k < ring.size(); ++k) {
      const Point& a = ring[k];
      const Point& b = ring[(k + 1) % ring.size()];
      stars[a].push_back({b, true});
      stars[b].push_back({a, false});
      ++traceable_count;
    }
  }
  for (const Bridge& br : bridges) {
    stars[br.a].push_back({br.b, true});
    stars[br.b].push_back({br.a, true});
    traceable_count += 2;
  }
  for (auto& [apex, star] : stars) {
    const RatPoint o(apex);
    std::sort(star.begin(), star.end(), [&](const StarEntry& a, const StarEntry& b) {
      return compare_angle(o, RatPoint(a.neighbour), RatPoint(b.neighbour)) == Sign::Negative;
    });
  }
  // Trace every face: usually one; one more per extra point where rings touch (a hole touching
  // the outer ring twice cuts the region in two).
  std::map<std::pair<Point, Point>, bool> walked;
  for (const Ring& ring : rings) {
    for (std::size_t k = 0; k < ring.size(); ++k) walked[{ring[k], ring[(k + 1) % ring.size()]}] = false;
  }
  for (const Bridge& br : bridges) walked[{br.a, br.b}] = walked[{br.b, br.a}] = false;
  std::size_t total_walked = 0;
  for (auto& [start, done] : walked) {
    if (done) continue;
    VertexRing face;
    Point u = start.first, v = start.second;
    while (!walked.at({u, v})) {
      walked.at({u, v}) = true;
      face.points.push_back(u);
      const std::vector<StarEntry>& star = stars.at(v);
      std::size_t k = 0;
      while (k < star.size() && star[k].neighbour != u) ++k;
      MSUM_CHECK(k < star.size());
      // Just clockwise of v->u: the previous entry in counter-clockwise order; it is never a
      // reversed boundary edge (around a point, corners alternate).
      const StarEntry& next = star[(k + star.size() - 1) % star.size()];
      MSUM_CHECK(next.traceable);
      u = v;
      v = next.neighbour;
    }
    MSUM_CHECK(u == start.first && v == start.second);
    total_walked += face.points.size();
    const std::size_t n = face.points.size();
    for (std::size_t i = 0; i < n; ++i) {
      const Point& a = face.points[i];
      const Point& b = face.points[(i + 1) % n];
      face.reflex.push_back(orientation(a, b, face.points[(i + n - 1) % n]) == Sign::Negative);
    }
    // A face of the region, not an unbridged hole.
    MSUM_CHECK(ring_orientation(face.points) == Sign::Positive);
    out.push_back(std::move(face));
  }
  MSUM_CHECK(total_walked == traceable_count);
  out.front().bridges = bridges.size();
  return out;
}

DiagonalTable::DiagonalTable(const VertexRing& ring, bool reflex_only) : n_(ring.size()), valid_(n_ * n_, 0) {
  if (visibility_table(ring, reflex_only, valid_)) return;  // rings not touching: walk the triangulation
  const std::vector<Point>& p = ring.points;
  for (std::size_t i = 0; i < n_; ++i) {
    for (std::size_t j = i + 1; j < n_; ++j) {
      if (reflex_only && !ring.reflex[i] && !ring.reflex[j]) continue;
      if (p[i] == p[j] || j == ring.next(i) || i == ring.next(j)) continue;
      if (!points_into_corner(ring, i, j) || !points_into_corner(ring, j, i)) continue;
      bool clear = true;
      for (std::size_t k = 0; k < n_ && clear; ++k) {
        if (open_segment_meets(p[i], p[j], p[k], p[ring.next(k)])) clear = false;
      }
      if (clear) valid_[i * n_ + j] = valid_[j * n_ + i] = 1;
    }
  }
}

}  // namespace msum::decompose_detail
