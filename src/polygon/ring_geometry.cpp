// SPDX-License-Identifier: Apache-2.0
// Exact grid-segment meeting, ray membership and crossing-number point location on grid rings;
// the same meeting and ray tests on rational points for the exact rational validation.
#include <cmath>
#include <limits>

#include "polygon/ring_geometry_internal.hpp"

namespace msum::detail {

namespace {

// Order of two points collinear with the non-degenerate segment [a, b] along its line: by x when
// the segment is not vertical, else by y.
Sign compare_along(const Point& a, const Point& b, const Point& u, const Point& v) {
  return a.x != b.x ? sign_of(u.x - v.x) : sign_of(u.y - v.y);
}
Sign compare_along(const RatPoint& a, const RatPoint& b, const RatPoint& u, const RatPoint& v) {
  return compare_x(a, b) != Sign::Zero ? compare_x(u, v) : compare_y(u, v);
}

// The meeting of [a, b] and [c, d] for grid or rational points: four orientations; collinear
// segments compare their intervals along the common line.
template <class P, class R>
R meet_of(const P& a, const P& b, const P& c, const P& d) {
  const Sign o1 = orientation(a, b, c), o2 = orientation(a, b, d);
  const Sign o3 = orientation(c, d, a), o4 = orientation(c, d, b);
  if (o1 == Sign::Zero && o2 == Sign::Zero) {
    auto cmp = [&](const P& u, const P& v) { return compare_along(a, b, u, v); };
    const P* a0 = &a;
    const P* a1 = &b;
    const P* c0 = &c;
    const P* c1 = &d;
    if (cmp(*a0, *a1) == Sign::Positive) std::swap(a0, a1);
    if (cmp(*c0, *c1) == Sign::Positive) std::swap(c0, c1);
    const P* lo = cmp(*a0, *c0) == Sign::Negative ? c0 : a0;
    const P* hi = cmp(*a1, *c1) == Sign::Negative ? a1 : c1;
    const Sign s = cmp(*lo, *hi);
    if (s == Sign::Positive) return {};
    if (s == Sign::Negative) return {Meet::Overlap, {}};
    return {Meet::Touch, *lo};  // a single common point: an endpoint
  }
  if (static_cast<int>(o1) * static_cast<int>(o2) > 0) return {};
  if (static_cast<int>(o3) * static_cast<int>(o4) > 0) return {};
  // The segments share exactly one point.
  if (o1 == Sign::Zero) return {Meet::Touch, c};
  if (o2 == Sign::Zero) return {Meet::Touch, d};
  if (o3 == Sign::Zero) return {Meet::Touch, a};
  if (o4 == Sign::Zero) return {Meet::Touch, b};
  return {Meet::Cross, {}};
}

}  // namespace

MeetResult meet(const Point& a, const Point& b, const Point& c, const Point& d) {
  return meet_of<Point, MeetResult>(a, b, c, d);
}

RatMeetResult meet(const RatPoint& a, const RatPoint& b, const RatPoint& c, const RatPoint& d) {
  return meet_of<RatPoint, RatMeetResult>(a, b, c, d);
}

bool on_ray(const Point& p, const Point& r, const Point& q) {
  if (orientation(p, r, q) != Sign::Zero) return false;
  auto same = [](Coord u, Coord v) { return (u > 0) == (v > 0) && (u < 0) == (v < 0); };
  return same(q.x - p.x, r.x - p.x) && same(q.y - p.y, r.y - p.y);
}

Location locate_point(const Ring& ring, const Point& p) {
  bool inside = false;
  const std::size_t n = ring.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Point& a = ring[i];
    const Point& b = ring[(i + 1) % n];
    Sign o = orientation(a, b, p);
    if (o == Sign::Zero && std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) &&
        std::min(a.y, b.y) <= p.y && p.y <= std::max(a.y, b.y)) {
      return Location::Boundary;
    }
    // Half-open rule: an edge counts when it straddles the horizontal line y = p.y with one end
    // strictly above, and crosses it to the right of p.
    bool a_above = a.y > p.y, b_above = b.y > p.y;
    if (a_above == b_above) continue;
    if (b_above ? o == Sign::Positive : o == Sign::Negative) inside = !inside;
  }
  return inside ? Location::Inside : Location::Outside;
}

bool on_ray(const RatPoint& p, const RatPoint& r, const RatPoint& q) {
  if (orientation(p, r, q) != Sign::Zero) return false;
  return compare_x(q, p) == compare_x(r, p) && compare_y(q, p) == compare_y(r, p);
}

RatSweepEdge make_sweep_edge(int ring, std::size_t index, const RatPoint& a, const RatPoint& b) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  // Relative 2^-50 covers the 2^-51 bound of RatPoint and the rounding of this product;
  // 2^-1000 covers values under the normal range.
  auto lower = [](double v) {
    if (!std::isfinite(v)) return v > 0 ? std::numeric_limits<double>::max() : -kInf;
    return v - std::fabs(v) * 0x1p-50 - 0x1p-1000;
  };
  auto upper = [](double v) {
    if (!std::isfinite(v)) return v < 0 ? std::numeric_limits<double>::lowest() : kInf;
    return v + std::fabs(v) * 0x1p-50 + 0x1p-1000;
  };
  RatSweepEdge e;
  e.ring = ring;
  e.index = index;
  e.a = a;
  e.b = b;
  e.xmin = lower(std::min(a.fx(), b.fx()));
  e.xmax = upper(std::max(a.fx(), b.fx()));
  e.ymin = lower(std::min(a.fy(), b.fy()));
  e.ymax = upper(std::max(a.fy(), b.fy()));
  return e;
}

std::string point_text(const RatPoint& p) {
  auto text = [](mpq_class v) {
    v.canonicalize();
    return v.get_str();
  };
  return "(" + text(p.x()) + ", " + text(p.y()) + ")";
}

std::string point_text(const Point& p) { return "(" + std::to_string(p.x) + ", " + std::to_string(p.y) + ")"; }

std::string edge_text(std::size_t i, std::size_t n) { return std::to_string(i) + "-" + std::to_string((i + 1) % n); }

}  // namespace msum::detail
