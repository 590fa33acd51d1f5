// SPDX-License-Identifier: Apache-2.0
// Convex + convex equals the convex hull of all vertex sums (DESIGN.md oracle), exactly.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "msum/sum.hpp"
#include "support/generators.hpp"

namespace msum {
namespace {

// Independent oracle: Andrew's monotone chain on exact points (tests/support), strictly convex, CCW, starting
// at the lexicographically smallest vertex.
RatRing hull(std::vector<RatPoint> pts) { return gen::convex_hull(std::move(pts)); }

RatRing random_convex(std::mt19937_64& rng, int n, int range, bool rational) {
  std::uniform_int_distribution<int> c(-range, range);
  std::vector<RatPoint> pts;
  for (int i = 0; i < n; ++i) {
    if (rational) {
      pts.emplace_back(mpq_class(c(rng), 7), mpq_class(c(rng), 3));
    } else {
      pts.emplace_back(Point{c(rng), c(rng)});
    }
  }
  return hull(pts);
}

TEST(ConvexSum, EqualsHullOfVertexSumsOnRandomPolygons) {
  for (std::uint64_t seed = 1; seed <= 300; ++seed) {
    std::mt19937_64 rng(seed);
    const bool rational = seed % 3 == 0;
    RatRing a = random_convex(rng, 3 + static_cast<int>(seed % 17), seed % 2 ? 10 : 1000, rational);
    RatRing b = random_convex(rng, 3 + static_cast<int>(seed % 11), seed % 5 ? 10 : 100000, false);
    if (a.size() < 3 || b.size() < 3) continue;
    std::vector<RatPoint> sums;
    for (const auto& p : a)
      for (const auto& q : b) sums.push_back(p + q);
    EXPECT_EQ(convex_sum(a, b), hull(sums)) << "seed " << seed;
    EXPECT_EQ(convex_sum(a, b), convex_sum(b, a)) << "seed " << seed;
  }
}

TEST(ConvexSum, ParallelEdgesMergeAndCollinearInputVerticesVanish) {
  RatRing square = {Point{0, 0}, Point{1, 0}, Point{2, 0}, Point{2, 2}, Point{0, 2}};  // collinear (1,0)
  RatRing unit = {Point{0, 0}, Point{1, 0}, Point{1, 1}, Point{0, 1}};
  RatRing expected = {Point{0, 0}, Point{3, 0}, Point{3, 3}, Point{0, 3}};
  EXPECT_EQ(convex_sum(square, unit), expected);
}

TEST(ConvexSum, TriangleAndItsReflectionGiveAHexagon) {
  RatRing t = {Point{0, 0}, Point{2, 0}, Point{0, 2}};
  RatRing r = {Point{-2, 0}, Point{0, -2}, Point{0, 0}};
  EXPECT_EQ(convex_sum(t, r).size(), 6u);
}

TEST(ConvexSum, CoordinatesAtTheEdgeOfTheRange) {
  const Coord m = kMaxAbsCoord;
  RatRing a = {Point{-m, -m}, Point{m, -m}, Point{m, m}, Point{-m, m}};
  RatRing b = {Point{-m, -m}, Point{m, -m}, Point{0, m}};
  std::vector<RatPoint> sums;
  for (const auto& p : a)
    for (const auto& q : b) sums.push_back(p + q);
  EXPECT_EQ(convex_sum(a, b), hull(sums));
}

}  // namespace
}  // namespace msum
