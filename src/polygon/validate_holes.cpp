// SPDX-License-Identifier: Apache-2.0
// PolygonWithHoles::from_rings: each ring valid, holes inside the outer ring and outside each other.
//
// Steps: validate every ring (Polygon::from_ring); sweep all edges of all rings at once and
// reject any crossing or overlap between edges of different rings; at every point where two
// rings touch, compare the directions of each ring there with the other ring's region (an
// angular wedge test) to reject rings that cross through a shared point and to learn which
// side each lies on; for ring pairs that never touch, locate one vertex exactly. Rings may
// touch at isolated points; they may not cross or share a segment. The same template checks
// exact rational rings (from_rat_rings, the slow path), with kernel predicates.
#include <algorithm>
#include <set>
#include <type_traits>
#include <optional>

#include "polygon/ring_geometry_internal.hpp"

namespace msum {

namespace {

using detail::edge_text;
using detail::point_text;

enum class Side { Inside, Outside, Along };

// Which side of ring A's region the direction p->q leaves on, p being a point of ring A with
// neighbour u before it and w after it in A's vertex order. The region of a counter-clockwise
// ring lies to the left of its travel: the counter-clockwise sweep from w to u; for a clockwise
// ring, from u to w.
template <class P>
Side side_of(const P& p, const P& u, const P& w, bool ccw, const P& q) {
  if (detail::on_ray(p, u, q) || detail::on_ray(p, w, q)) return Side::Along;
  const P& a = ccw ? w : u;
  const P& b = ccw ? u : w;
  Sign ab = orientation(p, a, b);
  bool inside;
  if (ab == Sign::Positive) {
    inside = orientation(p, a, q) == Sign::Positive && orientation(p, q, b) == Sign::Positive;
  } else if (ab == Sign::Negative) {
    inside = !(orientation(p, b, q) != Sign::Negative && orientation(p, q, a) != Sign::Negative);
  } else {
    inside = orientation(p, a, q) == Sign::Positive;  // a and b opposite: a half-plane
  }
  return inside ? Side::Inside : Side::Outside;
}

// The ring's neighbours of p, where p lies on edge i of the ring (an endpoint or inside it).
template <class P>
struct Local {
  P u, w;
  int vertex = -1;  // index of p in the ring, or -1 when p is inside edge i
};

template <class P>
Local<P> local_at(const std::vector<P>& ring, std::size_t i, const P& p) {
  const std::size_t n = ring.size();
  std::size_t j = (i + 1) % n;
  if (ring[i] == p) return {ring[(i + n - 1) % n], ring[j], static_cast<int>(i)};
  if (ring[j] == p) return {ring[i], ring[(j + 1) % n], static_cast<int>(j)};
  return {ring[i], ring[j], -1};
}

// A ring's bounding box: exact on the grid, conservatively widened doubles for rational rings
// (every box contains its ring). Overlap of boxes is then a safe filter for both; containment
// is one only on the grid, so rational rings skip it and go straight to the exact location.
struct Box {
  double xmin, xmax, ymin, ymax;
  bool contains(const Box& o) const { return xmin <= o.xmin && o.xmax <= xmax && ymin <= o.ymin && o.ymax <= ymax; }
};

template <class P>
Box box_of(const std::vector<P>& ring) {
  auto e = detail::make_sweep_edge(0, 0, ring[0], ring[0]);
  Box b{static_cast<double>(e.xmin), static_cast<double>(e.xmax), static_cast<double>(e.ymin), static_cast<double>(e.ymax)};
  for (const P& p : ring) {
    auto f = detail::make_sweep_edge(0, 0, p, p);
    b.xmin = std::min(b.xmin, static_cast<double>(f.xmin));
    b.xmax = std::max(b.xmax, static_cast<double>(f.xmax));
    b.ymin = std::min(b.ymin, static_cast<double>(f.ymin));
    b.ymax = std::max(b.ymax, static_cast<double>(f.ymax));
  }
  return b;
}

Error make_error(ErrorCode code, std::string message, int ring, int vertex) {
  Error e;
  e.code = code;
  e.message = std::move(message);
  e.ring = ring;
  e.vertex = vertex;
  return e;
}

std::string ring_name(int r) { return r == 0 ? "the outer ring (ring 0)" : "hole ring " + std::to_string(r); }

template <class P>
std::string edge_of(std::size_t i, const std::vector<P>& ring, int r) {
  return "edge " + edge_text(i, ring.size()) + " of ring " + std::to_string(r);
}

template <class P>
struct Touch {
  int r, s;  // r < s
  std::size_t i, j;  // edge of ring r, edge of ring s
  P p;
};

// Steps 1-3 of the file comment on rings that are each valid on their own; `ccw` is each ring's
// stored orientation.
template <class P>
std::optional<Error> check_rings_together(const std::vector<std::vector<P>>& rings, const std::vector<bool>& ccw) {
  using Ring = std::vector<P>;
  const int count = static_cast<int>(rings.size());

  // 1. Edges of different rings may only touch at isolated points.
  std::vector<decltype(detail::make_sweep_edge(0, 0, rings[0][0], rings[0][0]))> edges;
  for (int r = 0; r < count; ++r) {
    const Ring& ring = rings[r];
    for (std::size_t i = 0; i < ring.size(); ++i) {
      edges.push_back(detail::make_sweep_edge(r, i, ring[i], ring[(i + 1) % ring.size()]));
    }
  }
  std::optional<Error> found;
  std::vector<Touch<P>> touches;
  detail::sweep_edge_pairs(edges, [&](const auto& e, const auto& f) {
    if (e.ring == f.ring) return true;
    const auto& lo = e.ring < f.ring ? e : f;
    const auto& hi = e.ring < f.ring ? f : e;
    const auto m = detail::meet(lo.a, lo.b, hi.a, hi.b);
    if (m.kind == detail::Meet::Disjoint) return true;
    if (m.kind == detail::Meet::Touch) {
      touches.push_back({lo.ring, hi.ring, lo.index, hi.index, m.at});
      return true;
    }
    std::string a = edge_of(hi.index, rings[hi.ring], hi.ring), b = edge_of(lo.index, rings[lo.ring], lo.ring);
    found = make_error(ErrorCode::HoleCrossing,
                       m.kind == detail::Meet::Cross
                           ? a + " crosses " + b
                           : a + " overlaps " + b + " (rings may touch only at isolated points, not along a segment)",
                       hi.ring, static_cast<int>(hi.index));
    return false;
  });
  if (found) return found;

  // 2. Where two rings touch, neither may pass through the other; the wedges also tell on
  // which side of the other each ring lies.
  std::set<std::pair<int, int>> related;  // ring pairs whose sides a touch decided
  std::sort(touches.begin(), touches.end(), [](const Touch<P>& a, const Touch<P>& b) {
    if (a.s != b.s) return a.s < b.s;
    if (a.r != b.r) return a.r < b.r;
    if (a.j != b.j) return a.j < b.j;
    return a.i < b.i;
  });
  for (const Touch<P>& t : touches) {
    const Ring& ra = rings[t.r];
    const Ring& rb = rings[t.s];
    Local<P> la = local_at(ra, t.i, t.p), lb = local_at(rb, t.j, t.p);
    Side b1 = side_of(t.p, la.u, la.w, ccw[t.r], lb.u), b2 = side_of(t.p, la.u, la.w, ccw[t.r], lb.w);
    Side a1 = side_of(t.p, lb.u, lb.w, ccw[t.s], la.u), a2 = side_of(t.p, lb.u, lb.w, ccw[t.s], la.w);
    std::string where = " at " + point_text(t.p) + " (" + edge_of(t.j, rb, t.s) + " meets " + edge_of(t.i, ra, t.r) + ")";
    if (b1 == Side::Along || b2 == Side::Along || a1 == Side::Along || a2 == Side::Along) {
      return make_error(ErrorCode::HoleCrossing, "ring " + std::to_string(t.s) + " overlaps ring " +
                                                     std::to_string(t.r) + where,
                        t.s, lb.vertex);
    }
    if (b1 != b2 || a1 != a2) {
      return make_error(ErrorCode::HoleCrossing,
                        "ring " + std::to_string(t.s) + " crosses ring " + std::to_string(t.r) + where, t.s, lb.vertex);
    }
    if (t.r == 0 && b1 == Side::Outside) {
      return make_error(ErrorCode::HoleOutside, "hole ring " + std::to_string(t.s) +
                                                    " lies outside the outer ring, touching it" + where,
                        t.s, lb.vertex);
    }
    if (t.r > 0 && b1 == Side::Inside) {
      return make_error(ErrorCode::HoleOutside,
                        "hole ring " + std::to_string(t.s) + " lies inside hole ring " + std::to_string(t.r) +
                            " (holes may not nest), touching it" + where,
                        t.s, lb.vertex);
    }
    if (t.r > 0 && a1 == Side::Inside) {
      return make_error(ErrorCode::HoleOutside,
                        "hole ring " + std::to_string(t.r) + " lies inside hole ring " + std::to_string(t.s) +
                            " (holes may not nest), touching it" + where,
                        t.r, la.vertex);
    }
    related.insert({t.r, t.s});
  }

  // 3. Ring pairs that never touch: one vertex decides, exactly.
  for (int s = 1; s < count; ++s) {
    if (related.count({0, s})) continue;
    if (detail::locate_point(rings[0], rings[s][0]) != Location::Inside) {
      return make_error(ErrorCode::HoleOutside,
                        "hole ring " + std::to_string(s) + " is not inside the outer ring: its vertex 0 " +
                            point_text(rings[s][0]) + " lies outside it",
                        s, 0);
    }
  }
  std::vector<Box> boxes;
  std::vector<int> order;
  for (int r = 0; r < count; ++r) boxes.push_back(box_of(rings[r]));
  for (int r = 1; r < count; ++r) order.push_back(r);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return boxes[a].xmin < boxes[b].xmin; });
  for (std::size_t k = 0; k < order.size(); ++k) {
    for (std::size_t l = k + 1; l < order.size() && boxes[order[l]].xmin <= boxes[order[k]].xmax; ++l) {
      int r = std::min(order[k], order[l]), s = std::max(order[k], order[l]);
      if (related.count({r, s})) continue;
      for (auto [outer, inner] : {std::pair{r, s}, std::pair{s, r}}) {
        const bool may_contain = !std::is_same_v<P, Point> || boxes[outer].contains(boxes[inner]);
        if (may_contain &&
            detail::locate_point(rings[outer], rings[inner][0]) == Location::Inside) {
          return make_error(ErrorCode::HoleOutside,
                            ring_name(inner) + " lies inside " + ring_name(outer) +
                                " (holes may not nest): its vertex 0 " + point_text(rings[inner][0]) +
                                " is inside it",
                            inner, 0);
        }
      }
    }
  }
  return std::nullopt;
}

}  // namespace

Result<PolygonWithHoles> PolygonWithHoles::from_rings(std::vector<Ring> rings) {
  if (rings.empty()) return make_error(ErrorCode::EmptyRing, "no outer ring", 0, -1);
  const int count = static_cast<int>(rings.size());
  std::vector<Polygon> valid;
  std::vector<bool> ccw(rings.size());
  valid.reserve(rings.size());
  for (int r = 0; r < count; ++r) {
    Result<Polygon> p = Polygon::from_ring(rings[r]);
    if (!p) {
      Error e = p.error();
      e.ring = r;
      return e;
    }
    ccw[r] = msum::is_counter_clockwise(rings[r]);
    valid.push_back(std::move(p).value());
  }

  PolygonWithHoles out(std::move(valid[0]));
  for (int r = 1; r < count; ++r) out.holes_.push_back(valid[r].reversed());
  if (count == 1) return out;
  if (auto e = check_rings_together(rings, ccw)) return *e;
  return out;
}

Result<RatPolygonWithHoles> from_rat_rings(std::vector<RatRing> rings) {
  if (rings.empty()) return make_error(ErrorCode::EmptyRing, "no outer ring", 0, -1);
  const int count = static_cast<int>(rings.size());
  std::vector<RatRing> valid;
  std::vector<bool> ccw(rings.size());
  valid.reserve(rings.size());
  for (int r = 0; r < count; ++r) {
    Result<RatRing> ring = detail::validate_rat_ring(rings[r]);
    if (!ring) {
      Error e = ring.error();
      e.ring = r;
      return e;
    }
    ccw[r] = msum::is_counter_clockwise(rings[r]);
    valid.push_back(std::move(ring).value());
  }
  if (count > 1)
    if (auto e = check_rings_together(rings, ccw)) return *e;
  RatPolygonWithHoles out;
  out.outer = std::move(valid[0]);
  for (int r = 1; r < count; ++r) {
    RatRing& h = valid[r];
    std::reverse(h.begin(), h.end());
    std::rotate(h.begin(), h.end() - 1, h.end());  // clockwise, vertex 0 kept first
    out.holes.push_back(std::move(h));
  }
  return out;
}

}  // namespace msum
