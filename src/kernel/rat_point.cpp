// SPDX-License-Identifier: Apache-2.0
// RatPoint: small-integer, homogeneous __int128 and GMP representations behind one exact value.
#include <cmath>

#include "msum/error.hpp"
#include "msum/kernel.hpp"

namespace msum {

using detail::Int128;
__extension__ typedef unsigned __int128 UInt128;

struct RatPoint::Exact {
  mpq_class x, y;
  bool ready = true;   // false: x, y still to be built from the homogeneous triple
  Int128 hx = 0, hy = 0, hw = 1;
};

namespace {

constexpr Coord kSmallLimit = Coord{1} << detail::kSmallBits;

bool small_coord(Coord c) { return c > -kSmallLimit && c < kSmallLimit; }

bool fits_small(const mpq_class& v) {
  return v.get_den() == 1 && mpz_sizeinbase(v.get_num_mpz_t(), 2) <= static_cast<size_t>(detail::kSmallBits);
}


}  // namespace

namespace detail {
mpz_class to_mpz(Int128 v) {
  const bool neg = v < 0;
  const UInt128 m = neg ? -static_cast<UInt128>(v) : static_cast<UInt128>(v);
  const std::uint64_t words[2] = {static_cast<std::uint64_t>(m), static_cast<std::uint64_t>(m >> 64)};
  mpz_class z;
  mpz_import(z.get_mpz_t(), 2, -1, sizeof(std::uint64_t), 0, 0, words);
  if (neg) z = -z;
  return z;
}
}  // namespace detail

RatPoint::RatPoint(const Point& p)
    : fx_(static_cast<double>(p.x)), fy_(static_cast<double>(p.y)), ix_(p.x), iy_(p.y) {
  small_ = small_coord(p.x) && small_coord(p.y);
  if (!small_) exact_ = std::make_shared<Exact>(Exact{mpq_class(p.x), mpq_class(p.y)});
}

RatPoint::RatPoint(mpq_class x, mpq_class y) : RatPoint((x.canonicalize(), std::move(x)), (y.canonicalize(), std::move(y)), Canonical{}) {}

RatPoint::RatPoint(mpq_class x, mpq_class y, Canonical) {
  fx_ = x.get_d();  // truncation: |error| < 2^-52 |x| in the normal range
  fy_ = y.get_d();
  auto normal = [](double f, const mpq_class& v) { return f == 0 ? sgn(v) == 0 : std::fabs(f) >= 0x1p-1022; };
  filterable_ = normal(fx_, x) && normal(fy_, y);
  small_ = fits_small(x) && fits_small(y);
  if (small_) {
    ix_ = x.get_num().get_si();
    iy_ = y.get_num().get_si();
  } else {
    exact_ = std::make_shared<Exact>(Exact{std::move(x), std::move(y)});
  }
}

RatPoint RatPoint::homogeneous(Int128 x, Int128 y, Int128 w) {
  MSUM_CHECK(w != 0);
  if (w < 0) {
    x = -x;
    y = -y;
    w = -w;
  }
  RatPoint p;
  if (x % w == 0 && y % w == 0) {
    const Int128 qx = x / w, qy = y / w;
    if (qx > -kSmallLimit && qx < kSmallLimit && qy > -kSmallLimit && qy < kSmallLimit) {
      return RatPoint(Point{static_cast<Coord>(qx), static_cast<Coord>(qy)});
    }
  }
  // Each conversion to double rounds (error <= 2^-53 relative) and so does the division:
  // |fx - x| <= (3 * 2^-53 + tiny) |x| < 2^-51 |x|. Magnitudes are >= 2^-126: normal doubles.
  p.fx_ = static_cast<double>(x) / static_cast<double>(w);
  p.fy_ = static_cast<double>(y) / static_cast<double>(w);
  p.small_ = false;
  auto e = std::make_shared<Exact>();
  e->ready = false;
  e->hx = x;
  e->hy = y;
  e->hw = w;
  p.exact_ = std::move(e);
  return p;
}

const RatPoint::Exact& RatPoint::exact() const {
  if (!exact_) {
    // A small point: build its rationals on first use.
    exact_ = std::make_shared<Exact>(Exact{mpq_class(ix_), mpq_class(iy_)});
  } else if (!exact_->ready) {
    const mpz_class w = detail::to_mpz(exact_->hw);
    exact_->x = mpq_class(detail::to_mpz(exact_->hx), w);
    exact_->y = mpq_class(detail::to_mpz(exact_->hy), w);
    exact_->x.canonicalize();
    exact_->y.canonicalize();
    exact_->ready = true;
  }
  return *exact_;
}

const mpq_class& RatPoint::x() const { return exact().x; }
const mpq_class& RatPoint::y() const { return exact().y; }

bool RatPoint::is_integer() const {
  if (small_) return true;
  return x().get_den() == 1 && y().get_den() == 1;
}

Point RatPoint::to_point() const {
  if (small_) return {ix_, iy_};
  MSUM_CHECK(is_integer() && x().get_num().fits_slong_p() && y().get_num().fits_slong_p());
  return {x().get_num().get_si(), y().get_num().get_si()};
}

std::string RatPoint::to_string() const { return x().get_str() + " " + y().get_str(); }

bool operator==(const RatPoint& a, const RatPoint& b) {
  if (a.small_ && b.small_) return a.ix_ == b.ix_ && a.iy_ == b.iy_;
  return compare_x(a, b) == Sign::Zero && compare_y(a, b) == Sign::Zero;
}

RatPoint operator+(const RatPoint& a, const RatPoint& b) {
  if (a.is_small() && b.is_small()) return RatPoint(Point{a.ix() + b.ix(), a.iy() + b.iy()});
  return RatPoint(a.x() + b.x(), a.y() + b.y(), RatPoint::Canonical{});
}

RatPoint operator-(const RatPoint& a, const RatPoint& b) {
  if (a.is_small() && b.is_small()) return RatPoint(Point{a.ix() - b.ix(), a.iy() - b.iy()});
  return RatPoint(a.x() - b.x(), a.y() - b.y(), RatPoint::Canonical{});
}


}  // namespace msum
