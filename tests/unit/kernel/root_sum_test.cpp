// SPDX-License-Identifier: Apache-2.0
// Exact sums of square roots (kernel_metrics.hpp): square-free forms, exact ties, near-ties, a
// squaring oracle, the two-against-two comparison of rationals, and the counters.
#include "msum/kernel_metrics.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <optional>
#include <random>

#include "unit/kernel/kernel_test_util.hpp"

namespace msum {
namespace {

using detail::UInt128;

RootSum sq(UInt128 a) { return RootSum::sqrt_of(a); }

TEST(SquareFreeForm, SmallAndLargeRadicands) {
  auto check = [](UInt128 a, UInt128 f, std::uint64_t s) {
    const SquareFreeForm form = square_free_form(a);
    EXPECT_TRUE(form.f == f && form.s == s) << static_cast<unsigned long long>(a);
  };
  check(1, 1, 1);
  check(2, 2, 1);
  check(8, 2, 2);
  check(12, 3, 2);
  check(72, 2, 6);
  check(360, 10, 6);
  check(UInt128{1} << 64, 1, std::uint64_t{1} << 32);
  check(UInt128{1} << 65, 2, std::uint64_t{1} << 32);
  const std::uint64_t p = 4294967291ull;  // 2^32 - 5, prime
  const std::uint64_t q = 2147483647ull;  // 2^31 - 1, prime
  check(UInt128{p} * p, 1, p);
  check(UInt128{3} * p * p, 3, p);                  // about 2^65.6
  check(UInt128{p} * q, UInt128{p} * q, 1);          // two large primes: the p q case
  check(UInt128{q} * q * 2, 2, q);                   // q^2 cofactor
  check(UInt128{9} * 25 * 49 * 11 * q, 11 * UInt128{q}, 105);
  check(0, 0, 0);
}

TEST(IntegerSqrt, ExactFloors) {
  EXPECT_EQ(integer_sqrt(0), 0u);
  EXPECT_EQ(integer_sqrt(15), 3u);
  EXPECT_EQ(integer_sqrt(16), 4u);
  const std::uint64_t big = (std::uint64_t{1} << 62) + 12345;
  EXPECT_EQ(integer_sqrt(UInt128{big} * big), big);
  EXPECT_EQ(integer_sqrt(UInt128{big} * big - 1), big - 1);
  EXPECT_EQ(integer_sqrt(UInt128{big} * big + 2 * UInt128{big}), big);
}

TEST(RootSumCompare, EqualSumsWrittenDifferently) {
  EXPECT_EQ(compare(sq(8), 2 * sq(2)), Sign::Zero);
  EXPECT_EQ(compare(sq(18) + sq(2), sq(32)), Sign::Zero);
  EXPECT_EQ(compare(sq(12) + sq(27), 5 * sq(3)), Sign::Zero);
  EXPECT_EQ(compare(sq(50) + sq(9), sq(2) + sq(32) + RootSum::sqrt_of(9)), Sign::Zero);
  EXPECT_EQ(compare(RootSum(), RootSum()), Sign::Zero);
  EXPECT_EQ((sq(8) - 2 * sq(2)).to_string(), "0");
  EXPECT_EQ((sq(8) + sq(2) + sq(4)).to_string(), "2*sqrt(1) + 3*sqrt(2)");
  // Large: sqrt(4 (n^2 + 1)) = 2 sqrt(n^2 + 1), both near 2^31.
  const UInt128 n = 1234567891;
  EXPECT_EQ(compare(sq(4 * (n * n + 1)), sq(n * n + 1) + sq(n * n + 1)), Sign::Zero);
  // Segment lengths: the diagonal of a 3-4-5 triangle, and collinear pieces of a segment.
  EXPECT_EQ(compare(RootSum::length({0, 0}, {3, 4}), RootSum::sqrt_of(25)), Sign::Zero);
  EXPECT_EQ(compare(RootSum::length({0, 0}, {2, 6}), RootSum::length({0, 0}, {1, 3}) + RootSum::length({1, 3}, {2, 6})),
            Sign::Zero);
}

TEST(RootSumCompare, NearTiesBeyondDoublePrecision) {
  // sqrt(n^2 + 2n) < n + 1 by about 1 / (2n): relative 5e-19 for n near 2^31.
  for (UInt128 n : {UInt128{2147483646}, UInt128{1000000007}, UInt128{99991}}) {
    EXPECT_EQ(compare(sq(n * n + 2 * n), sq((n + 1) * (n + 1))), Sign::Negative);
    EXPECT_EQ(compare(sq((n + 1) * (n + 1)), sq(n * n + 2 * n)), Sign::Positive);
    // 2 sqrt(n^2 + 1) = sqrt(4 n^2 + 4) < sqrt(4 n^2 + 5).
    EXPECT_EQ(compare(sq(n * n + 1) + sq(n * n + 1), sq(4 * n * n + 5)), Sign::Negative);
    // sqrt(n^2 + 1) + sqrt(n^2 - 1) < 2n, by about 1 / (4 n^3).
    EXPECT_EQ(compare(sq(n * n + 1) + sq(n * n - 1), 2 * sq(n * n)), Sign::Negative);
  }
  // Small sums that the double filter decides: sqrt(10) + sqrt(11) exceeds sqrt(5) + sqrt(18) by
  // about 2e-4; sqrt(2) + sqrt(11) + sqrt(13) is below sqrt(3) + sqrt(6) + sqrt(19).
  EXPECT_EQ(compare(sq(10) + sq(11), sq(5) + sq(18)), Sign::Positive);
  EXPECT_EQ(compare(sq(2) + sq(11) + sq(13), sq(3) + sq(6) + sq(19)), Sign::Negative);
}

// Exact sign of sqrt(a) + sqrt(b) - sqrt(c) - sqrt(d) by repeated squaring in GMP integers.
Sign squaring_oracle(const mpz_class& a, const mpz_class& b, const mpz_class& c, const mpz_class& d) {
  // (sqrt a + sqrt b)^2 - (sqrt c + sqrt d)^2 = X + 2 (sqrt(ab) - sqrt(cd)), both sides >= 0.
  const mpz_class x = a + b - c - d, p = a * b, q = c * d;
  const int dsign = sgn(mpz_class(p - q));
  const int xsign = sgn(x);
  if (xsign >= 0 && dsign >= 0) return (xsign == 0 && dsign == 0) ? Sign::Zero : Sign::Positive;
  if (xsign <= 0 && dsign <= 0) return Sign::Negative;
  // Opposite signs: compare |X| with 2 |sqrt p - sqrt q|, i.e. X^2 with 4 (p + q) - 8 sqrt(pq).
  const mpz_class y = x * x - 4 * (p + q);  // sign of X^2 - 4 D^2 = y + 8 sqrt(pq)
  int bigger_x;
  if (y >= 0) {
    bigger_x = (y == 0 && p * q == 0) ? 0 : 1;
  } else {
    const mpz_class lhs = 64 * p * q, rhs = y * y;
    bigger_x = lhs > rhs ? 1 : (lhs == rhs ? 0 : -1);
  }
  if (bigger_x == 0) return Sign::Zero;
  const int s = bigger_x > 0 ? xsign : dsign;
  return s > 0 ? Sign::Positive : Sign::Negative;
}

mpz_class to_mpz(std::uint64_t v) { return mpz_class(static_cast<unsigned long>(v)); }

TEST(RootSumCompare, RandomTwoTermSumsAgainstSquaring) {
  std::mt19937_64 rng(20240611);
  int ties = 0;
  for (int iter = 0; iter < 4000; ++iter) {
    const int bits = 4 + static_cast<int>(rng() % 60);
    const std::uint64_t mask = bits >= 64 ? ~0ull : ((1ull << bits) - 1);
    std::uint64_t a = rng() & mask, b = rng() & mask, c = rng() & mask;
    // d close to (sqrt a + sqrt b - sqrt c)^2, so the sums nearly tie; sometimes exactly.
    const long double t = std::sqrt(static_cast<long double>(a)) + std::sqrt(static_cast<long double>(b)) -
                          std::sqrt(static_cast<long double>(c));
    // t * t reaches 2^65; converting that to uint64 is undefined (UBSan in scripts/test.sh), so
    // such a d is drawn like the others.
    const bool fits = t > 0 && t * t < 0x1p64L;
    std::uint64_t d = fits ? static_cast<std::uint64_t>(t * t) + (rng() % 3) - 1 : rng() & mask;
    if (iter % 10 == 0) {  // exact ties: k sqrt(s) + m sqrt(s) = (k + m) sqrt(s) + 0
      const std::uint64_t s = (rng() & 0xFFFFFFF) + 1, k = 1 + rng() % 1000, m = 1 + rng() % 1000;
      a = s * k * k;
      b = s * m * m;
      c = s * (k + m) * (k + m);
      d = 0;
    }
    const Sign expected = squaring_oracle(to_mpz(a), to_mpz(b), to_mpz(c), to_mpz(d));
    ties += expected == Sign::Zero;
    EXPECT_EQ(compare(sq(a) + sq(b), sq(c) + sq(d)), expected) << a << " " << b << " " << c << " " << d;
  }
  EXPECT_GT(ties, 300);
}

TEST(SignOfRootSum, RationalCoefficientsAndHugeRadicands) {
  // (1/2) sqrt(8) - sqrt(2) = 0.
  EXPECT_EQ(sign_of_root_sum({{mpq_class(1, 2), 8}, {mpq_class(-1), 2}}), Sign::Zero);
  // sqrt(3 * 4^100) = 2^100 sqrt(3): beyond any double-exact filter.
  const mpz_class big = mpz_class(3) << 200;
  EXPECT_EQ(sign_of_root_sum({{mpq_class(1), big}, {mpq_class(-(mpz_class(1) << 100)), 3}}), Sign::Zero);
  EXPECT_EQ(sign_of_root_sum({{mpq_class(1), big + 1}, {mpq_class(-(mpz_class(1) << 100)), 3}}), Sign::Positive);
  EXPECT_EQ(sign_of_root_sum({{mpq_class(1), big - 1}, {mpq_class(-(mpz_class(1) << 100)), 3}}), Sign::Negative);
  // Lengths between rational points: |(0,0)-(3/2,2)| = 5/2.
  const RationalRootTerm l = length_term(RatPoint(mpq_class(0), mpq_class(0)), RatPoint(mpq_class(3, 2), mpq_class(2)));
  EXPECT_EQ(sign_of_root_sum({l, {mpq_class(-5, 2), 1}}), Sign::Zero);
  // A RootSum carried over agrees with its own sign.
  const RootSum s = sq(10) + sq(11) - sq(5) - sq(18);
  EXPECT_EQ(sign_of_root_sum(to_rational_terms(s)), s.sign());
}

// Sums of square roots of rationals, compared exactly, including ties the doubles cannot see.
TEST(CompareRootSums, TiesAndNearTiesOfRationals) {
  const mpq_class zero = 0;
  EXPECT_EQ(compare_root_sums(2, 8, 18, zero), Sign::Zero);  // sqrt 2 + 2 sqrt 2 = 3 sqrt 2
  EXPECT_EQ(compare_root_sums(1, 4, 9, zero), Sign::Zero);
  EXPECT_EQ(compare_root_sums(mpq_class(1, 4), mpq_class(1, 4), 1, zero), Sign::Zero);
  EXPECT_EQ(compare_root_sums(3, 5, 5, 3), Sign::Zero);
  EXPECT_EQ(compare_root_sums(2, 3, 10, zero), Sign::Negative);  // 3.146 < 3.162
  EXPECT_EQ(compare_root_sums(10, zero, 2, 3), Sign::Positive);
  EXPECT_EQ(compare_root_sums(zero, zero, zero, zero), Sign::Zero);
  // sqrt(N + 1) + sqrt(N - 1) < 2 sqrt(N), by about N^(-3/2) / 4: far below double precision.
  const mpq_class n = mpq_class(mpz_class(1) << 100);
  EXPECT_EQ(compare_root_sums(n + 1, n - 1, n, n), Sign::Negative);
  EXPECT_EQ(compare_root_sums(n, n, n + 1, n - 1), Sign::Positive);
  // Rationals close to a tie: (sqrt 2 + sqrt 8)^2 = 18 exactly, 18 plus or minus 10^-30.
  const mpq_class tiny(mpz_class(1), mpz_class("1000000000000000000000000000000"));
  EXPECT_EQ(compare_root_sums(2, 8, 18 + tiny, zero), Sign::Negative);
  EXPECT_EQ(compare_root_sums(2, 8, 18 - tiny, zero), Sign::Positive);
}

TEST(ExactIntegerSqrt, PerfectSquaresOnly) {
  EXPECT_EQ(exact_integer_sqrt(0), std::optional<std::uint64_t>(0));
  EXPECT_EQ(exact_integer_sqrt(1), std::optional<std::uint64_t>(1));
  EXPECT_FALSE(exact_integer_sqrt(2).has_value());
  const std::uint64_t big = (std::uint64_t{1} << 62) + 12345;
  EXPECT_EQ(exact_integer_sqrt(UInt128{big} * big), std::optional<std::uint64_t>(big));
  EXPECT_FALSE(exact_integer_sqrt(UInt128{big} * big - 1).has_value());
  EXPECT_FALSE(exact_integer_sqrt(UInt128{big} * big + 1).has_value());
}

// The largest lengths of the input range: corners of the box [-(2^31 - 1), 2^31 - 1]^2, whose
// squared lengths reach 2 (2^32 - 2)^2, just below 2^65.
TEST(RootSumCompare, LengthsAtTheCoordinateBound) {
  constexpr Coord m = kMaxAbsCoord;
  const Point lo{-m, -m}, hi{m, m}, mid{0, 0};
  const detail::Int128 side = 2 * detail::Int128{m};
  // The diagonal is side * sqrt(2), exactly, and is the sum of its two halves.
  EXPECT_EQ(compare(RootSum::length(lo, hi), side * RootSum::sqrt_of(2)), Sign::Zero);
  EXPECT_EQ(compare(RootSum::length(lo, hi), RootSum::length(lo, mid) + RootSum::length(mid, hi)), Sign::Zero);
  // One unit off the diagonal: longer than it by about 1 / (2 side sqrt 2), far below a double's
  // resolution of the length (2^32 * 2^-52).
  const Point off{m, m - 1};
  EXPECT_EQ(compare(RootSum::length(lo, off), RootSum::length(lo, hi)), Sign::Negative);
  EXPECT_EQ(compare(RootSum::length(lo, hi), RootSum::length(lo, off)), Sign::Positive);
  // Two sides of the triangle lo, off, hi against the third (triangle inequality, strict).
  EXPECT_EQ(compare(RootSum::length(lo, off) + RootSum::length(off, hi), RootSum::length(lo, hi)), Sign::Positive);
  // Zero-length segments contribute nothing.
  EXPECT_TRUE(RootSum::length(hi, hi).empty());
  EXPECT_EQ(RootSum::length(lo, lo).sign(), Sign::Zero);
}

// sqrt p + sqrt q against sqrt r + sqrt s for random rationals, against the squaring oracle on
// the integers p D^2, ..., s D^2 (D the common denominator): a direct mpq/mpz computation.
TEST(CompareRootSums, RandomRationalsAgainstSquaring) {
  std::mt19937_64 rng(kernel_test::test_seed());
  int ties = 0;
  for (int iter = 0; iter < 3000; ++iter) {
    auto random_rational = [&] {
      const int bits = 1 + static_cast<int>(rng() % 40);
      const mpz_class num(static_cast<unsigned long>(rng() & ((1ull << bits) - 1)));
      const mpz_class den(static_cast<unsigned long>(1 + rng() % 1000));
      mpq_class v(num, den);
      v.canonicalize();
      return v;
    };
    mpq_class p = random_rational(), q = random_rational(), r = random_rational(), s = random_rational();
    if (iter % 7 == 0) {  // a tie: k^2 t + m^2 t against (k + m)^2 t and 0
      const mpq_class t = random_rational() + 1;
      const long k = 1 + static_cast<long>(rng() % 50), m = 1 + static_cast<long>(rng() % 50);
      p = t * k * k;
      q = t * m * m;
      r = t * (k + m) * (k + m);
      s = 0;
    } else if (iter % 7 == 1) {
      s = q;  // sqrt p + sqrt q against sqrt r + sqrt q: the sign of p - r
      r = p + mpq_class(1, 1000000007);
    }
    mpz_class d = 1;
    for (const mpq_class* v : {&p, &q, &r, &s}) mpz_lcm(d.get_mpz_t(), d.get_mpz_t(), v->get_den_mpz_t());
    auto scaled = [&](const mpq_class& v) { return mpz_class(v.get_num() * (d / v.get_den()) * d); };
    const Sign expected = squaring_oracle(scaled(p), scaled(q), scaled(r), scaled(s));
    ties += expected == Sign::Zero;
    EXPECT_EQ(compare_root_sums(p, q, r, s), expected) << p << " " << q << " " << r << " " << s;
    EXPECT_EQ(compare_root_sums(r, s, p, q), -expected) << p << " " << q << " " << r << " " << s;
  }
  EXPECT_GT(ties, 300);
}

TEST(RootSumCounters, FilteredOrExactOncePerPredicate) {
  KernelCounters counters;
  {
    CounterScope scope(&counters);
    EXPECT_EQ(compare(sq(10) + sq(11), sq(5) + sq(18)), Sign::Positive);  // the filter decides
  }
  EXPECT_EQ(counters, (KernelCounters{1, 0, 0}));
  counters = {};
  {
    CounterScope scope(&counters);
    EXPECT_EQ(compare(sq(8), 2 * sq(2)), Sign::Zero);  // a tie: exact
  }
  EXPECT_EQ(counters, (KernelCounters{0, 1, 0}));
  counters = {};
  {
    CounterScope scope(&counters);
    EXPECT_EQ(sign_of_root_sum({{mpq_class(1, 2), 8}, {mpq_class(-1), 2}}), Sign::Zero);
    EXPECT_EQ(sign_of_root_sum({{mpq_class(1), 9}, {mpq_class(-1), 2}}), Sign::Positive);
  }
  EXPECT_EQ(counters, (KernelCounters{1, 1, 0}));
  counters = {};
  {
    CounterScope scope(&counters);
    EXPECT_EQ(compare_root_sums(2, 8, 18, mpq_class(0)), Sign::Zero);       // exact, counted once
    EXPECT_EQ(compare_root_sums(2, 3, 10, mpq_class(0)), Sign::Negative);  // filtered
  }
  EXPECT_EQ(counters, (KernelCounters{1, 1, 0}));
}

}  // namespace
}  // namespace msum
