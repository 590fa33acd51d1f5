// SPDX-License-Identifier: Apache-2.0
// Predicates for ray shooting: where two lines cross a horizontal line, compared exactly.
#include "kernel/counting.hpp"
#include "msum/error.hpp"
#include "msum/kernel.hpp"

namespace msum {

namespace {

// x of the line through a, b at height y: a.x + (y - a.y) (b.x - a.x) / (b.y - a.y).
mpq_class x_at(const RatPoint& a, const RatPoint& b, const mpq_class& y) {
  const mpq_class dy = b.y() - a.y();
  MSUM_CHECK(sgn(dy) != 0);
  return a.x() + (y - a.y()) * (b.x() - a.x()) / dy;
}

}  // namespace

Sign compare_x_at_y(const RatPoint& a0, const RatPoint& a1, const RatPoint& b0, const RatPoint& b1, const RatPoint& p) {
  detail::count_exact();
  return sign_of(x_at(a0, a1, p.y()) - x_at(b0, b1, p.y()));
}

}  // namespace msum
