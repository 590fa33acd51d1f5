// SPDX-License-Identifier: Apache-2.0
// Unit tests of RatPoint: construction, canonical form, the small-integer boundary at 2^36, +/-, to_string.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <random>

#include "msum/error.hpp"
#include "msum/kernel.hpp"
#include "unit/kernel/kernel_test_util.hpp"

namespace msum {
namespace {

using kernel_test::pow2;

constexpr Coord kSmallLimit = Coord{1} << detail::kSmallBits;  // 2^36: the first non-small value

mpq_class q(long num, long den = 1) {
  mpq_class r(num, den);
  r.canonicalize();
  return r;
}

TEST(RatPoint, DefaultIsOriginAndSmall) {
  RatPoint p;
  EXPECT_EQ(p.x(), 0);
  EXPECT_EQ(p.y(), 0);
  EXPECT_TRUE(p.is_integer());
  EXPECT_TRUE(p.is_small());
  EXPECT_EQ(p.ix(), 0);
  EXPECT_EQ(p.iy(), 0);
  EXPECT_EQ(p, RatPoint(Point{0, 0}));
}

TEST(RatPoint, FromPointKeepsExactValuesAndDoubles) {
  RatPoint p(Point{-kMaxAbsCoord, kMaxAbsCoord});
  EXPECT_EQ(p.x(), mpq_class(-kMaxAbsCoord));
  EXPECT_EQ(p.y(), mpq_class(kMaxAbsCoord));
  EXPECT_EQ(p.fx(), -static_cast<double>(kMaxAbsCoord));
  EXPECT_EQ(p.fy(), static_cast<double>(kMaxAbsCoord));
  EXPECT_TRUE(p.is_integer());
  EXPECT_TRUE(p.is_small());
  EXPECT_EQ(p.ix(), -kMaxAbsCoord);
  EXPECT_EQ(p.iy(), kMaxAbsCoord);
  EXPECT_EQ(p.to_point(), (Point{-kMaxAbsCoord, kMaxAbsCoord}));
}

TEST(RatPoint, FromMpqCanonicalisesEquivalentFractions) {
  RatPoint a(mpq_class(2, 4), mpq_class(-6, 3));  // not canonical as written
  RatPoint b(mpq_class(1, 2), mpq_class(-2));
  EXPECT_EQ(a, b);
  EXPECT_EQ(a.x().get_num(), 1);
  EXPECT_EQ(a.x().get_den(), 2);
  EXPECT_EQ(a.y().get_den(), 1);
  EXPECT_EQ(a.to_string(), "1/2 -2");
  EXPECT_FALSE(a.is_integer());
  EXPECT_FALSE(a.is_small());
}

TEST(RatPoint, NegativeDenominatorIsCanonicalised) {
  mpq_class x;
  mpz_set_si(mpq_numref(x.get_mpq_t()), 3);
  mpz_set_si(mpq_denref(x.get_mpq_t()), -6);  // 3/-6, deliberately non-canonical
  RatPoint p(x, mpq_class(8, 4));
  EXPECT_EQ(p.x(), q(-1, 2));
  EXPECT_GT(p.x().get_den(), 0);
  EXPECT_EQ(p.y(), 2);
  EXPECT_EQ(p.to_string(), "-1/2 2");
}

TEST(RatPoint, IntegerValuedFractionIsIntegerAndSmall) {
  RatPoint p(mpq_class(14, 2), mpq_class(-9, 3));
  EXPECT_TRUE(p.is_integer());
  EXPECT_TRUE(p.is_small());
  EXPECT_EQ(p.ix(), 7);
  EXPECT_EQ(p.iy(), -3);
  EXPECT_EQ(p, RatPoint(Point{7, -3}));
  EXPECT_EQ(p.to_point(), (Point{7, -3}));
}

TEST(RatPoint, IsSmallBoundaryAt2To36FromPoint) {
  const Coord lim = kSmallLimit;
  EXPECT_TRUE(RatPoint(Point{lim - 1, 0}).is_small());
  EXPECT_TRUE(RatPoint(Point{0, lim - 1}).is_small());
  EXPECT_TRUE(RatPoint(Point{-(lim - 1), -(lim - 1)}).is_small());
  EXPECT_FALSE(RatPoint(Point{lim, 0}).is_small());
  EXPECT_FALSE(RatPoint(Point{0, lim}).is_small());
  EXPECT_FALSE(RatPoint(Point{-lim, 0}).is_small());
  EXPECT_FALSE(RatPoint(Point{0, -lim}).is_small());
  EXPECT_FALSE(RatPoint(Point{lim, lim}).is_small());
  // Non-small points are still integers and still convert back.
  RatPoint big(Point{-lim, lim + 5});
  EXPECT_TRUE(big.is_integer());
  EXPECT_EQ(big.to_point(), (Point{-lim, lim + 5}));
}

TEST(RatPoint, IsSmallBoundaryAt2To36FromMpq) {
  const Coord lim = kSmallLimit;
  EXPECT_TRUE(RatPoint(mpq_class(lim - 1), mpq_class(0)).is_small());
  EXPECT_TRUE(RatPoint(mpq_class(-(lim - 1)), mpq_class(lim - 1)).is_small());
  EXPECT_FALSE(RatPoint(mpq_class(lim), mpq_class(0)).is_small());
  EXPECT_FALSE(RatPoint(mpq_class(-lim), mpq_class(0)).is_small());
  EXPECT_FALSE(RatPoint(mpq_class(0), mpq_class(lim)).is_small());
  EXPECT_FALSE(RatPoint(mpq_class(0), mpq_class(-lim)).is_small());
  RatPoint s(mpq_class(lim - 1), mpq_class(-(lim - 1)));
  EXPECT_EQ(s.ix(), lim - 1);
  EXPECT_EQ(s.iy(), -(lim - 1));
  // Both constructors agree on smallness at the boundary.
  for (Coord v : {lim - 1, lim, -(lim - 1), -lim}) {
    EXPECT_EQ(RatPoint(Point{v, 1}).is_small(), RatPoint(mpq_class(v), mpq_class(1)).is_small()) << v;
    EXPECT_EQ(RatPoint(Point{v, 1}), RatPoint(mpq_class(v), mpq_class(1))) << v;
  }
}

TEST(RatPoint, RationalIsNeverSmall) {
  EXPECT_FALSE(RatPoint(mpq_class(1, 2), mpq_class(0)).is_small());
  EXPECT_FALSE(RatPoint(mpq_class(0), mpq_class(1, 3)).is_small());
  EXPECT_FALSE(RatPoint(mpq_class(1, 2), mpq_class(0)).is_integer());
}

TEST(RatPoint, DoubleApproximationWithinDocumentedBound) {
  // The filters rely on |fx - x| <= 2^-50 |x| (kernel.hpp); grid points' doubles are exact.
  const mpq_class vals[] = {q(1, 3), q(-1, 3), q(2, 7), q(-22, 7), mpq_class(mpz_class(1) << 60) + 1,
                            -mpq_class(mpz_class(1) << 60) - 1, pow2(-80) * 3 + pow2(-200)};
  for (const mpq_class& v : vals) {
    RatPoint p(v, -v);
    EXPECT_LE(abs(mpq_class(p.fx()) - v), abs(v) * pow2(-50)) << v.get_str();
    EXPECT_LE(abs(mpq_class(p.fy()) + v), abs(v) * pow2(-50)) << v.get_str();
  }
  // Constructed crossings (with huge denominators) obey the same bound.
  const Coord K = kMaxAbsCoord;
  RatPoint c = line_intersection(RatPoint(Point{-K, -K + 1}), RatPoint(Point{K, K}), RatPoint(Point{-K, K - 3}),
                                 RatPoint(Point{K, -K}));
  EXPECT_FALSE(c.is_integer());
  EXPECT_LE(abs(mpq_class(c.fx()) - c.x()), abs(c.x()) * pow2(-50));
  EXPECT_LE(abs(mpq_class(c.fy()) - c.y()), abs(c.y()) * pow2(-50));
  for (Coord v : {Coord{0}, Coord{1}, -K, K, Coord{1} << 40, -(Coord{1} << 40) - 1}) {
    RatPoint g(Point{v, -v});
    EXPECT_EQ(g.fx(), static_cast<double>(v));
    EXPECT_EQ(g.fy(), static_cast<double>(-v));
  }
}

TEST(RatPoint, ToStringIsExact) {
  EXPECT_EQ(RatPoint(mpq_class(7, 2), mpq_class(-3)).to_string(), "7/2 -3");
  EXPECT_EQ(RatPoint(Point{0, 0}).to_string(), "0 0");
  EXPECT_EQ(RatPoint(Point{-5, 12}).to_string(), "-5 12");
  EXPECT_EQ(RatPoint(mpq_class(-1, 3), mpq_class(22, 7)).to_string(), "-1/3 22/7");
  EXPECT_EQ(RatPoint(mpq_class(mpz_class(1) << 70), mpq_class(mpz_class(1), (mpz_class(1) << 64) + 1)).to_string(),
            "1180591620717411303424 1/18446744073709551617");
  EXPECT_EQ(RatPoint(Point{kSmallLimit, -kSmallLimit}).to_string(), "68719476736 -68719476736");
}

TEST(RatPoint, ToPointOfRationalThrowsInternalError) {
  RatPoint p(mpq_class(1, 2), mpq_class(0));
  EXPECT_THROW(p.to_point(), InternalError);
  RatPoint huge(mpq_class(mpz_class(1) << 80), mpq_class(0));
  EXPECT_THROW(huge.to_point(), InternalError);
}

TEST(RatPoint, AdditionCrossesSmallBoundaryUpward) {
  const Coord lim = kSmallLimit;
  RatPoint a(Point{lim - 1, -(lim - 1)}), one(Point{1, -1});
  ASSERT_TRUE(a.is_small());
  RatPoint s = a + one;
  EXPECT_FALSE(s.is_small());
  EXPECT_EQ(s.x(), mpq_class(lim));
  EXPECT_EQ(s.y(), mpq_class(-lim));
  EXPECT_EQ(s.fx(), static_cast<double>(lim));
  // The largest sum of two small points: 2^37 - 2, still exact.
  RatPoint m = a + a;
  EXPECT_EQ(m.x(), mpq_class(2 * (lim - 1)));
  EXPECT_EQ(m.y(), mpq_class(-2 * (lim - 1)));
  EXPECT_FALSE(m.is_small());
  // 2^35 + 2^35 = 2^36 exactly: not small.
  RatPoint h(Point{lim / 2, lim / 2});
  EXPECT_FALSE((h + h).is_small());
  EXPECT_EQ((h + h), RatPoint(Point{lim, lim}));
}

TEST(RatPoint, AdditionCrossesSmallBoundaryDownward) {
  const Coord lim = kSmallLimit;
  RatPoint big(Point{lim, -lim});
  ASSERT_FALSE(big.is_small());
  RatPoint s = big + RatPoint(Point{-1, 1});
  EXPECT_TRUE(s.is_small()) << "back below 2^36 after the big path";
  EXPECT_EQ(s.ix(), lim - 1);
  EXPECT_EQ(s.iy(), -(lim - 1));
  EXPECT_EQ(s, RatPoint(Point{lim - 1, -(lim - 1)}));
  RatPoint z = big + RatPoint(Point{-lim, lim});
  EXPECT_TRUE(z.is_small());
  EXPECT_EQ(z, RatPoint(Point{0, 0}));
}

TEST(RatPoint, SubtractionAcrossSmallBoundary) {
  const Coord lim = kSmallLimit;
  RatPoint a(Point{lim - 1, 0}), b(Point{-(lim - 1), 0});
  RatPoint d = a - b;
  EXPECT_EQ(d.x(), mpq_class(2 * lim - 2));
  EXPECT_FALSE(d.is_small());
  RatPoint e = b - RatPoint(Point{1, 0});
  EXPECT_EQ(e.x(), mpq_class(-lim));
  EXPECT_FALSE(e.is_small());
  RatPoint f = RatPoint(Point{lim, lim}) - RatPoint(Point{1, lim});
  EXPECT_TRUE(f.is_small());
  EXPECT_EQ(f.ix(), lim - 1);
  EXPECT_EQ(f.iy(), 0);
  RatPoint huge(mpq_class(mpz_class(1) << 100), mpq_class(-(mpz_class(1) << 100)));
  RatPoint g = huge - huge;
  EXPECT_TRUE(g.is_small());
  EXPECT_EQ(g, RatPoint(Point{0, 0}));
}

TEST(RatPoint, RationalSumsThatBecomeIntegerAreSmall) {
  RatPoint a(mpq_class(1, 2), mpq_class(-7, 3)), b(mpq_class(5, 2), mpq_class(1, 3));
  RatPoint s = a + b;
  EXPECT_TRUE(s.is_integer());
  EXPECT_TRUE(s.is_small());
  EXPECT_EQ(s.ix(), 3);
  EXPECT_EQ(s.iy(), -2);
  EXPECT_EQ(s.to_string(), "3 -2");
  RatPoint d = a - a;
  EXPECT_TRUE(d.is_small());
  EXPECT_EQ(d, RatPoint());
  RatPoint m = a - b;
  EXPECT_EQ(m.to_string(), "-2 -8/3");
  EXPECT_FALSE(m.is_small());
}

TEST(RatPoint, MixedSmallAndRationalArithmeticIsExact) {
  RatPoint s(Point{kMaxAbsCoord, -kMaxAbsCoord});
  RatPoint r(mpq_class(1, (1L << 40) + 1), mpq_class(-1, 3));
  RatPoint t = s + r;
  EXPECT_EQ(t.x(), mpq_class(kMaxAbsCoord) + mpq_class(1, (1L << 40) + 1));
  EXPECT_EQ(t.y(), mpq_class(-kMaxAbsCoord) - mpq_class(1, 3));
  EXPECT_EQ(t - r, s);
  EXPECT_TRUE((t - r).is_small());
}

TEST(RatPoint, EqualityIgnoresRepresentation) {
  EXPECT_EQ(RatPoint(Point{5, 5}), RatPoint(mpq_class(10, 2), mpq_class(15, 3)));
  EXPECT_FALSE(RatPoint(Point{5, 5}) == RatPoint(mpq_class(11, 2), mpq_class(5)));
  EXPECT_FALSE(RatPoint(Point{5, 5}) == RatPoint(Point{5, 6}));
}

// Sums and differences of rational points against GMP's mpq arithmetic, across the fixed-width
// path's boundary (every integer below 2^62) and on either side of it: denominators sharing
// factors or coprime, results that reduce to integers, to small points, and to 0.
TEST(RatPoint, RationalSumsAgreeWithGmpAcrossTheFixedWidthBoundary) {
  std::mt19937_64 rng(62);
  auto random_fraction = [&](int bits) {
    const mpz_class den = (mpz_class(rng() >> (64 - std::min(bits, 63))) | 1) * (rng() % 3 == 0 ? 6 : 1);
    mpz_class num(static_cast<long>(rng() >> (64 - std::min(bits, 62))));
    if (bits > 63) num *= mpz_class(static_cast<unsigned long>(rng()));  // beyond 62 bits
    if (rng() % 2) num = -num;
    mpq_class v(num, den == 0 ? mpz_class(1) : den);
    v.canonicalize();
    return v;
  };
  for (int k = 0; k < 4000; ++k) {
    const int bits = std::array<int, 5>{20, 40, 61, 62, 90}[k % 5];
    const mpq_class ax = random_fraction(bits), ay = random_fraction(bits), bx = random_fraction(61), by = random_fraction(bits);
    const RatPoint a(ax, ay), b(bx, by);
    const RatPoint sum = a + b, diff = a - b, zero = a - a;
    ASSERT_EQ(sum.x(), mpq_class(ax + bx)) << ax << " + " << bx;
    ASSERT_EQ(sum.y(), mpq_class(ay + by));
    ASSERT_EQ(diff.x(), mpq_class(ax - bx));
    ASSERT_EQ(diff.y(), mpq_class(ay - by));
    ASSERT_TRUE(zero.is_small());
    ASSERT_EQ(zero, RatPoint(Point{0, 0}));
    // The doubles within the documented bound, the small form exactly when it applies.
    for (const RatPoint* p : {&sum, &diff}) {
      ASSERT_LE(std::fabs(p->fx() - p->x().get_d()), std::ldexp(std::fabs(p->x().get_d()), -51));
      const bool small_ints = p->x().get_den() == 1 && p->y().get_den() == 1 && abs(p->x().get_num()) < kSmallLimit &&
                              abs(p->y().get_num()) < kSmallLimit;
      ASSERT_EQ(p->is_small(), small_ints);
    }
  }
  // A sum of fractions that reduces to a small integer point.
  EXPECT_TRUE((RatPoint(q(1, 3), q(5, 6)) + RatPoint(q(2, 3), q(1, 6))).is_small());
  EXPECT_EQ(RatPoint(q(1, 3), q(5, 6)) + RatPoint(q(2, 3), q(1, 6)), RatPoint(Point{1, 1}));
}

}  // namespace
}  // namespace msum
