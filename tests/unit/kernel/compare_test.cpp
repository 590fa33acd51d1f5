// SPDX-License-Identifier: Apache-2.0
// Unit tests of compare_x/compare_y/compare_xy, RatPointLess, dot_sign and compare_angle.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <iostream>
#include <random>
#include <set>
#include <vector>

#include "msum/kernel.hpp"
#include "unit/kernel/kernel_test_util.hpp"

namespace msum {

[[maybe_unused]] static void PrintTo(Sign v, std::ostream* os) { *os << "Sign(" << static_cast<int>(v) << ")"; }

namespace {

using kernel_test::pow2;
using kernel_test::test_seed;

constexpr Coord kLim = Coord{1} << detail::kSmallBits;

RatPoint P(Coord x, Coord y) { return RatPoint(Point{x, y}); }
RatPoint Q(const mpq_class& x, const mpq_class& y) { return RatPoint(x, y); }
mpq_class frac(long n, long d) {
  mpq_class r(n, d);
  r.canonicalize();
  return r;
}
int s(Sign v) { return static_cast<int>(v); }

void expect_antisymmetric(const RatPoint& a, const RatPoint& b) {
  EXPECT_EQ(compare_x(a, b), -compare_x(b, a));
  EXPECT_EQ(compare_y(a, b), -compare_y(b, a));
  EXPECT_EQ(compare_xy(a, b), -compare_xy(b, a));
}

// ---- compare_x / compare_y / compare_xy -------------------------------------------------

TEST(Compare, SmallIntegers) {
  EXPECT_EQ(compare_x(P(1, 5), P(2, -5)), Sign::Negative);
  EXPECT_EQ(compare_x(P(2, 5), P(2, -5)), Sign::Zero);
  EXPECT_EQ(compare_x(P(3, 5), P(2, -5)), Sign::Positive);
  EXPECT_EQ(compare_y(P(1, 5), P(2, -5)), Sign::Positive);
  EXPECT_EQ(compare_y(P(1, -5), P(2, -5)), Sign::Zero);
  EXPECT_EQ(compare_xy(P(1, 9), P(2, -9)), Sign::Negative) << "x decides first";
  EXPECT_EQ(compare_xy(P(2, -9), P(2, 9)), Sign::Negative) << "ties in x broken by y";
  EXPECT_EQ(compare_xy(P(2, 9), P(2, 9)), Sign::Zero);
  EXPECT_EQ(compare_xy(P(-kMaxAbsCoord, kMaxAbsCoord), P(kMaxAbsCoord, -kMaxAbsCoord)), Sign::Negative);
  expect_antisymmetric(P(kLim - 1, 0), P(-(kLim - 1), 0));
}

TEST(Compare, EqualRationalsWrittenDifferently) {
  RatPoint a = Q(mpq_class(2, 4), mpq_class(-6, 4)), b = Q(mpq_class(1, 2), mpq_class(-3, 2));
  EXPECT_EQ(compare_x(a, b), Sign::Zero);
  EXPECT_EQ(compare_y(a, b), Sign::Zero);
  EXPECT_EQ(compare_xy(a, b), Sign::Zero);
  // An integer written as a fraction equals the grid point (one is on the small path, one built from mpq).
  RatPoint c = Q(mpq_class(8, 4), mpq_class(-21, 7)), d = P(2, -3);
  EXPECT_EQ(compare_xy(c, d), Sign::Zero);
  EXPECT_EQ(compare_xy(d, c), Sign::Zero);
  // The same big value reached two ways.
  RatPoint e = Q(mpq_class(mpz_class(1) << 70, 2), mpq_class(0)), f = Q(pow2(69), mpq_class(0));
  EXPECT_EQ(compare_xy(e, f), Sign::Zero);
}

TEST(Compare, BigIntegersBeyondDoublePrecision) {
  // > 2^53: both doubles equal, only the exact path sees the difference.
  RatPoint a = Q(pow2(60), pow2(60)), b = Q(pow2(60) + 1, pow2(60) - 1);
  ASSERT_EQ(a.fx(), b.fx());
  KernelCounters counts;
  const CounterScope counting(&counts);
  auto before = counts.exact;
  EXPECT_EQ(compare_x(a, b), Sign::Negative);
  EXPECT_EQ(compare_y(a, b), Sign::Positive);
  EXPECT_EQ(compare_xy(a, b), Sign::Negative);
  EXPECT_EQ(compare_xy(b, a), Sign::Positive);
  EXPECT_GE(counts.exact - before, 4u);
  EXPECT_EQ(compare_xy(a, Q(pow2(60), pow2(60))), Sign::Zero);
}

TEST(Compare, JustAboveSmallBoundary) {
  // 2^36 is big, 2^36 - 1 small: mixed comparisons across the fast path's edge.
  RatPoint big = P(kLim, -kLim), small = P(kLim - 1, -(kLim - 1));
  ASSERT_FALSE(big.is_small());
  ASSERT_TRUE(small.is_small());
  EXPECT_EQ(compare_x(big, small), Sign::Positive);
  EXPECT_EQ(compare_y(big, small), Sign::Negative);
  EXPECT_EQ(compare_xy(small, big), Sign::Negative);
  EXPECT_EQ(compare_xy(big, P(kLim, -kLim)), Sign::Zero);
  expect_antisymmetric(big, small);
  expect_antisymmetric(P(-kLim, 0), P(-(kLim - 1), 0));
  EXPECT_EQ(compare_x(P(-kLim, 0), P(-(kLim - 1), 0)), Sign::Negative);
}

TEST(Compare, RationalsCloserThanDoublePrecision) {
  RatPoint one = P(1, 1), a = Q(1 + pow2(-60), 1 - pow2(-60));
  ASSERT_EQ(a.fx(), one.fx());  // truncated to 1
  EXPECT_EQ(compare_x(one, a), Sign::Negative);
  EXPECT_EQ(compare_y(one, a), Sign::Positive);
  EXPECT_EQ(compare_xy(a, one), Sign::Positive);
  // Two different fractions with the same double.
  RatPoint b = Q(frac(1, 3), frac(0, 1)), c = Q(frac(1, 3) + pow2(-80), frac(0, 1));
  EXPECT_EQ(compare_x(b, c), Sign::Negative);
  EXPECT_EQ(compare_x(c, b), Sign::Positive);
  // Huge denominators, different values.
  mpz_class d1 = (mpz_class(1) << 100) + 1, d2 = (mpz_class(1) << 100) + 3;
  RatPoint e = Q(mpq_class(mpz_class(1), d1), mpq_class(0)), f = Q(mpq_class(mpz_class(1), d2), mpq_class(0));
  EXPECT_EQ(compare_x(e, f), Sign::Positive);
  EXPECT_EQ(compare_xy(f, e), Sign::Negative);
}

TEST(Compare, MixedKinds) {
  EXPECT_EQ(compare_x(P(3, 0), Q(frac(7, 2), frac(0, 1))), Sign::Negative);
  EXPECT_EQ(compare_x(P(4, 0), Q(frac(7, 2), frac(0, 1))), Sign::Positive);
  EXPECT_EQ(compare_x(P(-4, 0), Q(frac(-7, 2), frac(0, 1))), Sign::Negative);
  EXPECT_EQ(compare_x(Q(pow2(40) + frac(1, 2), frac(0, 1)), P(Coord{1} << 40, 0)), Sign::Positive);
  EXPECT_EQ(compare_x(Q(mpq_class(kLim) - frac(1, 3), frac(0, 1)), P(kLim - 1, 0)), Sign::Positive);
  EXPECT_EQ(compare_x(Q(mpq_class(kLim) - frac(1, 3), frac(0, 1)), P(kLim, 0)), Sign::Negative);
  EXPECT_EQ(compare_xy(P(0, 0), Q(frac(0, 5), frac(-1, 1000000007))), Sign::Positive);
  EXPECT_EQ(compare_y(P(0, 0), Q(frac(0, 1), -pow2(-1000))), Sign::Positive);
  EXPECT_EQ(compare_y(Q(frac(0, 1), pow2(-1100)), P(0, 0)), Sign::Positive) << "value below the double range";
  EXPECT_EQ(compare_y(Q(frac(0, 1), pow2(-1100)), Q(frac(0, 1), pow2(-1101))), Sign::Positive);
  EXPECT_EQ(compare_y(Q(frac(0, 1), pow2(1100)), Q(frac(0, 1), pow2(1100) + 1)), Sign::Negative)
      << "value above the double range";
}

TEST(Compare, RandomAgainstMpqReference) {
  std::uint64_t seed = test_seed() + 10;
  std::cout << "[ seed     ] Compare.RandomAgainstMpqReference seed=" << seed << "\n";
  SCOPED_TRACE("seed " + std::to_string(seed));
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<int> kind(0, 4);
  std::uniform_int_distribution<Coord> coord(-kLim - 5, kLim + 5), tiny(-3, 3);
  auto value = [&](const mpq_class& near) -> mpq_class {
    switch (kind(rng)) {
      case 0: return mpq_class(coord(rng));
      case 1: return near + tiny(rng);
      case 2: {
        mpq_class t(tiny(rng), (mpz_class(rng()) << 20) + 1);
        t.canonicalize();
        return near + t;
      }
      case 3: return near * pow2(64) + tiny(rng);
      default: return mpq_class(near.get_num() * 6, near.get_den() * 6);  // the same value, unreduced
    }
  };
  for (int i = 0; i < 5000; ++i) {
    mpq_class base(coord(rng));
    mpq_class ax = value(base), ay = value(base), bx = value(base), by = value(base);
    RatPoint a(ax, ay), b(bx, by);
    int ex = cmp(a.x(), b.x()), ey = cmp(a.y(), b.y());
    ex = ex > 0 ? 1 : (ex < 0 ? -1 : 0);
    ey = ey > 0 ? 1 : (ey < 0 ? -1 : 0);
    ASSERT_EQ(s(compare_x(a, b)), ex) << a.to_string() << " | " << b.to_string();
    ASSERT_EQ(s(compare_y(a, b)), ey) << a.to_string() << " | " << b.to_string();
    ASSERT_EQ(s(compare_xy(a, b)), ex != 0 ? ex : ey) << a.to_string() << " | " << b.to_string();
    ASSERT_EQ(s(compare_xy(b, a)), -(ex != 0 ? ex : ey));
    ASSERT_EQ(RatPointLess{}(a, b), (ex != 0 ? ex : ey) < 0);
  }
}

TEST(Compare, RatPointLessSortsAndDeduplicatesExactly) {
  std::vector<RatPoint> pts = {Q(mpq_class(2, 4), frac(0, 1)), P(0, 0), Q(frac(1, 2), frac(0, 1)),
                               P(0, -1), Q(pow2(60) + 1, frac(0, 1)), Q(pow2(60), frac(0, 1)),
                               Q(mpq_class(mpz_class(0), mpz_class(7)), mpq_class(-3, 3)), P(kLim, 0), P(kLim - 1, 0)};
  std::set<RatPoint, RatPointLess> set(pts.begin(), pts.end());
  std::vector<RatPoint> sorted(set.begin(), set.end());
  std::vector<RatPoint> expected = {P(0, -1), P(0, 0), Q(frac(1, 2), frac(0, 1)), P(kLim - 1, 0), P(kLim, 0),
                                    Q(pow2(60), frac(0, 1)), Q(pow2(60) + 1, frac(0, 1))};
  ASSERT_EQ(sorted.size(), expected.size());
  for (size_t i = 0; i < expected.size(); ++i) EXPECT_EQ(sorted[i], expected[i]) << i << ": " << sorted[i].to_string();
}

// ---- dot_sign -----------------------------------------------------------------------------

TEST(Compare, DotSignSmallAndRational) {
  EXPECT_EQ(dot_sign(P(0, 0), P(1, 0), P(5, 7)), Sign::Positive);
  EXPECT_EQ(dot_sign(P(0, 0), P(1, 0), P(0, 7)), Sign::Zero);
  EXPECT_EQ(dot_sign(P(0, 0), P(1, 0), P(-1, 7)), Sign::Negative);
  RatPoint o = Q(frac(1, 3), frac(1, 7));
  RatPoint a = Q(frac(1, 3) + 2, frac(1, 7) + 3), b = Q(frac(1, 3) - 3, frac(1, 7) + 2);  // perpendicular
  EXPECT_EQ(dot_sign(o, a, b), Sign::Zero);
  EXPECT_EQ(dot_sign(o, a, Q(b.x() + pow2(-70), b.y())), Sign::Positive);
  EXPECT_EQ(dot_sign(o, a, Q(b.x() - pow2(-70), b.y())), Sign::Negative);
  RatPoint g = Q(pow2(60) + 1, pow2(60)), h = Q(pow2(60) + 1 + 5, pow2(60) + 3), k = Q(pow2(60) + 1 - 3, pow2(60) + 5);
  EXPECT_EQ(dot_sign(g, h, k), Sign::Zero);
}

// ---- compare_angle ------------------------------------------------------------------------

// The 8 axis/diagonal directions in counter-clockwise order from angle 0.
const Coord kDirs[8][2] = {{1, 0}, {1, 1}, {0, 1}, {-1, 1}, {-1, 0}, {-1, -1}, {0, -1}, {1, -1}};

void check_eight_directions(const RatPoint& o, const mpq_class& scale) {
  std::vector<RatPoint> v;
  for (int i = 0; i < 8; ++i) v.emplace_back(o.x() + scale * kDirs[i][0] * (i + 1), o.y() + scale * kDirs[i][1] * (i + 1));
  for (int i = 0; i < 8; ++i)
    for (int j = 0; j < 8; ++j)
      EXPECT_EQ(s(compare_angle(o, v[i], v[j])), i < j ? -1 : (i > j ? 1 : 0))
          << "o=" << o.to_string() << " i=" << i << " j=" << j;
  std::vector<int> order = {5, 2, 7, 0, 3, 6, 1, 4};
  std::vector<RatPoint> shuffled;
  for (int i : order) shuffled.push_back(v[i]);
  std::sort(shuffled.begin(), shuffled.end(),
            [&](const RatPoint& a, const RatPoint& b) { return compare_angle(o, a, b) == Sign::Negative; });
  for (int i = 0; i < 8; ++i) EXPECT_EQ(shuffled[i], v[i]) << i;
}

TEST(Angle, EightDirectionsSortedAroundOrigin) { check_eight_directions(P(0, 0), mpq_class(1)); }

TEST(Angle, EightDirectionsSortedAroundRationalPoint) {
  check_eight_directions(Q(frac(1, 3), frac(-5, 7)), mpq_class(1));
  check_eight_directions(Q(frac(1, 3), frac(-5, 7)), pow2(-70));
}

TEST(Angle, EightDirectionsSortedAroundBigPoint) {
  check_eight_directions(P(kLim, -kLim), mpq_class(1));
  check_eight_directions(Q(pow2(60) + 1, pow2(61) - 1), mpq_class(1));
  check_eight_directions(P(2 * kMaxAbsCoord, -2 * kMaxAbsCoord), mpq_class(1));
}

TEST(Angle, SameDirectionDifferentLengthsIsZero) {
  RatPoint o = P(0, 0);
  EXPECT_EQ(compare_angle(o, P(1, 0), P(5, 0)), Sign::Zero);
  EXPECT_EQ(compare_angle(o, P(-1, 0), P(-5, 0)), Sign::Zero) << "angle pi";
  EXPECT_EQ(compare_angle(o, P(1, 1), P(3, 3)), Sign::Zero);
  EXPECT_EQ(compare_angle(o, P(-2, -1), P(-4, -2)), Sign::Zero);
  EXPECT_EQ(compare_angle(o, P(0, -3), P(0, -1)), Sign::Zero);
  EXPECT_EQ(compare_angle(o, Q(frac(1, 2), frac(1, 3)), P(3, 2)), Sign::Zero);
  RatPoint r = Q(frac(1, 3), frac(2, 3));
  EXPECT_EQ(compare_angle(r, Q(r.x() + frac(3, 7), r.y() - frac(5, 7)), Q(r.x() + 3 * pow2(50), r.y() - 5 * pow2(50))),
            Sign::Zero);
  EXPECT_NE(compare_angle(o, P(1, 1), P(-1, -1)), Sign::Zero) << "opposite directions differ";
  EXPECT_NE(compare_angle(o, P(1, 0), P(-1, 0)), Sign::Zero);
}

TEST(Angle, HalfPlaneBoundaryAtZero) {
  // Angle 0 is the smallest of all; a hair below it (angle just under 2 pi) is the largest.
  RatPoint o = Q(frac(1, 3), frac(1, 3));
  RatPoint zero = Q(o.x() + 1, o.y());
  RatPoint above = Q(o.x() + 1, o.y() + pow2(-90)), below = Q(o.x() + 1, o.y() - pow2(-90));
  RatPoint south = Q(o.x(), o.y() - 1);
  EXPECT_EQ(compare_angle(o, zero, above), Sign::Negative);
  EXPECT_EQ(compare_angle(o, above, zero), Sign::Positive);
  EXPECT_EQ(compare_angle(o, zero, below), Sign::Negative);
  EXPECT_EQ(compare_angle(o, below, zero), Sign::Positive);
  EXPECT_EQ(compare_angle(o, south, below), Sign::Negative);
  EXPECT_EQ(compare_angle(o, above, below), Sign::Negative);
  EXPECT_EQ(compare_angle(o, zero, Q(o.x() + pow2(80), o.y())), Sign::Zero);
}

TEST(Angle, HalfPlaneBoundaryAtPi) {
  // Angle pi belongs to the lower half: after everything strictly above, before everything below.
  RatPoint o = P(7, -3);
  RatPoint pi = P(6, -3);
  RatPoint just_under = Q(mpq_class(6), mpq_class(-3) + pow2(-90));  // angle slightly < pi
  RatPoint just_over = Q(mpq_class(6), mpq_class(-3) - pow2(-90));   // angle slightly > pi
  RatPoint north = P(7, 10), south = P(7, -10);
  EXPECT_EQ(compare_angle(o, just_under, pi), Sign::Negative);
  EXPECT_EQ(compare_angle(o, pi, just_under), Sign::Positive);
  EXPECT_EQ(compare_angle(o, pi, just_over), Sign::Negative);
  EXPECT_EQ(compare_angle(o, just_over, pi), Sign::Positive);
  EXPECT_EQ(compare_angle(o, north, pi), Sign::Negative);
  EXPECT_EQ(compare_angle(o, pi, south), Sign::Negative);
  EXPECT_EQ(compare_angle(o, pi, P(-100, -3)), Sign::Zero);
  EXPECT_EQ(compare_angle(o, pi, P(8, -3)), Sign::Positive) << "pi after 0";
}

TEST(Angle, RandomIsAStrictWeakOrderMatchingAtan2Buckets) {
  // Check against an exact reference: half-plane index, then the cross product sign.
  std::uint64_t seed = test_seed() + 11;
  std::cout << "[ seed     ] Angle.RandomIsAStrictWeakOrderMatchingAtan2Buckets seed=" << seed << "\n";
  SCOPED_TRACE("seed " + std::to_string(seed));
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<Coord> c(-3, 3);
  RatPoint o = Q(frac(1, 3) + pow2(40), frac(-2, 9));
  auto vec = [&]() {
    Coord x, y;
    do {
      x = c(rng);
      y = c(rng);
    } while (x == 0 && y == 0);
    mpq_class len(static_cast<long>(rng() % 1000 + 1), static_cast<long>(rng() % 997 + 1));
    len.canonicalize();
    return RatPoint(o.x() + len * x, o.y() + len * y);
  };
  auto ref = [&](const RatPoint& a, const RatPoint& b) {
    auto half = [&](const RatPoint& p) {
      mpq_class dx = p.x() - o.x(), dy = p.y() - o.y();
      return (dy > 0 || (dy == 0 && dx > 0)) ? 0 : 1;
    };
    int ha = half(a), hb = half(b);
    if (ha != hb) return ha < hb ? -1 : 1;
    mpq_class cr = (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
    return -sgn(cr);
  };
  for (int i = 0; i < 3000; ++i) {
    RatPoint a = vec(), b = vec();
    ASSERT_EQ(s(compare_angle(o, a, b)), ref(a, b)) << a.to_string() << " | " << b.to_string();
    ASSERT_EQ(s(compare_angle(o, b, a)), -ref(a, b));
  }
}

}  // namespace
}  // namespace msum
