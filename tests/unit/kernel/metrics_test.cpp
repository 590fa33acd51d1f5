// SPDX-License-Identifier: Apache-2.0
// Unit tests of kernel_metrics.hpp's distances, dot signs, ring areas and orientations, midpoints
// and perpendiculars: range edges, degenerate cases, and random inputs against direct mpq values.
#include "msum/kernel_metrics.hpp"

#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "unit/kernel/kernel_test_util.hpp"

namespace msum {
namespace {

using detail::UInt128;
using kernel_test::pow2;
using kernel_test::test_seed;

constexpr Coord kM = kMaxAbsCoord;

mpz_class to_mpz_unsigned(UInt128 v) {
  return (mpz_class(static_cast<unsigned long>(static_cast<std::uint64_t>(v >> 64))) << 64) +
         mpz_class(static_cast<unsigned long>(static_cast<std::uint64_t>(v)));
}
mpz_class z(Coord c) { return mpz_class(static_cast<long>(c)); }

// Direct references in GMP.
mpz_class ref_squared_distance(const Point& p, const Point& q) {
  const mpz_class dx = z(p.x) - z(q.x), dy = z(p.y) - z(q.y);
  return dx * dx + dy * dy;
}
mpq_class ref_squared_distance(const RatPoint& a, const RatPoint& b) {
  const mpq_class dx = a.x() - b.x(), dy = a.y() - b.y();
  return dx * dx + dy * dy;
}
template <class P>
mpq_class ref_twice_area(const std::vector<P>& ring) {
  mpq_class sum = 0;
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const RatPoint a(ring[i]), b(ring[(i + 1) % ring.size()]);
    sum += a.x() * b.y() - b.x() * a.y();
  }
  return sum;
}

RatPoint rat(long xn, long xd, long yn, long yd) { return RatPoint(mpq_class(xn, xd), mpq_class(yn, yd)); }

TEST(SquaredDistance, GridPointsAtTheBounds) {
  EXPECT_TRUE(squared_distance(Point{kM, -kM}, Point{kM, -kM}) == 0);
  // Opposite corners of the input range: 2 (2^32 - 2)^2 < 2^65.
  const UInt128 corner = squared_distance(Point{-kM, -kM}, Point{kM, kM});
  EXPECT_EQ(to_mpz_unsigned(corner), 2 * (z(2 * kM) * z(2 * kM)));
  EXPECT_TRUE(corner > (UInt128{1} << 64) && corner < (UInt128{1} << 65));
  // The stated limit |c| < 2^62: differences just below 2^63, the sum just below 2^127.
  const Coord big = (Coord{1} << 62) - 1;
  const Point p{big, -big}, q{-big, big};
  EXPECT_EQ(to_mpz_unsigned(squared_distance(p, q)), ref_squared_distance(p, q));
  EXPECT_TRUE(squared_distance(p, q) == squared_distance(q, p));
}

TEST(SquaredDistance, RandomGridPointsAgainstGmp) {
  std::mt19937_64 rng(test_seed());
  for (int i = 0; i < 2000; ++i) {
    const Coord limit = i % 2 == 0 ? kM : (Coord{1} << 62) - 1;
    std::uniform_int_distribution<Coord> c(-limit, limit);
    const Point p{c(rng), c(rng)}, q{c(rng), c(rng)};
    EXPECT_EQ(to_mpz_unsigned(squared_distance(p, q)), ref_squared_distance(p, q));
  }
}

TEST(SquaredDistance, RationalPointsBothPaths) {
  // Small (|c| < 2^36) and just beyond it: the __int128 path and GMP agree with the reference.
  const Coord s = (Coord{1} << 36) - 1;
  for (const auto& [a, b] : std::vector<std::pair<RatPoint, RatPoint>>{
           {RatPoint(Point{-s, s}), RatPoint(Point{s, -s})},
           {RatPoint(Point{-s - 1, s}), RatPoint(Point{s + 1, -s})},
           {RatPoint(Point{kM, kM}), RatPoint(Point{-kM, -kM})},
           {rat(1, 3, -2, 7), rat(5, 11, 13, 17)},
           {rat(1, 3, 0, 1), rat(1, 3, 0, 1)}}) {
    EXPECT_EQ(squared_distance(a, b), ref_squared_distance(a, b));
    EXPECT_EQ(squared_distance(b, a), ref_squared_distance(a, b));
  }
  std::mt19937_64 rng(test_seed() + 1);
  for (int i = 0; i < 1000; ++i) {
    auto r = [&] { return static_cast<long>(rng() % 2000001) - 1000000; };
    auto d = [&] { return 1 + static_cast<long>(rng() % 1000); };
    const RatPoint a = rat(r(), d(), r(), d()), b = rat(r(), d(), r(), d());
    EXPECT_EQ(squared_distance(a, b), ref_squared_distance(a, b));
  }
}

TEST(DotSign, GridPointsAgainstGmp) {
  // Perpendicular at the range edge: exactly zero.
  EXPECT_EQ(dot_sign(Point{0, 0}, Point{kM, kM}, Point{-kM, kM}), Sign::Zero);
  EXPECT_EQ(dot_sign(Point{-kM, -kM}, Point{kM, -kM}, Point{-kM, kM}), Sign::Zero);
  // Degenerate: b == a.
  EXPECT_EQ(dot_sign(Point{kM, kM}, Point{kM, kM}, Point{-kM, 3}), Sign::Zero);
  // Nearly perpendicular at the edge: (2^32 - 2, 1) . (-1, 2^32 - 2) = 0, off by one either way.
  const Point o{-kM, -kM};
  EXPECT_EQ(dot_sign(o, Point{kM, -kM + 1}, Point{-kM - 1 + 1, kM}), Sign::Positive);
  EXPECT_EQ(dot_sign(o, Point{kM, -kM + 1}, Point{-kM - 1, kM}), Sign::Zero);
  std::mt19937_64 rng(test_seed() + 2);
  std::uniform_int_distribution<Coord> c(-kM, kM);
  for (int i = 0; i < 2000; ++i) {
    const Point a{c(rng), c(rng)}, b{c(rng), c(rng)}, p{c(rng), c(rng)};
    const mpz_class ref = (z(b.x) - z(a.x)) * (z(p.x) - z(a.x)) + (z(b.y) - z(a.y)) * (z(p.y) - z(a.y));
    EXPECT_EQ(dot_sign(a, b, p), sign_of(ref));
    EXPECT_EQ(dot_sign(a, p, b), sign_of(ref));  // symmetric in b and c
  }
}

TEST(PrimitiveDirection, SameDirectionSameVector) {
  EXPECT_EQ(primitive_direction(Point{6, -4}), (Point{3, -2}));
  EXPECT_EQ(primitive_direction(Point{-6, 4}), (Point{-3, 2}));
  EXPECT_EQ(primitive_direction(Point{0, -5}), (Point{0, -1}));
  EXPECT_EQ(primitive_direction(Point{7, 0}), (Point{1, 0}));
  EXPECT_EQ(primitive_direction(Point{2 * kM, 2 * kM}), (Point{1, 1}));
  EXPECT_EQ(primitive_direction(Point{2 * kM, -2}), (Point{kM, -1}));
  EXPECT_EQ(primitive_direction(Point{2 * kM, 2 * kM - 1}), (Point{2 * kM, 2 * kM - 1}));  // coprime
}

TEST(TwiceSignedArea, GridRingsBothPaths) {
  const std::vector<Point> square{{-kM, -kM}, {kM, -kM}, {kM, kM}, {-kM, kM}};
  EXPECT_EQ(twice_signed_area(square), 2 * z(2 * kM) * z(2 * kM));
  EXPECT_EQ(ring_orientation(square), Sign::Positive);
  const std::vector<Point> reversed(square.rbegin(), square.rend());
  EXPECT_EQ(twice_signed_area(reversed), -2 * z(2 * kM) * z(2 * kM));
  EXPECT_EQ(ring_orientation(reversed), Sign::Negative);
  // Beyond 2^31: the GMP path.
  const Coord b = Coord{1} << 40;
  const std::vector<Point> large{{-b, -b}, {b, -b}, {b, b}, {-b, b + 1}};
  EXPECT_EQ(twice_signed_area(large), ref_twice_area(large));
  EXPECT_EQ(ring_orientation(large), Sign::Positive);
  // Degenerate: collinear, fewer than three vertices, empty.
  const std::vector<Point> flat{{-kM, -kM}, {0, 0}, {kM, kM}};
  EXPECT_EQ(twice_signed_area(flat), 0);
  EXPECT_EQ(ring_orientation(flat), Sign::Zero);
  EXPECT_EQ(twice_signed_area(std::vector<Point>{{1, 2}, {3, 4}}), 0);
  EXPECT_EQ(ring_orientation(std::vector<Point>{}), Sign::Zero);
  // A sliver at the range edge: area 1/2 between two long parallel-ish edges.
  const std::vector<Point> sliver{{-kM, -kM}, {kM, kM - 1}, {kM, kM}};
  EXPECT_EQ(twice_signed_area(sliver), ref_twice_area(sliver));
  EXPECT_EQ(ring_orientation(sliver), sign_of(ref_twice_area(sliver)));
}

TEST(TwiceSignedArea, RandomGridRingsAgainstGmp) {
  std::mt19937_64 rng(test_seed() + 3);
  for (int i = 0; i < 500; ++i) {
    const Coord limit = i % 3 == 0 ? (Coord{1} << 50) : kM;  // the GMP path, then __int128
    std::uniform_int_distribution<Coord> c(-limit, limit);
    std::vector<Point> ring(3 + rng() % 8);
    for (Point& p : ring) p = {c(rng), c(rng)};
    EXPECT_EQ(twice_signed_area(ring), ref_twice_area(ring));
    EXPECT_EQ(ring_orientation(ring), sign_of(ref_twice_area(ring)));
  }
}

TEST(RingOrientation, RationalRingsAllPathsAndCounters) {
  // Small integer points: __int128, counted as filtered.
  const std::vector<RatPoint> small{Point{-kM, -kM}, Point{kM, -kM}, Point{kM, kM}};
  KernelCounters counters;
  {
    CounterScope scope(&counters);
    EXPECT_EQ(ring_orientation(small), Sign::Positive);
  }
  EXPECT_EQ(counters, (KernelCounters{1, 0, 0}));
  // Rationals, well away from zero area: the double filter decides.
  const std::vector<RatPoint> tri{rat(1, 3, 1, 7), rat(5, 3, 1, 7), rat(1, 3, 9, 7)};
  counters = {};
  {
    CounterScope scope(&counters);
    EXPECT_EQ(ring_orientation(tri), Sign::Positive);
    EXPECT_EQ(ring_orientation(std::vector<RatPoint>(tri.rbegin(), tri.rend())), Sign::Negative);
  }
  EXPECT_EQ(counters, (KernelCounters{2, 0, 0}));
  EXPECT_EQ(twice_signed_area(tri), ref_twice_area(tri));
  // Exactly collinear rationals far from the origin: the filter cannot decide, GMP says zero.
  const mpq_class far = pow2(60) + mpq_class(1, 3);
  const mpq_class fifth(1, 5);
  const std::vector<RatPoint> line{RatPoint(far, far), RatPoint(far + 1, far + 1), RatPoint(far + fifth, far + fifth)};
  counters = {};
  {
    CounterScope scope(&counters);
    EXPECT_EQ(ring_orientation(line), Sign::Zero);
  }
  EXPECT_EQ(counters, (KernelCounters{0, 1, 0}));
  // The same, nudged by 2^-80: a non-zero area far below the doubles' resolution.
  const std::vector<RatPoint> nudged{line[0], line[1], RatPoint(line[2].x(), line[2].y() + pow2(-80))};
  EXPECT_EQ(ring_orientation(nudged), sign_of(ref_twice_area(nudged)));
  EXPECT_NE(ring_orientation(nudged), Sign::Zero);
  // Random rational rings against the direct sum.
  std::mt19937_64 rng(test_seed() + 4);
  for (int i = 0; i < 500; ++i) {
    std::vector<RatPoint> ring;
    for (std::size_t k = 0; k < 3 + rng() % 6; ++k) {
      auto r = [&] { return static_cast<long>(rng() % 20001) - 10000; };
      auto d = [&] { return 1 + static_cast<long>(rng() % 50); };
      ring.push_back(rat(r(), d(), r(), d()));
    }
    EXPECT_EQ(twice_signed_area(ring), ref_twice_area(ring));
    EXPECT_EQ(ring_orientation(ring), sign_of(ref_twice_area(ring)));
  }
}

TEST(ShoelaceTerm, SmallAndRational) {
  const Coord s = (Coord{1} << 36) - 1;
  for (const auto& [a, b] : std::vector<std::pair<RatPoint, RatPoint>>{
           {RatPoint(Point{s, -s}), RatPoint(Point{s, s})},
           {RatPoint(Point{s + 1, -s}), RatPoint(Point{-s, s})},
           {rat(1, 3, -2, 7), rat(5, 11, 13, 17)},
           {rat(1, 3, 2, 3), rat(2, 3, 4, 3)}}) {  // on a line through the origin: zero
    EXPECT_EQ(shoelace_term(a, b), a.x() * b.y() - b.x() * a.y());
    EXPECT_EQ(shoelace_term(b, a), -(a.x() * b.y() - b.x() * a.y()));
  }
}

TEST(Midpoint, IntegerHalfIntegerAndRational) {
  EXPECT_EQ(midpoint(Point{-kM, kM}, Point{kM, -kM}), RatPoint(Point{0, 0}));
  EXPECT_TRUE(midpoint(Point{-kM, kM}, Point{kM, -kM}).is_small());
  EXPECT_EQ(midpoint(Point{kM, kM}, Point{kM - 1, kM}), RatPoint(mpq_class(2 * kM - 1, 2), mpq_class(kM)));
  EXPECT_EQ(midpoint(rat(1, 3, 1, 5), rat(2, 3, 4, 5)), rat(1, 2, 1, 2));
  EXPECT_EQ(midpoint(rat(1, 3, 1, 5), rat(1, 3, 1, 5)), rat(1, 3, 1, 5));
}

TEST(Centroid, ExactThirds) {
  EXPECT_EQ(centroid(Point{kM, kM}, Point{-kM, kM}, Point{0, -kM}), RatPoint(mpq_class(0), mpq_class(kM, 3)));
  EXPECT_EQ(centroid(rat(1, 3, 0, 1), rat(1, 3, 0, 1), rat(1, 3, 0, 1)), rat(1, 3, 0, 1));
  EXPECT_EQ(centroid(Point{0, 0}, Point{3, 0}, Point{0, 3}), RatPoint(Point{1, 1}));
}

TEST(Perpendicular, TurnsCounterClockwise) {
  const RatPoint a(Point{1, 2}), b(Point{kM, -kM});
  const RatPoint n = perpendicular(a, b);
  EXPECT_EQ(n, RatPoint(Point{kM + 2, kM - 1}));
  EXPECT_TRUE(n.is_small());
  EXPECT_EQ(dot_sign(RatPoint(Point{0, 0}), n, b - a), Sign::Zero);
  EXPECT_EQ(orientation(RatPoint(Point{0, 0}), b - a, n), Sign::Positive);
  const RatPoint p = rat(1, 3, 1, 5), q = rat(2, 7, -3, 4);
  EXPECT_EQ(perpendicular(p, q), RatPoint(mpq_class(-(q.y() - p.y())), mpq_class(q.x() - p.x())));
  EXPECT_EQ(perpendicular(p, p), RatPoint(Point{0, 0}));
}

}  // namespace
}  // namespace msum
