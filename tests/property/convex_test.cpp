// SPDX-License-Identifier: Apache-2.0
// Property: for convex inputs the pipeline gives one polygon, the hull of the vertex sums, = convex_sum.
#include <gtest/gtest.h>

#include <random>

#include "property/property_support.hpp"

namespace msum::prop {
namespace {

struct ConvexPair {
  Ring p, q;
  std::string describe;
};

// Seeded random convex pairs: sizes 3..22 and 3..11, coordinate ranges 50, 5000 and 2^30 - 1,
// every other one with an extra collinear vertex on an edge.
ConvexPair convex_pair(std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  const Coord ranges[] = {50, gen::kDefaultScale, gen::kLargeScale};
  const Coord range = ranges[seed % 3];
  const int np = 3 + static_cast<int>(seed % 20), nq = 3 + static_cast<int>(seed % 9);
  ConvexPair c;
  c.p = random_convex_ring(rng, np, range, seed % 2 == 0);
  c.q = random_convex_ring(rng, nq, range, seed % 4 == 1);
  c.describe = "convex pair seed " + std::to_string(seed) + " (hulls of " + std::to_string(np) + " and " +
               std::to_string(nq) + " random points in [-" + std::to_string(range) + ", " +
               std::to_string(range) + "]^2; " + std::to_string(c.p.size()) + " and " +
               std::to_string(c.q.size()) + " vertices)";
  return c;
}

TEST(PropertyConvex, PipelineIsHullOfVertexSumsAndConvexSum) {
  for (std::uint64_t seed = 1; seed <= 120; ++seed) {
    const ConvexPair c = convex_pair(seed);
    SCOPED_TRACE(c.describe);
    const PolygonSet p = gen::to_polygon_set({c.p}), q = gen::to_polygon_set({c.q});
    std::vector<RatPoint> sums;
    for (const Point& u : c.p)
      for (const Point& v : c.q) sums.push_back(RatPoint(u + v));
    const RatRing hull = convex_hull(sums);
    const RatRing direct = convex_sum(to_rat_ring(p.polygons()[0].outer().vertices()),
                                      to_rat_ring(q.polygons()[0].outer().vertices()));
    EXPECT_TRUE(direct == hull) << "convex_sum differs from the hull of the vertex sums";
    for (const Config& config : configs(false, false, seed % 5 == 0)) {
      SCOPED_TRACE(config.name);
      const auto result = run_sum(p, q, config.options, config.name);
      if (!result) continue;
      ASSERT_EQ(result->size(), 1u) << "convex + convex must be one polygon";
      EXPECT_TRUE(result->front().holes.empty());
      EXPECT_TRUE(result->front().outer == hull) << "pipeline differs from the hull of the vertex sums";
      EXPECT_TRUE(result->front().outer == direct) << "pipeline differs from convex_sum";
    }
  }
}

}  // namespace
}  // namespace msum::prop
