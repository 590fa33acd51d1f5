// SPDX-License-Identifier: Apache-2.0
// Polygon containment: the inner-fit region {t : Q + t inside P}, exact fits included (paper Section 1).
//
// Q + t lies in the closed set P exactly when it misses the open complement of P; framed by a box
// B wider than Q on every side, that is: t is a free placement of the robot Q among the obstacle
// B \ P, and Q + t is inside B. The frame is thicker than Q, so no free placement is both inside
// and outside it: the inner-fit region is the free space's enclosed components.
#include "msum/apps.hpp"
#include "msum/boolean.hpp"

namespace msum {

namespace {

struct Box {
  mpq_class lo_x, lo_y, hi_x, hi_y;
};

Box box_of(const RatPolygonSet& set) {
  Box b;
  bool first = true;
  for (const RatPolygonWithHoles& p : set) {
    for (const RatPoint& v : p.outer) {
      const mpq_class x = v.x(), y = v.y();
      if (first || x < b.lo_x) b.lo_x = x;
      if (first || x > b.hi_x) b.hi_x = x;
      if (first || y < b.lo_y) b.lo_y = y;
      if (first || y > b.hi_y) b.hi_y = y;
      first = false;
    }
  }
  return b;
}

}  // namespace

std::optional<RatPoint> Containment::one() const {
  std::optional<RatPoint> best;
  auto offer = [&](const RatPoint& p) {
    if (!best || RatPointLess{}(p, *best)) best = p;
  };
  for (const RatPolygonWithHoles& p : region) offer(p.outer.front());  // canonical: its smallest vertex
  for (const auto& s : degenerate.segments) offer(s.first);
  for (const RatPoint& p : degenerate.points) offer(p);
  return best;
}

Result<Containment> containment(const RatPolygonSet& p, const RatPolygonSet& q, const SumOptions& options) {
  Containment out;
  if (p.empty() || q.empty()) return out;
  const Box bp = box_of(p), bq = box_of(q);
  const mpq_class margin = (bq.hi_x - bq.lo_x) + (bq.hi_y - bq.lo_y) + 1;  // more than Q's diameter
  const RatPoint lo(bp.lo_x - margin, bp.lo_y - margin), hi(bp.hi_x + margin, bp.hi_y + margin);
  const RatPolygonSet frame = complement_in_box(p, lo, hi);
  auto space = configuration_space(frame, q, options);
  if (!space) return space.error();
  out.space = std::move(space.value());
  const FreeSpace free(out.space);
  out.region = free.enclosed_region();
  out.degenerate = free.enclosed_degenerate();
  return out;
}

}  // namespace msum
