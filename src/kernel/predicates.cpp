// SPDX-License-Identifier: Apache-2.0
// Filtered exact predicates: orientation, comparisons, dot sign, angle order, point on segment.
//
// Each predicate tries, in order: the __int128 path when every input is a small integer point
// (exact, no filter needed), a double evaluation with a forward error bound, and the exact GMP
// evaluation. Bounds are stated per predicate.
#include <cmath>
#include <optional>

#include "kernel/counting.hpp"
#include "kernel/exact_coords.hpp"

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

// p - q on one axis as num / den (den > 0): num = pn qd - qn pd, den = pd qd. `t` is scratch.
void exact_diff(const detail::ExactCoords& p, const detail::ExactCoords& q, int axis, mpz_class& num, mpz_class& den,
                mpz_class& t) {
  mpz_mul(num.get_mpz_t(), p.num(axis), q.den(axis));
  mpz_mul(t.get_mpz_t(), q.num(axis), p.den(axis));
  mpz_sub(num.get_mpz_t(), num.get_mpz_t(), t.get_mpz_t());
  mpz_mul(den.get_mpz_t(), p.den(axis), q.den(axis));
}

// Scratch integers of the exact fallbacks, one set per thread, reused across calls.
struct Scratch {
  mpz_class n1x, d1x, n1y, d1y, n2x, d2x, n2y, d2y, t, l, r;
};
Scratch& scratch() {
  thread_local Scratch s;
  return s;
}

// Exact sign of (a1 - a0) x (b1 - b0) by cross-multiplication on the numerators and (positive)
// denominators: no gcd, no allocation once the scratch integers have grown.
Sign exact_cross(const RatPoint& a0, const RatPoint& a1, const RatPoint& b0, const RatPoint& b1) {
  detail::count_exact();
  Scratch& s = scratch();
  const detail::ExactCoords e0(a0), e1(a1), f0(b0), f1(b1);
  exact_diff(e1, e0, 0, s.n1x, s.d1x, s.t);
  exact_diff(e1, e0, 1, s.n1y, s.d1y, s.t);
  exact_diff(f1, f0, 0, s.n2x, s.d2x, s.t);
  exact_diff(f1, f0, 1, s.n2y, s.d2y, s.t);
  // sign(n1x n2y / (d1x d2y) - n1y n2x / (d1y d2x))
  mpz_mul(s.l.get_mpz_t(), s.n1x.get_mpz_t(), s.n2y.get_mpz_t());
  mpz_mul(s.t.get_mpz_t(), s.d1y.get_mpz_t(), s.d2x.get_mpz_t());
  mpz_mul(s.l.get_mpz_t(), s.l.get_mpz_t(), s.t.get_mpz_t());
  mpz_mul(s.r.get_mpz_t(), s.n1y.get_mpz_t(), s.n2x.get_mpz_t());
  mpz_mul(s.t.get_mpz_t(), s.d1x.get_mpz_t(), s.d2y.get_mpz_t());
  mpz_mul(s.r.get_mpz_t(), s.r.get_mpz_t(), s.t.get_mpz_t());
  return sign_of(mpz_cmp(s.l.get_mpz_t(), s.r.get_mpz_t()));
}

// Exact sign of (b - a) . (c - a), likewise: sign(n1x n2x d1y d2y + n1y n2y d1x d2x).
Sign exact_dot(const RatPoint& a, const RatPoint& b, const RatPoint& c) {
  detail::count_exact();
  Scratch& s = scratch();
  const detail::ExactCoords ea(a), eb(b), ec(c);
  exact_diff(eb, ea, 0, s.n1x, s.d1x, s.t);
  exact_diff(eb, ea, 1, s.n1y, s.d1y, s.t);
  exact_diff(ec, ea, 0, s.n2x, s.d2x, s.t);
  exact_diff(ec, ea, 1, s.n2y, s.d2y, s.t);
  mpz_mul(s.l.get_mpz_t(), s.n1x.get_mpz_t(), s.n2x.get_mpz_t());
  mpz_mul(s.t.get_mpz_t(), s.d1y.get_mpz_t(), s.d2y.get_mpz_t());
  mpz_mul(s.l.get_mpz_t(), s.l.get_mpz_t(), s.t.get_mpz_t());
  mpz_mul(s.r.get_mpz_t(), s.n1y.get_mpz_t(), s.n2y.get_mpz_t());
  mpz_mul(s.t.get_mpz_t(), s.d1x.get_mpz_t(), s.d2x.get_mpz_t());
  mpz_mul(s.r.get_mpz_t(), s.r.get_mpz_t(), s.t.get_mpz_t());
  mpz_add(s.l.get_mpz_t(), s.l.get_mpz_t(), s.r.get_mpz_t());
  return sign_of(mpz_sgn(s.l.get_mpz_t()));
}

// Exact sign of a - b on one axis. Two canonical rationals: equality is a plain comparison of
// numerators and denominators, cheaper than the cross-multiplication of mpq_cmp (equal values
// are what the filter cannot decide). Otherwise cross-multiplication of the fractions.
Sign exact_compare(const RatPoint& a, const RatPoint& b, int axis) {
  const detail::ExactCoords ea(a), eb(b);
  mpq_srcptr qa = ea.rational(axis);
  mpq_srcptr qb = eb.rational(axis);
  if (qa && qb) return mpq_equal(qa, qb) ? Sign::Zero : sign_of(mpq_cmp(qa, qb));
  Scratch& s = scratch();
  mpz_mul(s.l.get_mpz_t(), ea.num(axis), eb.den(axis));
  mpz_mul(s.r.get_mpz_t(), eb.num(axis), ea.den(axis));
  return sign_of(mpz_cmp(s.l.get_mpz_t(), s.r.get_mpz_t()));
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
    detail::count_filtered();
    return v > 0 ? Sign::Positive : Sign::Negative;
  }
  return std::nullopt;
}

template <class Exact>
Sign filtered_compare(double fa, double fb, Exact exact) {
  double diff = fa - fb;
  double bound = kCompareBound * (std::fabs(fa) + std::fabs(fb));
  if (diff > bound) {
    detail::count_filtered();
    return Sign::Positive;
  }
  if (diff < -bound) {
    detail::count_filtered();
    return Sign::Negative;
  }
  detail::count_exact();
  return exact();
}

}  // namespace

Sign orientation(const Point& a, const Point& b, const Point& c) {
  detail::budget_tick();  // not counted (no filter to report), but a check point of the grid loops
  // Inputs |c| < 2^32: differences < 2^33, products < 2^66, result < 2^67.
  i128 det = static_cast<i128>(b.x - a.x) * (c.y - a.y) - static_cast<i128>(b.y - a.y) * (c.x - a.x);
  return sign_of(det);
}

Sign orientation(const RatPoint& a, const RatPoint& b, const RatPoint& c) {
  if (a.is_small() && b.is_small() && c.is_small()) {
    detail::count_filtered();
    return small_cross(a, b, a, c);
  }
  const double det = (b.fx() - a.fx()) * (c.fy() - a.fy()) - (b.fy() - a.fy()) * (c.fx() - a.fx());
  const double m = (std::fabs(a.fx()) + std::fabs(b.fx())) * (std::fabs(a.fy()) + std::fabs(c.fy())) +
                   (std::fabs(a.fy()) + std::fabs(b.fy())) * (std::fabs(a.fx()) + std::fabs(c.fx()));
  const bool filterable = a.filterable() && b.filterable() && c.filterable();
  if (std::optional<Sign> s = filter_degree2(det, m, filterable)) return *s;
  if (filterable && (a == b || a == c || b == c)) {  // repeated points: zero without GMP
    detail::count_filtered();
    return Sign::Zero;
  }
  return exact_cross(a, b, a, c);
}

namespace detail {

Sign compare_x_filtered(const RatPoint& a, const RatPoint& b) {
  return filtered_compare(a.fx(), b.fx(), [&] { return exact_compare(a, b, 0); });
}

Sign compare_y_filtered(const RatPoint& a, const RatPoint& b) {
  return filtered_compare(a.fy(), b.fy(), [&] { return exact_compare(a, b, 1); });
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
  return exact_dot(a, b, c);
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
    detail::count_filtered();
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
  const detail::ExactCoords ea(a), eb(b), ec(c);
  mpq_class abx, aby, acx, acy;
  mpq_sub(abx.get_mpq_t(), eb.q(0), ea.q(0));
  mpq_sub(aby.get_mpq_t(), eb.q(1), ea.q(1));
  mpq_sub(acx.get_mpq_t(), ec.q(0), ea.q(0));
  mpq_sub(acy.get_mpq_t(), ec.q(1), ea.q(1));
  return abx * acy - aby * acx;
}

}  // namespace msum
