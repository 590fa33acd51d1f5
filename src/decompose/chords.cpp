// SPDX-License-Identifier: Apache-2.0
// Exact ray shooting: where a chord from a boundary point first meets the boundary or a chord.
//
// Steps, for the open ray from p through t and each closed segment [a, b] not incident to p:
// (1) the orientations of a and b against the line pt reject a segment strictly on one side;
// (2) a segment on the line contributes its endpoints that lie ahead of p; an endpoint on the
//     line contributes itself if ahead; (3) a segment that properly straddles the line is met
//     ahead of p exactly when orientation(p, a, b) has the sign of orientation(p, t, b); it is
//     skipped when it does not separate p from the best point so far, otherwise the crossing is
//     constructed exactly (kernel line_intersection, degree 3 over degree 2).
// Points on the ray are ordered by one coordinate comparison (degree 1): along x when the ray
// is not vertical, else along y. Complexity O(m) predicates for m segments.
// Used by the slab and angle-bisector decompositions (paper Section 3.3).
#include <optional>

#include "decompose/decompose_internal.hpp"

namespace msum::decompose_detail {

namespace {

class RayShooter {
 public:
  RayShooter(const RatPoint& from, const RatPoint& toward) : p_(from), t_(toward) {
    sx_ = compare_x(t_, p_);
    sy_ = compare_y(t_, p_);
    MSUM_CHECK(sx_ != Sign::Zero || sy_ != Sign::Zero);
  }

  void visit(const Segment& s) {
    const RatPoint& a = s.a;
    const RatPoint& b = s.b;
    if (a == p_ || b == p_) return;
    const Sign oa = orientation(p_, t_, a);
    const Sign ob = orientation(p_, t_, b);
    if (oa != Sign::Zero && oa == ob) return;
    if (oa == Sign::Zero || ob == Sign::Zero) {
      if (oa == Sign::Zero && ahead(a)) consider(a);
      if (ob == Sign::Zero && ahead(b)) consider(b);
      return;
    }
    // a and b strictly on opposite sides of the ray's line.
    const Sign side_p = orientation(a, b, p_);
    if (side_p == Sign::Zero) return;  // the lines meet at p itself
    if (side_p != ob) return;          // met behind p: t = cross(a-p, b-p) / cross(d, b-a), and
                                       // orientation(a, b, p) = orientation(p, a, b)
    if (best_) {
      const Sign side_best = orientation(a, b, *best_);
      if (side_best == side_p || side_best == Sign::Zero) return;  // not nearer than the best
    }
    best_ = line_intersection(p_, t_, a, b);
  }

  const std::optional<RatPoint>& best() const { return best_; }

 private:
  // Negative when q1 comes before q2 along the ray's direction.
  Sign order(const RatPoint& q1, const RatPoint& q2) const {
    if (sx_ != Sign::Zero) return sx_ == Sign::Positive ? compare_x(q1, q2) : compare_x(q2, q1);
    return sy_ == Sign::Positive ? compare_y(q1, q2) : compare_y(q2, q1);
  }
  bool ahead(const RatPoint& q) const { return order(p_, q) == Sign::Negative; }
  void consider(const RatPoint& q) {
    if (!best_ || order(q, *best_) == Sign::Negative) best_ = q;
  }

  RatPoint p_, t_;
  Sign sx_ = Sign::Zero, sy_ = Sign::Zero;
  std::optional<RatPoint> best_;
};

}  // namespace

RatPoint shoot_ray(const RatPoint& from, const RatPoint& toward, const std::vector<Segment>& boundary,
                   const std::vector<Segment>& chords) {
  RayShooter shooter(from, toward);
  for (const Segment& s : boundary) shooter.visit(s);
  for (const Segment& s : chords) shooter.visit(s);
  MSUM_CHECK(shooter.best().has_value());
  return *shooter.best();
}

}  // namespace msum::decompose_detail
