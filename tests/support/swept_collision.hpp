// SPDX-License-Identifier: Apache-2.0
// An independent exact checker for motion plans: the robot swept along a segment, as convex
// pieces, against the obstacles, with plain GMP rationals (none of msum's kernel or sums).
#pragma once

#include <vector>

#include "msum/polygon.hpp"

namespace msum::test {

/// Triangles of a simple ring (either orientation) by ear clipping, each counter-clockwise.
/// O(n^3); for test scenes. Collinear vertices are allowed.
std::vector<RatRing> ear_triangles(const RatRing& ring);

/// The robot (polygons without holes, relative to its reference point) and obstacles (polygons
/// without holes), cut into triangles once.
class SweptCollision {
 public:
  SweptCollision(const RatPolygonSet& robot, const RatPolygonSet& obstacles);
  /// The robot swept from placement a to placement b (every placement on [a, b]) overlaps some
  /// obstacle's interior: some robot triangle's sweep (the hull of it at a and at b) and some
  /// obstacle triangle have intersecting interiors, decided by separating axes (the edge normals
  /// of both convex sets; the sweep's edges are its triangle's edges and two parallel to b - a).
  bool overlaps(const RatPoint& a, const RatPoint& b) const;
  bool overlaps(const RatPoint& z) const { return overlaps(z, z); }

 private:
  std::vector<RatRing> robot_, obstacles_;
};

}  // namespace msum::test
