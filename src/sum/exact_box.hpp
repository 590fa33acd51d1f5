// SPDX-License-Identifier: Apache-2.0
// Private: what the union algorithms share: boxes around exact rings and map sizes.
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

/// The size of a planar map built by a union, for SumStats.
struct ArrangementSize {
  std::size_t vertices = 0, edges = 0, faces = 0;
};

}  // namespace msum::detail
