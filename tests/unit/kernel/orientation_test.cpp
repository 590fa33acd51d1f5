// SPDX-License-Identifier: Apache-2.0
// Unit tests of orientation on Point and RatPoint: signs, permutations, range edges, filter fallback.
#include <gtest/gtest.h>

#include <array>
#include <cstdlib>
#include <iostream>
#include <numeric>
#include <random>
#include <vector>

#include "msum/kernel.hpp"
#include "unit/kernel/kernel_test_util.hpp"

namespace msum {

// Readable failure messages for Sign (internal linkage: other test files may print it too).
[[maybe_unused]] static void PrintTo(Sign v, std::ostream* os) { *os << "Sign(" << static_cast<int>(v) << ")"; }

namespace {

using kernel_test::pow2;
using kernel_test::test_seed;

__extension__ typedef __int128 i128;

// Straightforward exact reference: sign of (b - a) x (c - a) in mpq_class.
int ref_orient(const mpq_class& ax, const mpq_class& ay, const mpq_class& bx, const mpq_class& by,
               const mpq_class& cx, const mpq_class& cy) {
  mpq_class d = (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
  return sgn(d);
}
int ref_orient(const RatPoint& a, const RatPoint& b, const RatPoint& c) {
  return ref_orient(a.x(), a.y(), b.x(), b.y(), c.x(), c.y());
}
int ref_orient(const Point& a, const Point& b, const Point& c) {
  i128 d = static_cast<i128>(b.x - a.x) * (c.y - a.y) - static_cast<i128>(b.y - a.y) * (c.x - a.x);
  return d > 0 ? 1 : (d < 0 ? -1 : 0);
}
// What the double filter alone would say (no error bound): used to prove a test case is hard.
int naive_double_orient(const Point& a, const Point& b, const Point& c) {
  double d = (double(b.x) - double(a.x)) * (double(c.y) - double(a.y)) -
             (double(b.y) - double(a.y)) * (double(c.x) - double(a.x));
  return d > 0 ? 1 : (d < 0 ? -1 : 0);
}
int naive_double_orient(const RatPoint& a, const RatPoint& b, const RatPoint& c) {
  double d = (b.fx() - a.fx()) * (c.fy() - a.fy()) - (b.fy() - a.fy()) * (c.fx() - a.fx());
  return d > 0 ? 1 : (d < 0 ? -1 : 0);
}

int s(Sign v) { return static_cast<int>(v); }

// orientation must be invariant under even permutations and flip under odd ones.
template <class P>
void expect_permutation_signs(const P& a, const P& b, const P& c, int expected) {
  EXPECT_EQ(s(orientation(a, b, c)), expected);
  EXPECT_EQ(s(orientation(b, c, a)), expected);
  EXPECT_EQ(s(orientation(c, a, b)), expected);
  EXPECT_EQ(s(orientation(b, a, c)), -expected);
  EXPECT_EQ(s(orientation(a, c, b)), -expected);
  EXPECT_EQ(s(orientation(c, b, a)), -expected);
}

// Extended Euclid: returns (u, v) with p v - q u = 1 for coprime p, q > 0.
std::pair<i128, i128> bezout(i128 p, i128 q) {
  // Find x, y with p x + q y = 1, then v = x, u = -y.
  i128 old_r = p, r = q, old_s = 1, s_ = 0, old_t = 0, t = 1;
  while (r != 0) {
    i128 quo = old_r / r;
    i128 tmp = old_r - quo * r;
    old_r = r;
    r = tmp;
    tmp = old_s - quo * s_;
    old_s = s_;
    s_ = tmp;
    tmp = old_t - quo * t;
    old_t = t;
    t = tmp;
  }
  EXPECT_EQ(old_r, 1);
  return {-old_t, old_s};
}

// ---- Grid points ------------------------------------------------------------------------

TEST(Orientation, PointLeftRightCollinear) {
  Point a{0, 0}, b{4, 0};
  EXPECT_EQ(orientation(a, b, Point{2, 1}), Sign::Positive);
  EXPECT_EQ(orientation(a, b, Point{2, -1}), Sign::Negative);
  EXPECT_EQ(orientation(a, b, Point{2, 0}), Sign::Zero);
  EXPECT_EQ(orientation(a, b, Point{-7, 0}), Sign::Zero);
  EXPECT_EQ(orientation(a, b, Point{9, 0}), Sign::Zero);
  EXPECT_EQ(orientation(a, a, Point{3, 5}), Sign::Zero) << "repeated point";
  EXPECT_EQ(orientation(Point{1, 1}, Point{1, 1}, Point{1, 1}), Sign::Zero);
}

TEST(Orientation, PointPermutationsFlipSign) {
  expect_permutation_signs(Point{0, 0}, Point{4, 0}, Point{2, 1}, 1);
  expect_permutation_signs(Point{0, 0}, Point{4, 0}, Point{2, -1}, -1);
  expect_permutation_signs(Point{0, 0}, Point{4, 0}, Point{2, 0}, 0);
  expect_permutation_signs(Point{-3, 7}, Point{11, -2}, Point{5, 5}, ref_orient(Point{-3, 7}, Point{11, -2}, Point{5, 5}));
}

TEST(Orientation, PointAtInputRangeCorners) {
  const Coord K = kMaxAbsCoord;
  expect_permutation_signs(Point{-K, -K}, Point{K, -K}, Point{K, K}, 1);
  expect_permutation_signs(Point{-K, -K}, Point{K, K}, Point{K, -K}, -1);
  expect_permutation_signs(Point{-K, -K}, Point{K, K}, Point{0, 0}, 0);
  expect_permutation_signs(Point{-K, K}, Point{K, -K}, Point{K - 1, -K + 1}, 0);
  expect_permutation_signs(Point{-K, K}, Point{K, -K}, Point{K - 1, -K + 2}, 1);
  expect_permutation_signs(Point{-K, K}, Point{K, -K}, Point{K - 1, -K}, -1);
}

TEST(Orientation, PointSumsOfTwoInputPointsNearDegenerate) {
  // Sums of two input points: |c| <= 2K = 2^32 - 2; differences up to 2^33 - 4.
  const i128 L = 2 * static_cast<i128>(kMaxAbsCoord);
  std::mt19937_64 rng(test_seed());
  SCOPED_TRACE("seed " + std::to_string(test_seed()));
  std::uniform_int_distribution<std::int64_t> dir(Coord{1} << 32, 2 * (Coord{1} << 32) - 8);
  int naive_wrong = 0, cases = 0;
  for (int i = 0; i < 400; ++i) {
    i128 p = dir(rng), q = dir(rng);
    i128 g = p, h = q;
    while (h != 0) {
      i128 t = g % h;
      g = h;
      h = t;
    }
    if (g != 1) continue;
    // a at the bottom-left corner, b = a + (p, q) inside the range.
    Point a{static_cast<Coord>(-L), static_cast<Coord>(-L)};
    Point b{static_cast<Coord>(-L + p), static_cast<Coord>(-L + q)};
    auto [u, v] = bezout(p, q);  // p v - q u = 1
    // Move (u, v) along (p, q) into 0 <= u < p: then 0 < v <= q and c lies inside the range.
    while (u < 0) u += p, v += q;
    while (u >= p) u -= p, v -= q;
    Point c{static_cast<Coord>(-L + u), static_cast<Coord>(-L + v)};
    ASSERT_LE(std::abs(c.x), L);
    ASSERT_LE(std::abs(c.y), L);
    ++cases;
    ASSERT_EQ(ref_orient(a, b, c), 1);
    expect_permutation_signs(a, b, c, 1);
    // The mirror lattice point a + (p - u, q - v) is exactly one unit on the other side.
    Point c2{static_cast<Coord>(-L + p - u), static_cast<Coord>(-L + q - v)};
    ASSERT_EQ(ref_orient(a, b, c2), -1);
    expect_permutation_signs(a, b, c2, -1);
    if (naive_double_orient(a, b, c) != 1 || naive_double_orient(b, c, a) != 1 || naive_double_orient(c, a, b) != 1 ||
        naive_double_orient(a, b, c2) != -1 || naive_double_orient(b, c2, a) != -1)
      ++naive_wrong;
  }
  ASSERT_GT(cases, 100);
  // The cases must be hard: a plain double evaluation gets many of them wrong.
  EXPECT_GT(naive_wrong, cases / 4) << "cases: " << cases;
}

TEST(Orientation, PointCollinearAcrossRangeOfSums) {
  // Exactly collinear triples m + i (p, q), m + j (p, q), m + k (p, q) with directions of every
  // size, spread over the range of sums of two input points; and the same moved by one unit.
  const Coord L = 2 * kMaxAbsCoord;
  std::uint64_t seed = test_seed() + 1;
  SCOPED_TRACE("seed " + std::to_string(seed));
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<Coord> center(-L / 2, L / 2);
  std::uniform_int_distribution<int> bits(0, 30);
  for (int n = 0; n < 3000; ++n) {
    int e = bits(rng);
    Coord span = Coord{1} << e;
    std::uniform_int_distribution<Coord> dir(-span, span), mult(-(Coord{1} << (30 - e)), Coord{1} << (30 - e));
    Point m{center(rng), center(rng)};
    Coord p = dir(rng), q = dir(rng);
    Coord i = mult(rng), j = mult(rng), k = mult(rng);
    Point a{m.x + i * p, m.y + i * q}, b{m.x + j * p, m.y + j * q}, c{m.x + k * p, m.y + k * q};
    expect_permutation_signs(a, b, c, 0);
    for (Point off : {Point{0, 1}, Point{0, -1}, Point{1, 0}, Point{-1, 0}}) {
      Point c1{c.x + off.x, c.y + off.y};
      int r = ref_orient(a, b, c1);
      expect_permutation_signs(a, b, c1, r);
      expect_permutation_signs(RatPoint(a), RatPoint(b), RatPoint(c1), r);
    }
  }
}

TEST(Orientation, PointRandomAgainstReference) {
  const Coord L = 2 * kMaxAbsCoord;
  std::uint64_t seed = test_seed() + 2;
  std::cout << "[ seed     ] Orientation.PointRandomAgainstReference seed=" << seed << "\n";
  SCOPED_TRACE("seed " + std::to_string(seed));
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<Coord> coord(-L, L), small(-3, 3);
  for (int i = 0; i < 5000; ++i) {
    Point a{coord(rng), coord(rng)}, b{coord(rng), coord(rng)};
    // c near the line through a and b: a + (b - a)/2 rounded, plus a tiny offset.
    Point c{a.x + (b.x - a.x) / 2 + small(rng), a.y + (b.y - a.y) / 2 + small(rng)};
    if (std::abs(c.x) > L || std::abs(c.y) > L) continue;
    int e = ref_orient(a, b, c);
    ASSERT_EQ(s(orientation(a, b, c)), e) << i;
    ASSERT_EQ(s(orientation(RatPoint(a), RatPoint(b), RatPoint(c))), e) << i;
  }
}

// ---- Rational points --------------------------------------------------------------------

TEST(Orientation, RatPointAgreesWithPointOnGrid) {
  const Coord K = kMaxAbsCoord;
  std::array<Point, 6> pts = {Point{0, 0}, Point{K, K}, Point{-K, K}, Point{3, -7}, Point{-K, -K + 1}, Point{K - 2, 1}};
  for (const Point& a : pts)
    for (const Point& b : pts)
      for (const Point& c : pts)
        EXPECT_EQ(orientation(RatPoint(a), RatPoint(b), RatPoint(c)), orientation(a, b, c));
}

TEST(Orientation, RatPointPermutationsFlipSign) {
  RatPoint a(mpq_class(1, 3), mpq_class(-2, 7)), b(mpq_class(22, 7), mpq_class(5, 11)), c(mpq_class(-9, 4), mpq_class(8));
  expect_permutation_signs(a, b, c, ref_orient(a, b, c));
  // Exactly collinear: c = a + 5/13 (b - a).
  mpq_class t(5, 13);
  RatPoint d(a.x() + t * (b.x() - a.x()), a.y() + t * (b.y() - a.y()));
  expect_permutation_signs(a, b, d, 0);
}

TEST(Orientation, BigIntegersBeyondDoublePrecisionCollinear) {
  // Coordinates > 2^53: the doubles cannot tell x from x + 1, only the exact path can.
  mpz_class X = (mpz_class(1) << 60) + 1, Y = (mpz_class(1) << 61) + 3;
  RatPoint a{mpq_class(X), mpq_class(Y)};
  RatPoint b(mpq_class(X + 1), mpq_class(Y + 1));
  RatPoint c(mpq_class(X + 2), mpq_class(Y + 2));
  RatPoint d(mpq_class(X + 2), mpq_class(Y + 3));
  RatPoint e(mpq_class(X + 3), mpq_class(Y + 2));
  ASSERT_FALSE(a.is_small());
  ASSERT_EQ(a.fx(), b.fx()) << "the test needs the doubles to coincide";
  KernelCounters counts;
  const CounterScope counting(&counts);
  auto before = counts.exact;
  expect_permutation_signs(a, b, c, 0);
  EXPECT_GE(counts.exact - before, 6u) << "collinear big triples need the exact path";
  expect_permutation_signs(a, b, d, 1);
  expect_permutation_signs(a, b, e, -1);
}

TEST(Orientation, BigIntegersJustAboveSmallBoundary) {
  const Coord lim = Coord{1} << detail::kSmallBits;
  RatPoint a(Point{-lim, -lim}), b(Point{lim, lim}), c(Point{lim - 1, lim - 1}), d(Point{0, 1});
  ASSERT_FALSE(a.is_small());
  ASSERT_TRUE(c.is_small());
  expect_permutation_signs(a, b, c, 0);
  expect_permutation_signs(a, b, d, 1);
  expect_permutation_signs(a, b, RatPoint(Point{1, 0}), -1);
  // Off the line by one unit at the far corner.
  RatPoint far(Point{lim, lim - 1});
  expect_permutation_signs(a, c, far, -1);
}

TEST(Orientation, ClearCutRationalCaseIsFiltered) {
  RatPoint a(mpq_class(1, 3), mpq_class(0)), b(mpq_class(10, 3), mpq_class(1, 7)), c(mpq_class(1, 5), mpq_class(9, 2));
  KernelCounters counts;
  const CounterScope counting(&counts);
  auto before = counts;
  EXPECT_EQ(orientation(a, b, c), Sign::Positive);
  EXPECT_EQ(counts.exact, before.exact);
  EXPECT_EQ(counts.filtered, before.filtered + 1);
}

TEST(Orientation, SmallIntegerPathIsCountedAsFiltered) {
  KernelCounters counts;
  const CounterScope counting(&counts);
  auto before = counts;
  EXPECT_EQ(orientation(RatPoint(Point{0, 0}), RatPoint(Point{1, 0}), RatPoint(Point{2, 0})), Sign::Zero);
  EXPECT_EQ(counts.exact, before.exact);
  EXPECT_EQ(counts.filtered, before.filtered + 1);
}

// Intersection point of the lines through (a, b) and (c, d), computed independently in mpq.
RatPoint ref_line_point(const RatPoint& a, const RatPoint& b, const RatPoint& c, const RatPoint& d) {
  mpq_class r1x = b.x() - a.x(), r1y = b.y() - a.y(), r2x = d.x() - c.x(), r2y = d.y() - c.y();
  mpq_class den = r1x * r2y - r1y * r2x;
  mpq_class t = ((c.x() - a.x()) * r2y - (c.y() - a.y()) * r2x) / den;
  return RatPoint(a.x() + t * r1x, a.y() + t * r1y);
}

// Random "long, nearly parallel" lines across the coordinate range: their crossings are
// rationals with big numerators and denominators.
struct RandomRationalPoints {
  explicit RandomRationalPoints(std::uint64_t seed) : rng(seed) {}
  std::mt19937_64 rng;
  RatPoint next() {
    const Coord K = kMaxAbsCoord;
    std::uniform_int_distribution<Coord> jitter(-1000, 1000), coord(-K, K), kind(0, 3);
    Coord k = kind(rng);
    if (k == 0) {  // nearly parallel long segments
      RatPoint a(Point{-K, -K + jitter(rng)}), b(Point{K, K - std::abs(jitter(rng))});
      RatPoint c(Point{-K + std::abs(jitter(rng)), -K}), d(Point{K, K + jitter(rng) % 7 - 7});
      if (ref_orient(a, b, c) == 0 && ref_orient(a, b, d) == 0) return a;
      mpq_class r1x = b.x() - a.x(), r1y = b.y() - a.y(), r2x = d.x() - c.x(), r2y = d.y() - c.y();
      if (r1x * r2y - r1y * r2x == 0) return c;
      return ref_line_point(a, b, c, d);
    }
    if (k == 1) {  // generic crossing: huge denominators
      RatPoint a(Point{coord(rng), coord(rng)}), b(Point{coord(rng), coord(rng)});
      RatPoint c(Point{coord(rng), coord(rng)}), d(Point{coord(rng), coord(rng)});
      mpq_class r1x = b.x() - a.x(), r1y = b.y() - a.y(), r2x = d.x() - c.x(), r2y = d.y() - c.y();
      if (r1x * r2y - r1y * r2x == 0) return a;
      return ref_line_point(a, b, c, d);
    }
    if (k == 2) {  // a random fraction with a 60-bit denominator
      mpz_class den = (mpz_class(rng() >> 4) | 1);
      mpz_class nx = mpz_class(static_cast<long>(coord(rng))) * den + static_cast<long>(rng() >> 40);
      mpz_class ny = mpz_class(static_cast<long>(coord(rng))) * den - static_cast<long>(rng() >> 40);
      return RatPoint(mpq_class(nx, den), mpq_class(ny, den));
    }
    return RatPoint(Point{coord(rng), coord(rng)});
  }
  mpq_class fraction() {  // a rational t in about [-1, 2] with up to 40-bit parts
    std::uniform_int_distribution<std::int64_t> den(1, std::int64_t{1} << 40);
    std::int64_t d = den(rng);
    std::uniform_int_distribution<std::int64_t> num(-d, 2 * d);
    mpq_class t(num(rng), d);
    t.canonicalize();
    return t;
  }
};

TEST(Orientation, RationalRandomAgainstMpqReference) {
  std::uint64_t seed = test_seed() + 3;
  std::cout << "[ seed     ] Orientation.RationalRandomAgainstMpqReference seed=" << seed << "\n";
  SCOPED_TRACE("seed " + std::to_string(seed));
  RandomRationalPoints gen(seed);
  for (int i = 0; i < 3000; ++i) {
    RatPoint a = gen.next(), b = gen.next(), c = gen.next();
    int e = ref_orient(a, b, c);
    ASSERT_EQ(s(orientation(a, b, c)), e) << "case " << i << ": " << a.to_string() << " | " << b.to_string()
                                          << " | " << c.to_string();
    ASSERT_EQ(s(orientation(c, b, a)), -e) << "case " << i;
  }
}

TEST(Orientation, RationalExactlyCollinearTriplesNeedExactPath) {
  std::uint64_t seed = test_seed() + 4;
  std::cout << "[ seed     ] Orientation.RationalExactlyCollinearTriplesNeedExactPath seed=" << seed << "\n";
  SCOPED_TRACE("seed " + std::to_string(seed));
  RandomRationalPoints gen(seed);
  int naive_wrong = 0, cases = 0;
  for (int i = 0; i < 3000; ++i) {
    RatPoint a = gen.next(), b = gen.next();
    if (a == b) continue;
    mpq_class t = gen.fraction();
    RatPoint c(a.x() + t * (b.x() - a.x()), a.y() + t * (b.y() - a.y()));
    ASSERT_EQ(ref_orient(a, b, c), 0);
    ++cases;
    // Repeated points may be answered without the exact path; distinct non-small ones may not.
    const bool needs_exact = !(a.is_small() && b.is_small() && c.is_small()) && !(c == a) && !(c == b);
    KernelCounters counts;
    const CounterScope counting(&counts);
    auto before = counts.exact;
    ASSERT_EQ(orientation(a, b, c), Sign::Zero) << "case " << i << ": " << a.to_string() << " | " << b.to_string()
                                                << " | t=" << t.get_str();
    ASSERT_EQ(orientation(b, c, a), Sign::Zero) << "case " << i;
    ASSERT_EQ(orientation(c, b, a), Sign::Zero) << "case " << i;
    if (needs_exact) {
      EXPECT_EQ(counts.exact - before, 3u) << "case " << i;
    }
    if (naive_double_orient(a, b, c) != 0 || naive_double_orient(b, c, a) != 0) ++naive_wrong;

    // Off the line by a tiny rational amount: the filter cannot decide, the exact sign must win.
    mpq_class eps = pow2(-90) / (b.x().get_den() + 3);
    RatPoint up(c.x(), c.y() + eps), right(c.x() + eps, c.y());
    int eu = ref_orient(a, b, up), er = ref_orient(a, b, right);
    ASSERT_EQ(s(orientation(a, b, up)), eu) << "case " << i;
    ASSERT_EQ(s(orientation(b, up, a)), eu) << "case " << i;
    ASSERT_EQ(s(orientation(up, b, a)), -eu) << "case " << i;
    ASSERT_EQ(s(orientation(a, b, right)), er) << "case " << i;
    ASSERT_EQ(s(orientation(right, a, b)), er) << "case " << i;
  }
  ASSERT_GT(cases, 2900);
  EXPECT_GT(naive_wrong, cases / 10) << "the collinear cases should defeat a plain double evaluation";
}

TEST(Orientation, NearlyParallelCrossingsAreCollinearWithTheirLines) {
  // The crossing of two long, nearly parallel lines lies exactly on both lines; with the line's
  // endpoints it forms exactly collinear triples whose doubles are far from collinear.
  const Coord K = kMaxAbsCoord;
  std::uint64_t seed = test_seed() + 5;
  SCOPED_TRACE("seed " + std::to_string(seed));
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<Coord> j(1, 50);
  for (int i = 0; i < 1000; ++i) {
    RatPoint a(Point{-K, -K + j(rng)}), b(Point{K, K - j(rng)});
    RatPoint c(Point{-K + j(rng), -K}), d(Point{K - j(rng), K});
    mpq_class r1x = b.x() - a.x(), r1y = b.y() - a.y(), r2x = d.x() - c.x(), r2y = d.y() - c.y();
    if (r1x * r2y - r1y * r2x == 0) continue;
    RatPoint p = ref_line_point(a, b, c, d);
    EXPECT_EQ(orientation(a, b, p), Sign::Zero);
    EXPECT_EQ(orientation(p, c, d), Sign::Zero);
    EXPECT_EQ(orientation(d, p, c), Sign::Zero);
    // And one shifted by the smallest amount representable with its own denominator.
    RatPoint q(p.x(), p.y() + mpq_class(1, 1) / p.y().get_den());
    ASSERT_EQ(s(orientation(a, b, q)), ref_orient(a, b, q));
    ASSERT_EQ(s(orientation(c, d, q)), ref_orient(c, d, q));
  }
}

// ---- Filter outside the normal double range ------------------------------------------------
//
// The filter's error bound assumes |fx - x| <= 2^-52 |x| and no underflow. Rational points are a
// public type: nothing stops a caller from building one with a coordinate below 2^-1022 (fx is then
// 0 or subnormal) or from taking differences whose products underflow.

TEST(KernelFilter, OrientationWithCoordinateBelowDoubleRangeIsExact) {
  // a = 0, b = (1, 2^-1100), c = (2^1000, 2^-101): det = 2^-101 - 2^-100 < 0.
  // fy(b) == 0 hides the term 2^-1100 * 2^1000 = 2^-100 from both det and its bound.
  RatPoint a(Point{0, 0}), b(mpq_class(1), pow2(-1100)), c(pow2(1000), pow2(-101));
  ASSERT_EQ(ref_orient(a, b, c), -1);
  EXPECT_EQ(orientation(a, b, c), Sign::Negative);
  EXPECT_EQ(orientation(b, c, a), Sign::Negative);
  EXPECT_EQ(orientation(b, a, c), Sign::Positive);
}

TEST(KernelFilter, OrientationWithUnderflowingProductsIsExact) {
  // All coordinates are normal doubles (about 2^-535), but both products of the determinant land
  // in the subnormal range near 11.5 * 2^-1074, where rounding no longer has relative error u and
  // the bound 2^-49 M underflows to 0. b.y carries a quarter-ulp 2^-602 that its double drops
  // (under truncation and under rounding to nearest alike) and that flips the true sign:
  // x1 y2 = T, fy(b) x2 = T - 196, true y(b) x2 = T - 196 + 369, in units of 2^-1134.
  const mpz_class T = mpz_class(23) << 59;  // 11.5 units of 2^-1074
  const long n = 1476;
  ASSERT_EQ(mpz_class(T % n), 196);
  const mpz_class m = T / n;
  ASSERT_EQ(mpz_sizeinbase(m.get_mpz_t(), 2), 53u);
  RatPoint a(Point{0, 0});
  RatPoint b(23 * pow2(-540), mpq_class(m) * pow2(-600) + pow2(-602));
  RatPoint c(mpq_class(n) * pow2(-534), pow2(-535));
  ASSERT_EQ(ref_orient(a, b, c), -1);
  EXPECT_EQ(orientation(a, b, c), Sign::Negative);
  EXPECT_EQ(orientation(c, a, b), Sign::Negative);
  EXPECT_EQ(orientation(a, c, b), Sign::Positive);
}

TEST(KernelFilter, DotSignWithCoordinateBelowDoubleRangeIsExact) {
  // dot = 1 * (-2^-101) + 2^-1100 * 2^1000 = 2^-101 > 0; the double sees only -2^-101.
  RatPoint a(Point{0, 0}), b(mpq_class(1), pow2(-1100)), c(-pow2(-101), pow2(1000));
  mpq_class ref = (b.x() - a.x()) * (c.x() - a.x()) + (b.y() - a.y()) * (c.y() - a.y());
  ASSERT_GT(sgn(ref), 0);
  EXPECT_EQ(dot_sign(a, b, c), Sign::Positive);
}

TEST(KernelFilter, HugeCoordinatesFallBackToExact) {
  // Coordinates beyond the double range: fx is inf; the filter must not decide.
  RatPoint a(pow2(1100), pow2(1100)), b(pow2(1100) + 1, pow2(1100) + 1), c(pow2(1100) + 2, pow2(1100) + 3);
  EXPECT_EQ(orientation(a, b, c), Sign::Positive);
  EXPECT_EQ(orientation(a, c, b), Sign::Negative);
  RatPoint d(pow2(1100) + 2, pow2(1100) + 2);
  EXPECT_EQ(orientation(a, b, d), Sign::Zero);
}

TEST(KernelFilter, TinyButNormalCoordinatesAreExact) {
  // Collinear and off-by-a-hair at scale 2^-300 (products about 2^-600, still normal).
  RatPoint a(pow2(-300), pow2(-300)), b(pow2(-299), pow2(-299) + pow2(-400)), c(pow2(-298), pow2(-298) + 3 * pow2(-400));
  EXPECT_EQ(s(orientation(a, b, c)), ref_orient(a, b, c));
  RatPoint d(pow2(-298), pow2(-298) + 2 * 3 * pow2(-401));
  EXPECT_EQ(s(orientation(a, b, d)), ref_orient(a, b, d));
  mpq_class t(7, 3);
  RatPoint e(a.x() + t * (b.x() - a.x()), a.y() + t * (b.y() - a.y()));
  EXPECT_EQ(orientation(a, b, e), Sign::Zero);
}

}  // namespace
}  // namespace msum
