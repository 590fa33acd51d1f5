// SPDX-License-Identifier: Apache-2.0
// Polygon separation: the least translation after which P and Q + v have disjoint interiors (paper Section 1).
//
// int(P) and int(Q + v) overlap exactly when v lies in int(P) + (-Q): the placements forbidden to
// the robot Q among the obstacle P. The penetration depth is the distance from the origin to the
// closed free space, reached on the boundary of P + (-Q) or on its tight set; along a direction
// it is where the ray from the origin first meets the free space. Both are exact: the nearest
// point of a segment and the crossing of a ray are rational.
#include "msum/apps.hpp"

namespace msum {

namespace {

Separation finish(ConfigurationSpace space, RatPoint v, bool overlapping) {
  Separation out;
  out.overlapping = overlapping;
  out.length2 = v.x() * v.x() + v.y() * v.y();
  out.vector = std::move(v);
  out.space = std::move(space);
  return out;
}

}  // namespace

Result<Separation> separation(const RatPolygonSet& p, const RatPolygonSet& q, const SumOptions& options) {
  auto space = configuration_space(p, q, options);
  if (!space) return space.error();
  const FreeSpace free(space.value());
  const RatPoint origin(0, 0);
  const bool overlapping = !free.contains(origin);
  RatPoint v = overlapping ? free.nearest(origin) : origin;
  return finish(std::move(space.value()), std::move(v), overlapping);
}

Result<Separation> separation_along(const RatPolygonSet& p, const RatPolygonSet& q, const RatPoint& d,
                                    const SumOptions& options) {
  auto space = configuration_space(p, q, options);
  if (!space) return space.error();
  const FreeSpace free(space.value());
  const RatPoint origin(0, 0);
  const bool overlapping = !free.contains(origin);
  const std::optional<mpq_class> t = free.first_free_along(origin, d);
  MSUM_CHECK(t.has_value());  // bounded forbidden polygons: the ray leaves them
  RatPoint v(*t * d.x(), *t * d.y());
  return finish(std::move(space.value()), std::move(v), overlapping);
}

}  // namespace msum
