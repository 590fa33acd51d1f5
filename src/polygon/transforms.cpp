// SPDX-License-Identifier: Apache-2.0
// Rigid motions of exact polygon sets: translation, point reflection, mirror, quarter turns.
#include "msum/polygon.hpp"

namespace msum {

namespace {

template <class F>
RatPolygonSet map_points(const RatPolygonSet& a, F f) {
  RatPolygonSet out = a;
  for (RatPolygonWithHoles& p : out) {
    for (RatPoint& v : p.outer) v = f(v);
    for (RatRing& h : p.holes)
      for (RatPoint& v : h) v = f(v);
  }
  canonicalize(out);  // a mirror reverses orientations; canonicalize restores them
  return out;
}

}  // namespace

RatPolygonSet translated(const RatPolygonSet& a, const RatPoint& offset) {
  return map_points(a, [&](const RatPoint& v) { return v + offset; });
}

RatPolygonSet negated(const RatPolygonSet& a) {
  return map_points(a, [](const RatPoint& v) { return RatPoint(-v.x(), -v.y()); });
}

RatPolygonSet mirrored(const RatPolygonSet& a) {
  return map_points(a, [](const RatPoint& v) { return RatPoint(-v.x(), v.y()); });
}

RatPolygonSet rotated_90(const RatPolygonSet& a, int quarter_turns) {
  switch (((quarter_turns % 4) + 4) % 4) {
    case 1: return map_points(a, [](const RatPoint& v) { return RatPoint(-v.y(), v.x()); });
    case 2: return negated(a);
    case 3: return map_points(a, [](const RatPoint& v) { return RatPoint(v.y(), -v.x()); });
    default: return map_points(a, [](const RatPoint& v) { return v; });
  }
}

}  // namespace msum
