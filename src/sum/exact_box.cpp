// SPDX-License-Identifier: Apache-2.0
// Boxes that enclose exact rings: double approximations widened past their error.
#include <algorithm>
#include <cmath>

#include "msum/error.hpp"
#include "sum/exact_box.hpp"

namespace msum::detail {

void Box::add(const RatRing& ring) {
  for (const RatPoint& p : ring) {
    xlo = std::min(xlo, p.fx());
    xhi = std::max(xhi, p.fx());
    ylo = std::min(ylo, p.fy());
    yhi = std::max(yhi, p.fy());
  }
}

Box Box::widened() const {
  // Approximations are within 2^-51 relative of the exact values: widen by a relative 2^-40.
  const double mx = (std::fabs(xlo) + std::fabs(xhi)) * 0x1p-40 + 0x1p-1000;
  const double my = (std::fabs(ylo) + std::fabs(yhi)) * 0x1p-40 + 0x1p-1000;
  return {xlo - mx, xhi + mx, ylo - my, yhi + my};
}

Box box_of(const RatRing& ring) {
  Box b;
  b.add(ring);
  return b.widened();
}

Box box_of(const std::vector<RatRing>& rings) {
  Box b;
  for (const RatRing& r : rings) b.add(r);
  return b.widened();
}

}  // namespace msum::detail
