// SPDX-License-Identifier: Apache-2.0
// compare_x_at_y against a direct evaluation in rationals: small integer points (the __int128
// path), large integers and rationals (the double filter and the exact fallback), and ties.
#include <gtest/gtest.h>

#include <random>

#include "msum/kernel.hpp"

namespace msum {
namespace {

Sign reference(const RatPoint& a0, const RatPoint& a1, const RatPoint& b0, const RatPoint& b1, const RatPoint& p) {
  auto x_at = [&](const RatPoint& a, const RatPoint& b) {
    return mpq_class(a.x() + (p.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y()));
  };
  return sign_of(mpq_class(x_at(a0, a1) - x_at(b0, b1)));
}

RatPoint point(std::mt19937_64& rng, int kind) {
  auto big = [&](std::int64_t range) { return static_cast<std::int64_t>(rng() % (2 * range + 1)) - range; };
  switch (kind) {
    case 0: return RatPoint(Point{big(1000), big(1000)});                  // small, many ties
    case 1: return RatPoint(Point{big(1LL << 35), big(1LL << 35)});        // small, near 2^36
    case 2: return RatPoint(mpq_class(big(1LL << 40)), mpq_class(big(1LL << 40)));  // integers past the small range
    default: return RatPoint(mpq_class(big(1000000), 1 + rng() % 999), mpq_class(big(1000000), 1 + rng() % 999));
  }
}

TEST(RayPredicates, CompareXAtYAgreesWithRationals) {
  std::mt19937_64 rng(20261222);
  int checked = 0;
  for (int kind = 0; kind < 4; ++kind) {
    for (int t = 0; t < 4000; ++t) {
      const RatPoint a0 = point(rng, kind), a1 = point(rng, kind), b0 = point(rng, kind), p = point(rng, kind);
      RatPoint b1 = point(rng, kind);
      if (compare_y(a0, a1) == Sign::Zero || compare_y(b0, b1) == Sign::Zero) continue;
      const Sign expected = reference(a0, a1, b0, b1, p);
      EXPECT_EQ(compare_x_at_y(a0, a1, b0, b1, p), expected) << kind;
      EXPECT_EQ(compare_x_at_y(b0, b1, a0, a1, p), static_cast<Sign>(-static_cast<int>(expected))) << kind;
      // The same line twice, written with its ends swapped: always a tie.
      EXPECT_EQ(compare_x_at_y(a0, a1, a1, a0, p), Sign::Zero);
      ++checked;
    }
  }
  EXPECT_GT(checked, 15000);
}

TEST(RayPredicates, LinesMeetingAtTheQueryHeight) {
  // Both lines pass through (5, 7): equal at y = 7, ordered by slope above and below.
  const RatPoint a0(Point{0, 0}), a1(Point{5, 7}), b0(Point{10, 0}), b1(Point{5, 7});
  EXPECT_EQ(compare_x_at_y(a0, a1, b0, b1, RatPoint(Point{0, 7})), Sign::Zero);
  EXPECT_EQ(compare_x_at_y(a0, a1, b0, b1, RatPoint(Point{0, 6})), Sign::Negative);
  EXPECT_EQ(compare_x_at_y(a0, a1, b0, b1, RatPoint(Point{0, 8})), Sign::Positive);
  // The same with rational points a third of a unit apart from the crossing.
  const RatPoint c(mpq_class(16, 3), mpq_class(22, 3));
  EXPECT_EQ(compare_x_at_y(a0, c, b0, c, RatPoint(mpq_class(0), mpq_class(22, 3))), Sign::Zero);
}

}  // namespace
}  // namespace msum
