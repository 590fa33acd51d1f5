// SPDX-License-Identifier: Apache-2.0
// Predicates for ray shooting: where two lines cross a horizontal line, compared exactly.
//
// At height y the line through a0, a1 has x = (a0.x da + (y - a0.y)(a1.x - a0.x)) / da with
// da = a1.y - a0.y, so sign(x_a - x_b) = sign(N_a db - N_b da) sign(da db). Small integer points
// (|c| < 2^36) evaluate that in __int128 exactly: |N| < 2^75 and |N db| < 2^112. Others try the
// same expression in doubles with a forward error bound, then exact rationals.
#include <cmath>

#include "kernel/counting.hpp"
#include "msum/error.hpp"
#include "msum/kernel.hpp"

namespace msum {

namespace {

using detail::Int128;

// x of the line through a, b at height y: a.x + (y - a.y) (b.x - a.x) / (b.y - a.y).
mpq_class x_at(const RatPoint& a, const RatPoint& b, const mpq_class& y) {
  const mpq_class dy = b.y() - a.y();
  MSUM_CHECK(sgn(dy) != 0);
  return a.x() + (y - a.y()) * (b.x() - a.x()) / dy;
}

Sign product_sign(Sign a, Sign b) { return a == Sign::Zero || b == Sign::Zero ? Sign::Zero : a == b ? Sign::Positive : Sign::Negative; }

}  // namespace

Sign compare_x_at_y(const RatPoint& a0, const RatPoint& a1, const RatPoint& b0, const RatPoint& b1, const RatPoint& p) {
  const Sign sa = compare_y(a1, a0), sb = compare_y(b1, b0);
  MSUM_CHECK(sa != Sign::Zero && sb != Sign::Zero);
  const Sign denominators = product_sign(sa, sb);
  if (a0.is_small() && a1.is_small() && b0.is_small() && b1.is_small() && p.is_small()) {
    detail::count_filtered();
    const Int128 da = Int128(a1.iy()) - a0.iy(), db = Int128(b1.iy()) - b0.iy();
    const Int128 na = Int128(a0.ix()) * da + (Int128(p.iy()) - a0.iy()) * (Int128(a1.ix()) - a0.ix());
    const Int128 nb = Int128(b0.ix()) * db + (Int128(p.iy()) - b0.iy()) * (Int128(b1.ix()) - b0.ix());
    return product_sign(sign_of(na * db - nb * da), denominators);
  }
  if (a0.filterable() && a1.filterable() && b0.filterable() && b1.filterable() && p.filterable()) {
    // Each input double is within 2^-51 relative of its value; the expression has at most three
    // factors of one or two terms each and five roundings more, so its error is below
    // 2^-45 times the same expression evaluated on absolute values (m below).
    const double da = a1.fy() - a0.fy(), db = b1.fy() - b0.fy();
    const double ma = std::fabs(a1.fy()) + std::fabs(a0.fy()), mb = std::fabs(b1.fy()) + std::fabs(b0.fy());
    const double ta = (p.fy() - a0.fy()) * (a1.fx() - a0.fx()), tb = (p.fy() - b0.fy()) * (b1.fx() - b0.fx());
    const double mta = (std::fabs(p.fy()) + std::fabs(a0.fy())) * (std::fabs(a1.fx()) + std::fabs(a0.fx()));
    const double mtb = (std::fabs(p.fy()) + std::fabs(b0.fy())) * (std::fabs(b1.fx()) + std::fabs(b0.fx()));
    const double d = (a0.fx() * da + ta) * db - (b0.fx() * db + tb) * da;
    const double m = (std::fabs(a0.fx()) * ma + mta) * mb + (std::fabs(b0.fx()) * mb + mtb) * ma;
    if (std::isfinite(m) && std::fabs(d) > 0x1p-45 * m) {
      detail::count_filtered();
      return product_sign(d > 0 ? Sign::Positive : Sign::Negative, denominators);
    }
  }
  detail::count_exact();
  return sign_of(x_at(a0, a1, p.y()) - x_at(b0, b1, p.y()));
}

}  // namespace msum
