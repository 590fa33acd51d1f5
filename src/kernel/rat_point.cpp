// SPDX-License-Identifier: Apache-2.0
// RatPoint: small integers inline, or shared read-only rationals in one reference-counted block of limbs.
#include <cmath>
#include <cstring>
#include <new>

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

static_assert(GMP_LIMB_BITS == 64, "two limbs hold a 128-bit magnitude");

// |v| into two limbs; returns the signed size.
std::int32_t put_int128(mp_limb_t* limbs, Int128 v) {
  const UInt128 m = v < 0 ? -static_cast<UInt128>(v) : static_cast<UInt128>(v);
  limbs[0] = static_cast<mp_limb_t>(m);
  limbs[1] = static_cast<mp_limb_t>(m >> 64);
  const std::int32_t n = limbs[1] != 0 ? 2 : limbs[0] != 0 ? 1 : 0;
  return v < 0 ? -n : n;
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

// num / den to lowest terms (den > 0), in 64 bits when both fit (no 128-bit division).
void reduce(Int128& num, Int128& den) {
  const UInt128 magnitude = num < 0 ? -static_cast<UInt128>(num) : static_cast<UInt128>(num);
  if (num == 0) {
    den = 1;
  } else if ((magnitude >> 63) == 0 && (static_cast<UInt128>(den) >> 63) == 0) {
    const auto m = static_cast<std::uint64_t>(magnitude), d = static_cast<std::uint64_t>(den);
    const std::uint64_t g = binary_gcd(m, d);
    num /= static_cast<Int128>(g);
    den /= static_cast<Int128>(g);
  } else {
    const auto g = static_cast<Int128>(binary_gcd(magnitude, static_cast<UInt128>(den)));
    num /= g;
    den /= g;
  }
}

}  // namespace

namespace detail {
mpz_class to_mpz(Int128 v) {
  mpz_class z;
  set_int128(z.get_mpz_t(), v);
  return z;
}

ExactCoords::ExactCoords(const RatPoint& p) {
  if (p.small_) {
    num_[0] = view(0, p.ix_);
    num_[1] = view(1, p.iy_);
    den_[0] = den_[1] = view(2, 1);
    for (int axis = 0; axis < 2; ++axis) {  // read-only rationals: shallow copies of the views
      *mpq_numref(&small_q_[axis]) = views_[axis];
      *mpq_denref(&small_q_[axis]) = views_[2];
    }
    return;
  }
  const RatPoint::Rational& r = *p.rep_;
  for (int axis = 0; axis < 2; ++axis) {
    mpz_roinit_n(mpq_numref(&small_q_[axis]), r.limbs(axis, 0), r.sizes[axis][0]);
    mpz_roinit_n(mpq_denref(&small_q_[axis]), r.limbs(axis, 1), r.sizes[axis][1]);
    rational_[axis] = &small_q_[axis];
    num_[axis] = mpq_numref(rational_[axis]);
    den_[axis] = mpq_denref(rational_[axis]);
  }
}

mpz_srcptr ExactCoords::view(int slot, std::int64_t v) {
  limbs_[slot] = v < 0 ? -static_cast<std::uint64_t>(v) : static_cast<std::uint64_t>(v);
  const mp_size_t n = v != 0 ? 1 : 0;
  return mpz_roinit_n(&views_[slot], &limbs_[slot], v < 0 ? -n : n);
}

}  // namespace detail

namespace {
std::size_t magnitude(std::int32_t size) { return static_cast<std::size_t>(size < 0 ? -size : size); }
}  // namespace

RatPoint::Rational* RatPoint::Rational::allocate(const std::int32_t (&sizes)[2][2]) {
  static_assert(kLimbOffset >= sizeof(Rational), "the limbs follow the header");
  std::size_t limbs = 0;
  for (const auto& axis : sizes)
    for (std::int32_t size : axis) limbs += magnitude(size);
  void* memory = ::operator new(kLimbOffset + limbs * sizeof(mp_limb_t));
  auto* r = new (memory) Rational;
  std::memcpy(r->sizes, sizes, sizeof sizes);
  return r;
}

const mp_limb_t* RatPoint::Rational::limbs(int axis, int part) const {
  const auto* first = reinterpret_cast<const mp_limb_t*>(reinterpret_cast<const char*>(this) + kLimbOffset);
  std::size_t offset = 0;
  for (int k = 0; k < 2 * axis + part; ++k) offset += magnitude(sizes[k / 2][k % 2]);
  return first + offset;
}

const RatPoint::Rational* RatPoint::Rational::make(Int128 xn, Int128 xd, Int128 yn, Int128 yd) {
  mp_limb_t limbs[4][2];
  const std::int32_t sizes[2][2] = {{put_int128(limbs[0], xn), put_int128(limbs[1], xd)},
                                    {put_int128(limbs[2], yn), put_int128(limbs[3], yd)}};
  Rational* r = allocate(sizes);
  for (int k = 0; k < 4; ++k) {
    std::memcpy(r->limbs(k / 2, k % 2), limbs[k], magnitude(sizes[k / 2][k % 2]) * sizeof(mp_limb_t));
  }
  return r;
}

const RatPoint::Rational* RatPoint::Rational::make(const mpq_class& x, const mpq_class& y) {
  mpz_srcptr from[4] = {x.get_num_mpz_t(), x.get_den_mpz_t(), y.get_num_mpz_t(), y.get_den_mpz_t()};
  std::int32_t sizes[2][2];
  for (int k = 0; k < 4; ++k) {
    const auto n = static_cast<std::int32_t>(mpz_size(from[k]));
    sizes[k / 2][k % 2] = mpz_sgn(from[k]) < 0 ? -n : n;
  }
  Rational* r = allocate(sizes);
  for (int k = 0; k < 4; ++k) {
    std::memcpy(r->limbs(k / 2, k % 2), mpz_limbs_read(from[k]), mpz_size(from[k]) * sizeof(mp_limb_t));
  }
  return r;
}

void RatPoint::retain(const Rational* r) noexcept { r->refs.fetch_add(1, std::memory_order_relaxed); }

void RatPoint::release(const Rational* r) noexcept {
  if (r->refs.fetch_sub(1, std::memory_order_acq_rel) == 1) {
    r->~Rational();
    ::operator delete(const_cast<Rational*>(r));
  }
}

RatPoint::RatPoint(const Point& p)
    : fx_(static_cast<double>(p.x)), fy_(static_cast<double>(p.y)), ix_(p.x), iy_(p.y) {
  if (!small_coord(p.x) || !small_coord(p.y)) {
    rep_ = Rational::make(p.x, 1, p.y, 1);
    small_ = false;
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
    rep_ = Rational::make(x, y);
    small_ = false;
  }
}

namespace detail {
RatPoint ExactCoords::from_fractions(Int128 xn, Int128 xd, Int128 yn, Int128 yd) {
  if (xd == 1 && yd == 1 && xn > -kSmallLimit && xn < kSmallLimit && yn > -kSmallLimit && yn < kSmallLimit) {
    return RatPoint(Point{static_cast<Coord>(xn), static_cast<Coord>(yn)});
  }
  RatPoint p;
  // Each conversion rounds (2^-53 relative) and so does the division: within 2^-51 of x.
  // Magnitudes are at least 2^-126 (denominators below 2^126): normal doubles.
  p.fx_ = static_cast<double>(xn) / static_cast<double>(xd);
  p.fy_ = static_cast<double>(yn) / static_cast<double>(yd);
  p.rep_ = RatPoint::Rational::make(xn, xd, yn, yd);
  p.small_ = false;
  return p;
}
}  // namespace detail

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
  Int128 xd = w, yd = w;
  reduce(x, xd);
  reduce(y, yd);
  p.rep_ = Rational::make(x, xd, y, yd);
  p.small_ = false;
  return p;
}

mpq_class RatPoint::x() const { return small_ ? mpq_class(ix_) : mpq_class(detail::ExactCoords(*this).q(0)); }
mpq_class RatPoint::y() const { return small_ ? mpq_class(iy_) : mpq_class(detail::ExactCoords(*this).q(1)); }

bool RatPoint::is_integer() const {
  if (small_) return true;
  const detail::ExactCoords e(*this);
  return mpz_cmp_ui(e.den(0), 1) == 0 && mpz_cmp_ui(e.den(1), 1) == 0;
}

Point RatPoint::to_point() const {
  if (small_) return {ix_, iy_};
  const detail::ExactCoords e(*this);
  mpz_srcptr x = e.num(0), y = e.num(1);
  MSUM_CHECK(is_integer() && mpz_fits_slong_p(x) && mpz_fits_slong_p(y));
  return {mpz_get_si(x), mpz_get_si(y)};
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
    mpq_add(r.get_mpq_t(), a.rational(axis), b.rational(axis));
  } else {
    mpq_sub(r.get_mpq_t(), a.rational(axis), b.rational(axis));
  }
  return r;
}

// v when |v| < 2^62 fits one limb.
bool fits62(mpz_srcptr z, std::int64_t& v) {
  if (mpz_size(z) > 1) return false;
  const mp_limb_t m = mpz_getlimbn(z, 0);  // 0 for z = 0
  if ((m >> 62) != 0) return false;
  v = mpz_sgn(z) < 0 ? -static_cast<std::int64_t>(m) : static_cast<std::int64_t>(m);
  return true;
}

// One coordinate of a + sign * b as num / den in lowest terms, when every integer of both is
// below 2^62: mpq_add's algorithm (canonical inputs give a canonical result) in fixed width.
// g = gcd(ad, bd); t = an (bd / g) + sign bn (ad / g) (< 2^125); with g2 = gcd(t, g), the sum is
// (t / g2) / ((ad / g) (bd / g2)) (den < 2^124). False when some integer is wider.
bool add_axis_small(const detail::ExactCoords& a, const detail::ExactCoords& b, int axis, int sign, Int128& num,
                    Int128& den) {
  std::int64_t an, ad, bn, bd;
  if (!fits62(a.num(axis), an) || !fits62(a.den(axis), ad) || !fits62(b.num(axis), bn) || !fits62(b.den(axis), bd)) {
    return false;
  }
  const auto g = static_cast<std::int64_t>(binary_gcd(static_cast<std::uint64_t>(ad), static_cast<std::uint64_t>(bd)));
  const Int128 t = Int128{an} * (bd / g) + Int128{sign} * bn * (ad / g);
  if (t == 0) {
    num = 0;
    den = 1;
    return true;
  }
  std::int64_t g2 = 1;
  if (g != 1) {
    const UInt128 mt = t < 0 ? -static_cast<UInt128>(t) : static_cast<UInt128>(t);
    const auto r = static_cast<std::uint64_t>(mt % static_cast<UInt128>(g));
    g2 = r == 0 ? g : static_cast<std::int64_t>(binary_gcd(r, static_cast<std::uint64_t>(g)));
  }
  num = g2 == 1 ? t : t / g2;
  den = Int128{ad / g} * (bd / g2);
  return true;
}

RatPoint add(const RatPoint& a, const RatPoint& b, int sign) {
  const detail::ExactCoords ea(a), eb(b);
  Int128 xn, xd, yn, yd;
  if (add_axis_small(ea, eb, 0, sign, xn, xd) && add_axis_small(ea, eb, 1, sign, yn, yd)) {
    return detail::ExactCoords::from_fractions(xn, xd, yn, yd);
  }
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
