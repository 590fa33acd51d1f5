// SPDX-License-Identifier: Apache-2.0
// Filtered exact predicates: orientation, comparisons, dot sign, angle order, point on segment.
//
// Each predicate tries, in order: the __int128 path when every input is a small integer point
// (exact, no filter needed), a double evaluation with a forward error bound, and the exact GMP
// evaluation. Bounds are stated per predicate.
#include <cmath>
#include <optional>

#include "msum/kernel.hpp"

namespace msum {

namespace {

__extension__ typedef __int128 i128;
__extension__ typedef unsigned __int128 u128;

// Unit roundoff u = 2^-53. Inputs carry relative error <= 4u (RatPoint's invariant).
// orientation: det = (bx-ax)(cy-ay) - (by-ay)(cx-ax). With S = |ax|+|bx| etc., each difference
// has absolute error <= 5.01u S, each product <= 11.1u S S', the final difference <= 12.2u M
// where M = (|ax|+|bx|)(|ay|+|cy|) + (|ay|+|by|)(|ax|+|cx|). We use 16u M = 2^-49 M.
constexpr double kOrientBound = 0x1p-49;
// Degree-1 comparisons: |fa - a| <= 4u|a|, and the subtraction adds u: decided when
// |fa - fb| > 8u (|fa| + |fb|) = 2^-50 (|fa| + |fb|).
constexpr double kCompareBound = 0x1p-50;
// Below this, the products of the orientation and dot filters may have lost relative accuracy
// to underflow: the filter then defers to the exact evaluation.
constexpr double kMinFilterMagnitude = 0x1p-960;

// Exact sign of (a1 - a0) x (b1 - b0) by cross-multiplication on the numerators and (positive)
// denominators: no gcd, scratch integers reused across calls.
Sign exact_cross(const RatPoint& a0, const RatPoint& a1, const RatPoint& b0, const RatPoint& b1) {
  ++predicate_counters().exact;
  thread_local mpz_class n1x, d1x, n1y, d1y, n2x, d2x, n2y, d2y, t, l, r;
  auto diff = [](const mpq_class& p, const mpq_class& q, mpz_class& num, mpz_class& den) {
    // p - q = (pn qd - qn pd) / (pd qd)
    mpz_mul(num.get_mpz_t(), p.get_num_mpz_t(), q.get_den_mpz_t());
    mpz_mul(t.get_mpz_t(), q.get_num_mpz_t(), p.get_den_mpz_t());
    mpz_sub(num.get_mpz_t(), num.get_mpz_t(), t.get_mpz_t());
    mpz_mul(den.get_mpz_t(), p.get_den_mpz_t(), q.get_den_mpz_t());
  };
  diff(a1.x(), a0.x(), n1x, d1x);
  diff(a1.y(), a0.y(), n1y, d1y);
  diff(b1.x(), b0.x(), n2x, d2x);
  diff(b1.y(), b0.y(), n2y, d2y);
  // sign(n1x n2y / (d1x d2y) - n1y n2x / (d1y d2x))
  mpz_mul(l.get_mpz_t(), n1x.get_mpz_t(), n2y.get_mpz_t());
  mpz_mul(t.get_mpz_t(), d1y.get_mpz_t(), d2x.get_mpz_t());
  mpz_mul(l.get_mpz_t(), l.get_mpz_t(), t.get_mpz_t());
  mpz_mul(r.get_mpz_t(), n1y.get_mpz_t(), n2x.get_mpz_t());
  mpz_mul(t.get_mpz_t(), d1x.get_mpz_t(), d2y.get_mpz_t());
  mpz_mul(r.get_mpz_t(), r.get_mpz_t(), t.get_mpz_t());
  return sign_of(mpz_cmp(l.get_mpz_t(), r.get_mpz_t()));
}

// |coords| < 2^36: differences < 2^37, products < 2^74, difference < 2^75.
Sign small_cross(const RatPoint& a0, const RatPoint& a1, const RatPoint& b0, const RatPoint& b1) {
  return sign_of(static_cast<i128>(a1.ix() - a0.ix()) * (b1.iy() - b0.iy()) -
                 static_cast<i128>(a1.iy() - a0.iy()) * (b1.ix() - b0.ix()));
}

// The degree-2 filter: the sign of the value approximated by `v` when |v| > 2^-49 m proves it
// (m the sum of absolute products, large enough not to have underflowed, inputs filterable).
std::optional<Sign> filter_degree2(double v, double m, bool filterable) {
  if (!filterable || !(m >= kMinFilterMagnitude)) return std::nullopt;
  const double bound = kOrientBound * m;
  if (v > bound || v < -bound) {
    ++predicate_counters().filtered;
    return v > 0 ? Sign::Positive : Sign::Negative;
  }
  return std::nullopt;
}

template <class Exact>
Sign filtered_compare(double fa, double fb, Exact exact) {
  double diff = fa - fb;
  double bound = kCompareBound * (std::fabs(fa) + std::fabs(fb));
  if (diff > bound) {
    ++predicate_counters().filtered;
    return Sign::Positive;
  }
  if (diff < -bound) {
    ++predicate_counters().filtered;
    return Sign::Negative;
  }
  ++predicate_counters().exact;
  return exact();
}

}  // namespace

Sign orientation(const Point& a, const Point& b, const Point& c) {
  // Inputs |c| < 2^32: differences < 2^33, products < 2^66, result < 2^67.
  i128 det = static_cast<i128>(b.x - a.x) * (c.y - a.y) - static_cast<i128>(b.y - a.y) * (c.x - a.x);
  return sign_of(det);
}

Sign orientation(const RatPoint& a, const RatPoint& b, const RatPoint& c) {
  if (a.is_small() && b.is_small() && c.is_small()) {
    ++predicate_counters().filtered;
    return small_cross(a, b, a, c);
  }
  const double det = (b.fx() - a.fx()) * (c.fy() - a.fy()) - (b.fy() - a.fy()) * (c.fx() - a.fx());
  const double m = (std::fabs(a.fx()) + std::fabs(b.fx())) * (std::fabs(a.fy()) + std::fabs(c.fy())) +
                   (std::fabs(a.fy()) + std::fabs(b.fy())) * (std::fabs(a.fx()) + std::fabs(c.fx()));
  const bool filterable = a.filterable() && b.filterable() && c.filterable();
  if (std::optional<Sign> s = filter_degree2(det, m, filterable)) return *s;
  if (filterable && (a == b || a == c || b == c)) {  // repeated points: zero without GMP
    ++predicate_counters().filtered;
    return Sign::Zero;
  }
  return exact_cross(a, b, a, c);
}

namespace detail {

// Canonical rationals: equality is a plain comparison of numerators and denominators, cheaper
// than the cross-multiplication of mpq_cmp (equal values are what the filter cannot decide).
Sign exact_compare(const mpq_class& x, const mpq_class& y) {
  return mpq_equal(x.get_mpq_t(), y.get_mpq_t()) ? Sign::Zero : sign_of(cmp(x, y));
}

Sign compare_x_filtered(const RatPoint& a, const RatPoint& b) {
  return filtered_compare(a.fx(), b.fx(), [&] { return exact_compare(a.x(), b.x()); });
}

Sign compare_y_filtered(const RatPoint& a, const RatPoint& b) {
  return filtered_compare(a.fy(), b.fy(), [&] { return exact_compare(a.y(), b.y()); });
}

}  // namespace detail

Sign dot_sign(const RatPoint& a, const RatPoint& b, const RatPoint& c) {
  if (a.is_small() && b.is_small() && c.is_small()) {
    i128 dot = static_cast<i128>(b.ix() - a.ix()) * (c.ix() - a.ix()) +
               static_cast<i128>(b.iy() - a.iy()) * (c.iy() - a.iy());
    return sign_of(dot);
  }
  // Same error analysis as orientation.
  const double dot = (b.fx() - a.fx()) * (c.fx() - a.fx()) + (b.fy() - a.fy()) * (c.fy() - a.fy());
  const double m = (std::fabs(a.fx()) + std::fabs(b.fx())) * (std::fabs(a.fx()) + std::fabs(c.fx())) +
                   (std::fabs(a.fy()) + std::fabs(b.fy())) * (std::fabs(a.fy()) + std::fabs(c.fy()));
  if (std::optional<Sign> s = filter_degree2(dot, m, a.filterable() && b.filterable() && c.filterable())) return *s;
  ++predicate_counters().exact;
  mpq_class e = (b.x() - a.x()) * (c.x() - a.x()) + (b.y() - a.y()) * (c.y() - a.y());
  return sign_of(e);
}

namespace {
// Upper half: angle in [0, pi). Vector v = p - o must be non-zero.
bool in_upper_half(const RatPoint& o, const RatPoint& p) {
  Sign dy = compare_y(p, o);
  return dy == Sign::Positive || (dy == Sign::Zero && compare_x(p, o) == Sign::Positive);
}
}  // namespace

Sign compare_angle(const RatPoint& o, const RatPoint& a, const RatPoint& b) {
  bool ua = in_upper_half(o, a), ub = in_upper_half(o, b);
  if (ua != ub) return ua ? Sign::Negative : Sign::Positive;
  // Same half-plane: b counter-clockwise of a means angle(a) < angle(b).
  return -orientation(o, a, b);
}

Sign cross_sign(const RatPoint& a0, const RatPoint& a1, const RatPoint& b0, const RatPoint& b1) {
  if (a0.is_small() && a1.is_small() && b0.is_small() && b1.is_small()) {
    ++predicate_counters().filtered;
    return small_cross(a0, a1, b0, b1);
  }
  // Same analysis as orientation.
  const double det = (a1.fx() - a0.fx()) * (b1.fy() - b0.fy()) - (a1.fy() - a0.fy()) * (b1.fx() - b0.fx());
  const double m = (std::fabs(a0.fx()) + std::fabs(a1.fx())) * (std::fabs(b0.fy()) + std::fabs(b1.fy())) +
                   (std::fabs(a0.fy()) + std::fabs(a1.fy())) * (std::fabs(b0.fx()) + std::fabs(b1.fx()));
  const bool filterable = a0.filterable() && a1.filterable() && b0.filterable() && b1.filterable();
  if (std::optional<Sign> s = filter_degree2(det, m, filterable)) return *s;
  return exact_cross(a0, a1, b0, b1);
}

Sign compare_direction(const RatPoint& a0, const RatPoint& a1, const RatPoint& b0, const RatPoint& b1) {
  bool ua = in_upper_half(a0, a1), ub = in_upper_half(b0, b1);
  if (ua != ub) return ua ? Sign::Negative : Sign::Positive;
  return -cross_sign(a0, a1, b0, b1);
}

bool on_segment(const RatPoint& p, const RatPoint& a, const RatPoint& b) {
  if (orientation(a, b, p) != Sign::Zero) return false;
  Sign s1 = compare_xy(a, p), s2 = compare_xy(p, b);
  return s1 == Sign::Zero || s2 == Sign::Zero || s1 == s2;
}

bool in_segment_interior(const RatPoint& p, const RatPoint& a, const RatPoint& b) {
  if (orientation(a, b, p) != Sign::Zero) return false;
  Sign s1 = compare_xy(a, p), s2 = compare_xy(p, b);
  return s1 != Sign::Zero && s1 == s2;
}

mpq_class cross(const RatPoint& a, const RatPoint& b, const RatPoint& c) {
  return (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
}

}  // namespace msum
