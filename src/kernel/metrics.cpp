// SPDX-License-Identifier: Apache-2.0
// Exact squared distances, dot signs, ring areas and orientations, midpoints, centroids and
// perpendiculars.
//
// Each function takes the __int128 path when its inputs are small enough (bounds stated below and
// in kernel_metrics.hpp), ring_orientation on rational points then tries a double filter, and
// everything else is GMP.
#include <algorithm>
#include <cmath>
#include <numeric>

#include "kernel/counting.hpp"
#include "msum/kernel_metrics.hpp"

namespace msum {

namespace {

using detail::Int128;
using detail::UInt128;

// Every |c| < 2^31 (the input range, with a little room): the shoelace in __int128.
bool all_below_2_31(std::span<const Point> ring) {
  constexpr Coord kLimit = Coord{1} << 31;
  return std::all_of(ring.begin(), ring.end(),
                     [](const Point& p) { return p.x > -kLimit && p.x < kLimit && p.y > -kLimit && p.y < kLimit; });
}

// Shoelace about vertex 0 for |c| < 2^31: differences < 2^32, each cross product < 2^65, and a
// sum of n < 2^60 of them stays below 2^125.
Int128 small_twice_area(std::span<const Point> ring) {
  const Point& o = ring[0];
  Int128 sum = 0;
  for (std::size_t i = 1; i + 1 < ring.size(); ++i) {
    const Point u = ring[i] - o, v = ring[i + 1] - o;
    sum += static_cast<Int128>(u.x) * v.y - static_cast<Int128>(u.y) * v.x;
  }
  return sum;
}

}  // namespace

UInt128 squared_distance(const Point& p, const Point& q) {
  // |c| < 2^62: differences below 2^63 (taken in __int128, so int64 cannot overflow), squares
  // below 2^126, the sum below 2^127.
  const Int128 dx = Int128{p.x} - q.x, dy = Int128{p.y} - q.y;
  return static_cast<UInt128>(dx * dx) + static_cast<UInt128>(dy * dy);
}

Sign dot_sign(const Point& a, const Point& b, const Point& c) {
  // As orientation(Point...): differences < 2^(b+1), the result < 2^(2b+3).
  return sign_of(static_cast<Int128>(b.x - a.x) * (c.x - a.x) + static_cast<Int128>(b.y - a.y) * (c.y - a.y));
}

Point primitive_direction(const Point& d) {
  const Coord g = std::gcd(d.x < 0 ? -d.x : d.x, d.y < 0 ? -d.y : d.y);
  return {d.x / g, d.y / g};
}

mpq_class twice_signed_area(std::span<const Point> ring) {
  const std::size_t n = ring.size();
  if (n < 3) return 0;
  if (all_below_2_31(ring)) return mpq_class(detail::to_mpz(small_twice_area(ring)));
  const Point& o = ring[0];
  mpz_class sum = 0;
  for (std::size_t i = 1; i + 1 < n; ++i) {
    mpz_class ux = mpz_class(ring[i].x) - o.x, uy = mpz_class(ring[i].y) - o.y;
    mpz_class vx = mpz_class(ring[i + 1].x) - o.x, vy = mpz_class(ring[i + 1].y) - o.y;
    sum += ux * vy - uy * vx;
  }
  return mpq_class(sum);
}

Sign ring_orientation(std::span<const Point> ring) {
  if (ring.size() < 3) return Sign::Zero;
  if (all_below_2_31(ring)) return sign_of(small_twice_area(ring));
  return sign_of(twice_signed_area(ring));
}

mpq_class squared_distance(const RatPoint& a, const RatPoint& b) {
  if (a.is_small() && b.is_small()) {
    // Coordinates below 2^36: differences below 2^37, the sum of squares below 2^75.
    const Int128 dx = a.ix() - b.ix(), dy = a.iy() - b.iy();
    return mpq_class(detail::to_mpz(dx * dx + dy * dy));
  }
  const mpq_class dx = a.x() - b.x(), dy = a.y() - b.y();
  return dx * dx + dy * dy;
}

mpq_class shoelace_term(const RatPoint& a, const RatPoint& b) {
  if (a.is_small() && b.is_small()) {
    // Coordinates below 2^36: products below 2^72, the difference below 2^73.
    return mpq_class(detail::to_mpz(Int128{a.ix()} * b.iy() - Int128{b.ix()} * a.iy()));
  }
  return a.x() * b.y() - b.x() * a.y();
}

mpq_class twice_signed_area(std::span<const RatPoint> ring) {
  const std::size_t n = ring.size();
  if (std::all_of(ring.begin(), ring.end(), [](const RatPoint& p) { return p.is_small(); })) {
    // Shoelace terms below 2^(2 kSmallBits + 1) = 2^73: exact in __int128 for fewer than 2^54 vertices.
    Int128 sum = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const RatPoint &a = ring[i], &b = ring[(i + 1) % n];
      sum += Int128(a.ix()) * b.iy() - Int128(b.ix()) * a.iy();
    }
    return mpq_class(detail::to_mpz(sum));
  }
  mpq_class sum = 0;
  for (std::size_t i = 1; i + 1 < n; ++i) sum += cross(ring[0], ring[i], ring[i + 1]);
  return sum;
}

Sign ring_orientation(std::span<const RatPoint> ring) {
  const std::size_t m = ring.size();
  bool small = true, filterable = true;
  for (const RatPoint& p : ring) {
    small = small && p.is_small();
    filterable = filterable && p.filterable();
  }
  if (small) {
    // Terms below 2^73: exact for fewer than 2^54 vertices.
    detail::count_filtered();
    Int128 sum = 0;
    for (std::size_t i = 0; i < m; ++i) {
      const RatPoint& a = ring[i];
      const RatPoint& b = ring[(i + 1) % m];
      sum += Int128(a.ix()) * b.iy() - Int128(b.ix()) * a.iy();
    }
    return sign_of(sum);
  }
  if (filterable) {
    double sum = 0, magnitude = 0;
    for (std::size_t i = 0; i < m; ++i) {
      const RatPoint& a = ring[i];
      const RatPoint& b = ring[(i + 1) % m];
      const double u = a.fx() * b.fy(), v = b.fx() * a.fy();
      sum += u - v;
      magnitude += std::fabs(u) + std::fabs(v);
    }
    const double bound = static_cast<double>(m + 8) * 0x1p-49 * magnitude;
    if (sum > bound || sum < -bound) {
      detail::count_filtered();
      return sum > 0 ? Sign::Positive : Sign::Negative;
    }
  }
  detail::count_exact();
  return sign_of(twice_signed_area(ring));
}

RatPoint midpoint(const RatPoint& a, const RatPoint& b) {
  if (a.is_small() && b.is_small() && (a.ix() + b.ix()) % 2 == 0 && (a.iy() + b.iy()) % 2 == 0) {
    return RatPoint(Point{(a.ix() + b.ix()) / 2, (a.iy() + b.iy()) / 2});
  }
  return RatPoint(mpq_class((a.x() + b.x()) / 2), mpq_class((a.y() + b.y()) / 2));
}

RatPoint centroid(const RatPoint& a, const RatPoint& b, const RatPoint& c) {
  return RatPoint(mpq_class((a.x() + b.x() + c.x()) / 3), mpq_class((a.y() + b.y() + c.y()) / 3));
}

RatPoint perpendicular(const RatPoint& a, const RatPoint& b) {
  if (a.is_small() && b.is_small()) return RatPoint(Point{-(b.iy() - a.iy()), b.ix() - a.ix()});
  return RatPoint(mpq_class(-(b.y() - a.y())), mpq_class(b.x() - a.x()));
}

}  // namespace msum
