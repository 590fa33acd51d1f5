// SPDX-License-Identifier: Apache-2.0
// Exact sums of square roots: square-free forms, exact ties, near-ties, and a squaring oracle.
#include "decompose/length_sum.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <random>

namespace msum::decompose_detail {
namespace {

LengthSum sq(UInt128 a) { return LengthSum::sqrt_of(a); }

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

TEST(LengthSumCompare, EqualSumsWrittenDifferently) {
  EXPECT_EQ(compare(sq(8), 2 * sq(2)), Sign::Zero);
  EXPECT_EQ(compare(sq(18) + sq(2), sq(32)), Sign::Zero);
  EXPECT_EQ(compare(sq(12) + sq(27), 5 * sq(3)), Sign::Zero);
  EXPECT_EQ(compare(sq(50) + sq(9), sq(2) + sq(32) + LengthSum::sqrt_of(9)), Sign::Zero);
  EXPECT_EQ(compare(LengthSum(), LengthSum()), Sign::Zero);
  EXPECT_EQ((sq(8) - 2 * sq(2)).to_string(), "0");
  EXPECT_EQ((sq(8) + sq(2) + sq(4)).to_string(), "2*sqrt(1) + 3*sqrt(2)");
  // Large: sqrt(4 (n^2 + 1)) = 2 sqrt(n^2 + 1), both near 2^31.
  const UInt128 n = 1234567891;
  EXPECT_EQ(compare(sq(4 * (n * n + 1)), sq(n * n + 1) + sq(n * n + 1)), Sign::Zero);
  // Segment lengths: the diagonal of a 3-4-5 triangle, and collinear pieces of a segment.
  EXPECT_EQ(compare(LengthSum::length({0, 0}, {3, 4}), LengthSum::sqrt_of(25)), Sign::Zero);
  EXPECT_EQ(compare(LengthSum::length({0, 0}, {2, 6}), LengthSum::length({0, 0}, {1, 3}) + LengthSum::length({1, 3}, {2, 6})),
            Sign::Zero);
}

TEST(LengthSumCompare, NearTiesBeyondDoublePrecision) {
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

TEST(LengthSumCompare, RandomTwoTermSumsAgainstSquaring) {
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

TEST(SignOfSum, RationalCoefficientsAndHugeRadicands) {
  // (1/2) sqrt(8) - sqrt(2) = 0.
  EXPECT_EQ(sign_of_sum({{mpq_class(1, 2), 8}, {mpq_class(-1), 2}}), Sign::Zero);
  // sqrt(3 * 4^100) = 2^100 sqrt(3): beyond any double-exact filter.
  const mpz_class big = mpz_class(3) << 200;
  EXPECT_EQ(sign_of_sum({{mpq_class(1), big}, {mpq_class(-(mpz_class(1) << 100)), 3}}), Sign::Zero);
  EXPECT_EQ(sign_of_sum({{mpq_class(1), big + 1}, {mpq_class(-(mpz_class(1) << 100)), 3}}), Sign::Positive);
  EXPECT_EQ(sign_of_sum({{mpq_class(1), big - 1}, {mpq_class(-(mpz_class(1) << 100)), 3}}), Sign::Negative);
  // Lengths between rational points: |(0,0)-(3/2,2)| = 5/2.
  const BigTerm l = big_length(RatPoint(mpq_class(0), mpq_class(0)), RatPoint(mpq_class(3, 2), mpq_class(2)));
  EXPECT_EQ(sign_of_sum({l, {mpq_class(-5, 2), 1}}), Sign::Zero);
  // A LengthSum carried over agrees with its own sign.
  const LengthSum s = sq(10) + sq(11) - sq(5) - sq(18);
  EXPECT_EQ(sign_of_sum(to_big_terms(s)), s.sign());
}

}  // namespace
}  // namespace msum::decompose_detail
