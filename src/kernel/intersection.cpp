// SPDX-License-Identifier: Apache-2.0
// Exact segment intersection: classification by orientations, exact construction of the point.
#include <utility>

#include "msum/error.hpp"
#include "kernel/counting.hpp"
#include "kernel/exact_coords.hpp"

namespace msum {

namespace {

__extension__ typedef __int128 i128;

// Small integer inputs (|c| < 2^36): denominators < 2^75 and numerators < 2^114, in __int128.
RatPoint small_line_intersection(const RatPoint& a, const RatPoint& b, const RatPoint& c, const RatPoint& d) {
  const i128 abx = b.ix() - a.ix(), aby = b.iy() - a.iy();
  const i128 cdx = d.ix() - c.ix(), cdy = d.iy() - c.iy();
  const i128 acx = c.ix() - a.ix(), acy = c.iy() - a.iy();
  i128 den = abx * cdy - aby * cdx;
  MSUM_CHECK(den != 0);
  i128 t = acx * cdy - acy * cdx;  // p = a + (t / den) (b - a)
  i128 nx = static_cast<i128>(a.ix()) * den + t * abx;
  i128 ny = static_cast<i128>(a.iy()) * den + t * aby;
  return RatPoint::homogeneous(nx, ny, den);
}

// Collinear segments [a, b] and [c, d]: the lexicographic ends lo, hi of their common part; the
// result is compare_xy(lo, hi) (Positive: no common point).
Sign collinear_overlap(const RatPoint& a, const RatPoint& b, const RatPoint& c, const RatPoint& d,
                       const RatPoint** lo, const RatPoint** hi) {
  const RatPoint& lo1 = compare_xy(a, b) == Sign::Negative ? a : b;
  const RatPoint& hi1 = &lo1 == &a ? b : a;
  const RatPoint& lo2 = compare_xy(c, d) == Sign::Negative ? c : d;
  const RatPoint& hi2 = &lo2 == &c ? d : c;
  *lo = compare_xy(lo1, lo2) == Sign::Negative ? &lo2 : &lo1;
  *hi = compare_xy(hi1, hi2) == Sign::Negative ? &hi1 : &hi2;
  return compare_xy(**lo, **hi);
}

}  // namespace

RatPoint line_intersection(const RatPoint& a, const RatPoint& b, const RatPoint& c, const RatPoint& d) {
  detail::count_construction();
  if (a.is_small() && b.is_small() && c.is_small() && d.is_small()) return small_line_intersection(a, b, c, d);
  // In GMP rationals, the small inputs read in place; intermediate values in per-thread scratch.
  const detail::ExactCoords ea(a), eb(b), ec(c), ed(d);
  struct Scratch {
    mpq_class abx, aby, cdx, cdy, acx, acy, den, t;
  };
  thread_local Scratch s;
  mpq_sub(s.abx.get_mpq_t(), eb.q(0), ea.q(0));
  mpq_sub(s.aby.get_mpq_t(), eb.q(1), ea.q(1));
  mpq_sub(s.cdx.get_mpq_t(), ed.q(0), ec.q(0));
  mpq_sub(s.cdy.get_mpq_t(), ed.q(1), ec.q(1));
  mpq_sub(s.acx.get_mpq_t(), ec.q(0), ea.q(0));
  mpq_sub(s.acy.get_mpq_t(), ec.q(1), ea.q(1));
  s.den = s.abx * s.cdy - s.aby * s.cdx;
  MSUM_CHECK(sgn(s.den) != 0);
  s.t = (s.acx * s.cdy - s.acy * s.cdx) / s.den;  // p = a + t (b - a)
  mpq_class x = s.t * s.abx, y = s.t * s.aby;
  mpq_add(x.get_mpq_t(), x.get_mpq_t(), ea.q(0));
  mpq_add(y.get_mpq_t(), y.get_mpq_t(), ea.q(1));
  return RatPoint(std::move(x), std::move(y), RatPoint::Canonical{});
}

bool segments_intersect(const RatPoint& a, const RatPoint& b, const RatPoint& c, const RatPoint& d) {
  Sign o1 = orientation(a, b, c), o2 = orientation(a, b, d);
  if (o1 != Sign::Zero && o1 == o2) return false;
  Sign o3 = orientation(c, d, a), o4 = orientation(c, d, b);
  if (o3 != Sign::Zero && o3 == o4) return false;
  if (o1 == Sign::Zero && o2 == Sign::Zero) {
    const RatPoint *lo, *hi;
    return collinear_overlap(a, b, c, d, &lo, &hi) != Sign::Positive;
  }
  return true;
}

SegmentIntersection intersect_segments(const RatPoint& a, const RatPoint& b, const RatPoint& c,
                                       const RatPoint& d) {
  SegmentIntersection r;
  Sign o1 = orientation(a, b, c), o2 = orientation(a, b, d);
  if (o1 != Sign::Zero && o1 == o2) return r;
  Sign o3 = orientation(c, d, a), o4 = orientation(c, d, b);
  if (o3 != Sign::Zero && o3 == o4) return r;
  if (o1 == Sign::Zero && o2 == Sign::Zero) {
    const RatPoint *lo, *hi;
    const Sign s = collinear_overlap(a, b, c, d, &lo, &hi);
    if (s == Sign::Positive) return r;
    r.first = *lo;
    if (s == Sign::Zero) {
      r.kind = SegmentMeet::Point;
    } else {
      r.kind = SegmentMeet::Overlap;
      r.second = *hi;
    }
    return r;
  }
  r.kind = SegmentMeet::Point;
  if (o1 == Sign::Zero) {
    r.first = c;
  } else if (o2 == Sign::Zero) {
    r.first = d;
  } else if (o3 == Sign::Zero) {
    r.first = a;
  } else if (o4 == Sign::Zero) {
    r.first = b;
  } else {
    r.first = line_intersection(a, b, c, d);
  }
  return r;
}

}  // namespace msum
