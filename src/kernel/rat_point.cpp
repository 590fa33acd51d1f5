// SPDX-License-Identifier: Apache-2.0
// RatPoint: exact rational points with cached double approximations and a small-integer fast path.
#include "msum/error.hpp"
#include "msum/kernel.hpp"

namespace msum {

namespace {
bool fits_small(const mpq_class& v) {
  return v.get_den() == 1 && mpz_sizeinbase(v.get_num_mpz_t(), 2) <= static_cast<size_t>(detail::kSmallBits);
}
}  // namespace

RatPoint::RatPoint(const Point& p) : x_(p.x), y_(p.y), fx_(static_cast<double>(p.x)), fy_(static_cast<double>(p.y)) {
  small_ = p.x > -(Coord{1} << detail::kSmallBits) && p.x < (Coord{1} << detail::kSmallBits) &&
           p.y > -(Coord{1} << detail::kSmallBits) && p.y < (Coord{1} << detail::kSmallBits);
  ix_ = p.x;
  iy_ = p.y;
}

RatPoint::RatPoint(mpq_class x, mpq_class y) : x_(std::move(x)), y_(std::move(y)) {
  x_.canonicalize();
  y_.canonicalize();
  fx_ = x_.get_d();
  fy_ = y_.get_d();
  small_ = fits_small(x_) && fits_small(y_);
  if (small_) {
    ix_ = x_.get_num().get_si();
    iy_ = y_.get_num().get_si();
  }
}

Point RatPoint::to_point() const {
  MSUM_CHECK(is_integer() && x_.get_num().fits_slong_p() && y_.get_num().fits_slong_p());
  return {x_.get_num().get_si(), y_.get_num().get_si()};
}

std::string RatPoint::to_string() const { return x_.get_str() + " " + y_.get_str(); }

RatPoint operator+(const RatPoint& a, const RatPoint& b) {
  if (a.is_small() && b.is_small()) return RatPoint(Point{a.ix() + b.ix(), a.iy() + b.iy()});
  return RatPoint(a.x() + b.x(), a.y() + b.y());
}

RatPoint operator-(const RatPoint& a, const RatPoint& b) {
  if (a.is_small() && b.is_small()) return RatPoint(Point{a.ix() - b.ix(), a.iy() - b.iy()});
  return RatPoint(a.x() - b.x(), a.y() - b.y());
}

PredicateCounters& predicate_counters() {
  static PredicateCounters counters;
  return counters;
}

}  // namespace msum
