// SPDX-License-Identifier: Apache-2.0
// Property: every decomposition pairing and union method prints the same canonical sum.
#include <gtest/gtest.h>

#include "property/property_support.hpp"

namespace msum::prop {
namespace {

// Sums every pair with every configuration and expects results equal to the first one.
void check_methods_agree(const std::vector<CasePair>& pairs, bool full) {
  for (const CasePair& pair : pairs) {
    SCOPED_TRACE(pair.describe());
    const std::vector<Config> table = configs(pair.p.holes, pair.q.holes, full);
    const auto reference = run_sum(pair.p.set, pair.q.set, table.front().options, table.front().name);
    if (!reference) continue;
    EXPECT_FALSE(reference->empty());
    for (std::size_t k = 1; k < table.size(); ++k) {
      SCOPED_TRACE(table[k].name);
      const auto result = run_sum(pair.p.set, pair.q.set, table[k].options, table[k].name);
      if (result) expect_same(*result, *reference, table[k].name, table.front().name);
    }
  }
}

TEST(PropertyMethodsAgree, TinyPairsEveryCombination) { check_methods_agree(family_pairs(4, 4, {1, 2, 3}), true); }

TEST(PropertyMethodsAgree, SmallPairsEveryCombination) {
  check_methods_agree(family_pairs(16, 8, {4, 5, 6, 20}), true);
}

TEST(PropertyMethodsAgree, MediumPairs) { check_methods_agree(family_pairs(36, 12, {7, 8, 9}), false); }

TEST(PropertyMethodsAgree, LargePairs) { check_methods_agree(family_pairs(80, 10, {10, 11, 18}), false); }

TEST(PropertyMethodsAgree, HundredVertexPairs) { check_methods_agree(family_pairs(100, 16, {12, 19}), false); }

TEST(PropertyMethodsAgree, MultiPolygonSets) { check_methods_agree(multi_polygon_pairs(14, 8, {13, 14}), true); }

TEST(PropertyMethodsAgree, LargeCoordinatesEveryCombination) {
  check_methods_agree(family_pairs(14, 8, {15, 16}, gen::kLargeScale), true);
}

TEST(PropertyMethodsAgree, LargeCoordinatesMedium) {
  check_methods_agree(family_pairs(40, 12, {17}, gen::kLargeScale), false);
}

}  // namespace
}  // namespace msum::prop
