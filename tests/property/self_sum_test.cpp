// SPDX-License-Identifier: Apache-2.0
// Property: P + P by the self-sum fast path (one decomposition, each unordered pair of pieces
// summed once) prints the same sum and tight set as P + P', P' the same polygons with every ring
// starting one vertex later (which the fast path does not recognise), on every family.
#include <gtest/gtest.h>

#include <algorithm>

#include "property/property_support.hpp"

namespace msum::prop {
namespace {

PolygonSet rotated_rings(const PolygonSet& set) {
  std::vector<PolygonWithHoles> out;
  for (const PolygonWithHoles& p : set.polygons()) {
    std::vector<Ring> rings{p.outer().vertices()};
    for (const Polygon& h : p.holes()) rings.push_back(h.vertices());
    for (Ring& r : rings) std::rotate(r.begin(), r.begin() + 1, r.end());
    Result<PolygonWithHoles> q = PolygonWithHoles::from_rings(std::move(rings));
    EXPECT_TRUE(q.ok());
    out.push_back(std::move(q).take());
  }
  return PolygonSet(std::move(out));
}

TEST(PropertySelfSum, FastPathGivesTheSameSumAndTightSet) {
  int checked = 0;
  for (gen::Family family : gen::all_families()) {
    const Operand o = operand(family, 20, 11);
    SCOPED_TRACE(gen::to_string(family));
    const PolygonSet other = rotated_rings(o.set);
    for (DecompositionMethod m : {DecompositionMethod::AngleBisector, DecompositionMethod::Slab}) {
      SumOptions options;
      options.method = SumMethod::Decomposition;
      options.decomposition_p.method = options.decomposition_q.method = m;
      options.tight_set = true;
      Result<SumResult> fast = minkowski_sum(o.set, o.set, options);
      Result<SumResult> slow = minkowski_sum(o.set, other, options);
      ASSERT_TRUE(fast.ok() && slow.ok());
      expect_same(fast.value().polygons, slow.value().polygons, "self-sum fast path", "two sets");
      EXPECT_EQ(fast.value().tight, slow.value().tight);
      const std::size_t n = fast.value().stats.pieces_p;
      EXPECT_EQ(fast.value().stats.convex_sums, n * (n + 1) / 2);
      EXPECT_EQ(slow.value().stats.convex_sums, slow.value().stats.pieces_p * slow.value().stats.pieces_q);
      ++checked;
    }
  }
  EXPECT_EQ(checked, static_cast<int>(gen::all_families().size()) * 2);
}

}  // namespace
}  // namespace msum::prop
