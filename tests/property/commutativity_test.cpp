// SPDX-License-Identifier: Apache-2.0
// Property: P + Q == Q + P, exactly, with the default pipeline and a mixed decomposition.
#include <gtest/gtest.h>

#include "property/property_support.hpp"

namespace msum::prop {
namespace {

void check_commutes(const std::vector<CasePair>& pairs) {
  for (const CasePair& pair : pairs) {
    SCOPED_TRACE(pair.describe());
    SumOptions plain;
    const auto pq = run_sum(pair.p.set, pair.q.set, plain, "P + Q");
    const auto qp = run_sum(pair.q.set, pair.p.set, plain, "Q + P");
    if (pq && qp) expect_same(*pq, *qp, "P + Q", "Q + P");
    // Mixed: P by slab (1,2), Q by angle bisector; swapped operands keep each its decomposition,
    // and with the arrangement union the order of the pieces changes too.
    SumOptions mixed;
    mixed.method = SumMethod::Decomposition;
    mixed.decomposition_p = {DecompositionMethod::Slab, {1, 2}};
    mixed.union_method = UnionMethod::Arrangement;
    SumOptions swapped = mixed;
    std::swap(swapped.decomposition_p, swapped.decomposition_q);
    const auto pq2 = run_sum(pair.p.set, pair.q.set, mixed, "P(slab(1,2)) + Q(angle-bisector)");
    const auto qp2 = run_sum(pair.q.set, pair.p.set, swapped, "Q(angle-bisector) + P(slab(1,2))");
    if (pq2 && qp2) expect_same(*pq2, *qp2, "P(slab(1,2)) + Q", "Q + P(slab(1,2))");
  }
}

TEST(PropertyCommutative, SmallPairs) { check_commutes(family_pairs(12, 8, {1, 2, 3})); }

TEST(PropertyCommutative, MediumPairs) { check_commutes(family_pairs(32, 14, {4, 5})); }

TEST(PropertyCommutative, MultiPolygonSets) { check_commutes(multi_polygon_pairs(12, 8, {6})); }

TEST(PropertyCommutative, LargeCoordinates) { check_commutes(family_pairs(14, 10, {7, 8}, gen::kLargeScale)); }

}  // namespace
}  // namespace msum::prop
