// SPDX-License-Identifier: Apache-2.0
// RatPoint: small integers inline or shared read-only GMP rationals, behind one immutable value.
#include <cmath>

#include "kernel/exact_coords.hpp"
#include "msum/error.hpp"

namespace msum {

using detail::Int128;
__extension__ typedef unsigned __int128 UInt128;

namespace {

constexpr Coord kSmallLimit = Coord{1} << detail::kSmallBits;

bool small_coord(Coord c) { return c > -kSmallLimit && c < kSmallLimit; }

bool fits_small(const mpq_class& v) {
  return v.get_den() == 1 && mpz_sizeinbase(v.get_num_mpz_t(), 2) <= static_cast<size_t>(detail::kSmallBits);
}

// z = v, written straight into an existing GMP integer.
void set_int128(mpz_ptr z, Int128 v) {
  if (v >= INT64_MIN && v <= INT64_MAX) {  // one limb: no import
    mpz_set_si(z, static_cast<long>(v));
    return;
  }
  const UInt128 m = v < 0 ? -static_cast<UInt128>(v) : static_cast<UInt128>(v);
  const std::uint64_t words[2] = {static_cast<std::uint64_t>(m), static_cast<std::uint64_t>(m >> 64)};
  mpz_import(z, 2, -1, sizeof(std::uint64_t), 0, 0, words);
  if (v < 0) mpz_neg(z, z);
}

int ctz(std::uint64_t v) { return __builtin_ctzll(v); }
int ctz(UInt128 v) {
  const auto lo = static_cast<std::uint64_t>(v);
  return lo != 0 ? __builtin_ctzll(lo) : 64 + __builtin_ctzll(static_cast<std::uint64_t>(v >> 64));
}

// Binary gcd of two non-zero magnitudes (std::uint64_t or UInt128).
template <class U>
U binary_gcd(U a, U b) {
  const int shift = ctz(a | b);
  a >>= ctz(a);
  do {
    b >>= ctz(b);
    if (a > b) std::swap(a, b);
    b -= a;
  } while (b != 0);
  return a << shift;
}

static_assert(sizeof(long) == 8, "mpz_set_si takes the 64-bit halves below");

// num / den in lowest terms (den > 0), reduced in __int128 (in 64 bits when both fit: no
// 128-bit division) before it reaches GMP.
void set_reduced(mpq_class& q, Int128 num, Int128 den) {
  const UInt128 magnitude = num < 0 ? -static_cast<UInt128>(num) : static_cast<UInt128>(num);
  if (num == 0) {
    den = 1;
  } else if ((magnitude >> 63) == 0 && (static_cast<UInt128>(den) >> 63) == 0) {
    const auto m = static_cast<std::uint64_t>(magnitude), d = static_cast<std::uint64_t>(den);
    const std::uint64_t g = binary_gcd(m, d);
    const auto reduced = static_cast<long>(m / g);
    mpz_set_si(mpq_numref(q.get_mpq_t()), num < 0 ? -reduced : reduced);
    mpz_set_ui(mpq_denref(q.get_mpq_t()), d / g);
    return;
  } else {
    const auto g = static_cast<Int128>(binary_gcd(magnitude, static_cast<UInt128>(den)));
    num /= g;
    den /= g;
  }
  set_int128(mpq_numref(q.get_mpq_t()), num);
  set_int128(mpq_denref(q.get_mpq_t()), den);
}

}  // namespace

namespace detail {
mpz_class to_mpz(Int128 v) {
  mpz_class z;
  set_int128(z.get_mpz_t(), v);
  return z;
}

ExactCoords::ExactCoords(const RatPoint& p) {
  if (!p.rep_) {
    num_[0] = view(0, p.ix_);
    num_[1] = view(1, p.iy_);
    den_[0] = den_[1] = view(2, 1);
    for (int axis = 0; axis < 2; ++axis) {  // read-only rationals: shallow copies of the views
      *mpq_numref(&small_q_[axis]) = views_[axis];
      *mpq_denref(&small_q_[axis]) = views_[2];
    }
    return;
  }
  rational_[0] = &p.rep_->x;
  rational_[1] = &p.rep_->y;
  for (int axis = 0; axis < 2; ++axis) {
    num_[axis] = mpq_numref(rational_[axis]->get_mpq_t());
    den_[axis] = mpq_denref(rational_[axis]->get_mpq_t());
  }
}

mpz_srcptr ExactCoords::view(int slot, std::int64_t v) {
  limbs_[slot] = v < 0 ? -static_cast<std::uint64_t>(v) : static_cast<std::uint64_t>(v);
  const mp_size_t n = v != 0 ? 1 : 0;
  return mpz_roinit_n(&views_[slot], &limbs_[slot], v < 0 ? -n : n);
}

}  // namespace detail

RatPoint::RatPoint(const Point& p)
    : fx_(static_cast<double>(p.x)), fy_(static_cast<double>(p.y)), ix_(p.x), iy_(p.y) {
  if (!small_coord(p.x) || !small_coord(p.y)) {
    rep_ = std::make_shared<const Rational>(Rational{mpq_class(p.x), mpq_class(p.y)});
  }
}

RatPoint::RatPoint(mpq_class x, mpq_class y) : RatPoint((x.canonicalize(), std::move(x)), (y.canonicalize(), std::move(y)), Canonical{}) {}

RatPoint::RatPoint(mpq_class x, mpq_class y, Canonical) {
  fx_ = x.get_d();  // truncation: |error| < 2^-52 |x| in the normal range
  fy_ = y.get_d();
  auto normal = [](double f, const mpq_class& v) { return f == 0 ? sgn(v) == 0 : std::fabs(f) >= 0x1p-1022; };
  filterable_ = normal(fx_, x) && normal(fy_, y);
  if (fits_small(x) && fits_small(y)) {
    ix_ = x.get_num().get_si();
    iy_ = y.get_num().get_si();
  } else {
    rep_ = std::make_shared<const Rational>(Rational{std::move(x), std::move(y)});
  }
}

RatPoint RatPoint::homogeneous(Int128 x, Int128 y, Int128 w) {
  MSUM_CHECK(w != 0);
  if (w < 0) {
    x = -x;
    y = -y;
    w = -w;
  }
  if (x % w == 0 && y % w == 0) {
    const Int128 qx = x / w, qy = y / w;
    if (qx > -kSmallLimit && qx < kSmallLimit && qy > -kSmallLimit && qy < kSmallLimit) {
      return RatPoint(Point{static_cast<Coord>(qx), static_cast<Coord>(qy)});
    }
  }
  RatPoint p;
  // Each conversion to double rounds (error <= 2^-53 relative) and so does the division:
  // |fx - x| <= (3 * 2^-53 + tiny) |x| < 2^-51 |x|. Magnitudes are >= 2^-126: normal doubles.
  p.fx_ = static_cast<double>(x) / static_cast<double>(w);
  p.fy_ = static_cast<double>(y) / static_cast<double>(w);
  auto r = std::make_shared<Rational>();
  set_reduced(r->x, x, w);
  set_reduced(r->y, y, w);
  p.rep_ = std::move(r);
  return p;
}

mpq_class RatPoint::x() const { return rep_ ? rep_->x : mpq_class(ix_); }
mpq_class RatPoint::y() const { return rep_ ? rep_->y : mpq_class(iy_); }

bool RatPoint::is_integer() const { return !rep_ || (rep_->x.get_den() == 1 && rep_->y.get_den() == 1); }

Point RatPoint::to_point() const {
  if (!rep_) return {ix_, iy_};
  MSUM_CHECK(is_integer() && rep_->x.get_num().fits_slong_p() && rep_->y.get_num().fits_slong_p());
  return {rep_->x.get_num().get_si(), rep_->y.get_num().get_si()};
}

std::string RatPoint::to_string() const { return x().get_str() + " " + y().get_str(); }

bool operator==(const RatPoint& a, const RatPoint& b) {
  if (a.is_small() && b.is_small()) return a.ix_ == b.ix_ && a.iy_ == b.iy_;
  return compare_x(a, b) == Sign::Zero && compare_y(a, b) == Sign::Zero;
}

namespace {

// One coordinate of a + sign * b, in lowest terms. When one side is an integer (den 1) the
// result num / den needs no gcd: gcd(an + k bd, bd) = gcd(an, bd) = 1. Otherwise mpq arithmetic.
mpq_class add_axis(const detail::ExactCoords& a, const detail::ExactCoords& b, int axis, int sign) {
  mpq_class r;
  mpz_ptr num = mpq_numref(r.get_mpq_t());
  mpz_ptr den = mpq_denref(r.get_mpq_t());
  auto add_or_sub = sign > 0 ? mpz_add : mpz_sub;
  if (mpz_cmp_ui(a.den(axis), 1) == 0) {
    mpz_mul(num, a.num(axis), b.den(axis));
    add_or_sub(num, num, b.num(axis));
    mpz_set(den, b.den(axis));
  } else if (mpz_cmp_ui(b.den(axis), 1) == 0) {
    mpz_mul(num, b.num(axis), a.den(axis));
    add_or_sub(num, a.num(axis), num);
    mpz_set(den, a.den(axis));
  } else if (sign > 0) {
    mpq_add(r.get_mpq_t(), a.rational(axis)->get_mpq_t(), b.rational(axis)->get_mpq_t());
  } else {
    mpq_sub(r.get_mpq_t(), a.rational(axis)->get_mpq_t(), b.rational(axis)->get_mpq_t());
  }
  return r;
}

RatPoint add(const RatPoint& a, const RatPoint& b, int sign) {
  const detail::ExactCoords ea(a), eb(b);
  return RatPoint(add_axis(ea, eb, 0, sign), add_axis(ea, eb, 1, sign), RatPoint::Canonical{});
}

}  // namespace

RatPoint operator+(const RatPoint& a, const RatPoint& b) {
  if (a.is_small() && b.is_small()) return RatPoint(Point{a.ix() + b.ix(), a.iy() + b.iy()});
  return add(a, b, 1);
}

RatPoint operator-(const RatPoint& a, const RatPoint& b) {
  if (a.is_small() && b.is_small()) return RatPoint(Point{a.ix() - b.ix(), a.iy() - b.iy()});
  return add(a, b, -1);
}

}  // namespace msum
