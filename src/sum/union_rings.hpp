// SPDX-License-Identifier: Apache-2.0
// Private: the pieces shared by the union algorithms (rings through an arrangement, assembly).
#pragma once

#include <cmath>
#include <vector>

#include "msum/arrangement.hpp"
#include "msum/sum.hpp"

namespace msum::detail {

/// A box that encloses exact points (their double approximations, widened past their error).
struct Box {
  double xlo = INFINITY, xhi = -INFINITY, ylo = INFINITY, yhi = -INFINITY;
  void add(const RatRing& ring);
  Box widened() const;
  bool contains(double x, double y) const { return x >= xlo && x <= xhi && y >= ylo && y <= yhi; }
  bool disjoint(const Box& o) const { return xhi < o.xlo || o.xhi < xlo || yhi < o.ylo || o.yhi < ylo; }
};
Box box_of(const RatRing& ring);
Box box_of(const std::vector<RatRing>& rings);

/// Boundary of the region covered by `rings` (each ring counts +1 inside when counter-clockwise,
/// so polygons with clockwise holes count 1 inside and 0 in their holes), as rings with the
/// interior on the left, collinear vertices removed. Reports the size of the arrangement it built.
struct ArrangementSize {
  std::size_t vertices = 0, edges = 0, faces = 0;
};
std::vector<RatRing> union_rings(const std::vector<const RatRing*>& rings, ArrangementSize* size = nullptr);

/// The boundary cycles of an arrangement as rings of points.
std::vector<RatRing> boundary_rings(const Arrangement& arrangement);

/// Counter-clockwise rings become outer boundaries and each clockwise ring a hole of the smallest
/// outer ring that contains it; the result is canonical.
std::vector<RatPolygonWithHoles> assemble_polygons(std::vector<RatRing> rings);

}  // namespace msum::detail
