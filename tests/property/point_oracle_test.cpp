// SPDX-License-Identifier: Apache-2.0
// Property: z lies in the computed sum exactly when P and z - Q share a point (exact oracle).
#include <gtest/gtest.h>

#include "property/property_support.hpp"

namespace msum::prop {
namespace {

// Each pair is summed with one configuration (cycling through the table, so every method is
// probed somewhere) and checked at `points` probe points.
void check_point_oracle(const std::vector<CasePair>& pairs, int points) {
  std::uint64_t index = 0;
  for (const CasePair& pair : pairs) {
    SCOPED_TRACE(pair.describe());
    const std::vector<Config> table = configs(pair.p.holes, pair.q.holes, true);
    const Config& config = table[index++ % table.size()];
    SCOPED_TRACE(config.name);
    const auto result = run_sum(pair.p.set, pair.q.set, config.options, config.name);
    if (!result) continue;
    const oracle::QRegion p = oracle::region_of(pair.p.set), q = oracle::region_of(pair.q.set);
    const oracle::QRegion sum = oracle::region_of(*result);
    int wrong = 0;
    for (const oracle::QPoint& z : probe_points(*result, points, pair.p.c.seed * 1000 + index)) {
      const bool truth = oracle::in_minkowski_sum(p, q, z);
      const oracle::Where where = oracle::locate(sum, z);
      const bool claimed = where != oracle::Where::Outside;
      if (claimed != truth && ++wrong <= 3) {
        ADD_FAILURE() << "at " << oracle::to_string(z) << " the oracle says " << (truth ? "in" : "out")
                      << " but the result says " << oracle::to_string(where);
      }
    }
    EXPECT_EQ(wrong, 0) << "probes disagreeing with the point oracle";
  }
}

TEST(PropertyPointOracle, SmallPairs) { check_point_oracle(family_pairs(10, 6, {1, 2, 3}), 60); }

TEST(PropertyPointOracle, MediumPairs) { check_point_oracle(family_pairs(30, 10, {4, 5, 10}), 40); }

TEST(PropertyPointOracle, LargePairs) { check_point_oracle(family_pairs(80, 10, {6, 11}), 24); }

TEST(PropertyPointOracle, MultiPolygonSets) { check_point_oracle(multi_polygon_pairs(12, 8, {7}), 40); }

TEST(PropertyPointOracle, LargeCoordinates) {
  check_point_oracle(family_pairs(12, 8, {8, 9}, gen::kLargeScale), 40);
}

}  // namespace
}  // namespace msum::prop
