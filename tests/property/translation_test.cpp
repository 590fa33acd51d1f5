// SPDX-License-Identifier: Apache-2.0
// Property: translating an operand by an integer vector translates the sum, exactly.
#include <gtest/gtest.h>

#include "property/property_support.hpp"

namespace msum::prop {
namespace {

void check_translation(const std::vector<CasePair>& pairs, Point t, Point u) {
  for (const CasePair& pair : pairs) {
    SCOPED_TRACE(pair.describe());
    SumOptions options;
    const auto base = run_sum(pair.p.set, pair.q.set, options, "P + Q");
    if (!base) continue;
    const Operand pt = operand_from_rings(pair.p, move_rings(pair.p.c.rings, Motion::Translate, t));
    const Operand qu = operand_from_rings(pair.q, move_rings(pair.q.c.rings, Motion::Translate, u));
    const auto moved_p = run_sum(pt.set, pair.q.set, options, "(P + t) + Q");
    if (moved_p) expect_same(*moved_p, move_result(*base, Motion::Translate, t), "(P + t) + Q", "(P + Q) + t");
    const auto moved_both = run_sum(pt.set, qu.set, options, "(P + t) + (Q + u)");
    if (moved_both) {
      expect_same(*moved_both, move_result(*base, Motion::Translate, t + u), "(P + t) + (Q + u)",
                  "(P + Q) + (t + u)");
    }
  }
}

TEST(PropertyTranslation, SmallPairs) { check_translation(family_pairs(12, 8, {1, 2, 3}), {1237, -4021}, {-3, 7}); }

TEST(PropertyTranslation, MediumPairs) { check_translation(family_pairs(40, 12, {4, 5}), {-9973, 1}, {511, 512}); }

TEST(PropertyTranslation, LargeCoordinates) {
  // Generated coordinates stay within 2^30, so shifts of this size keep inputs below 2^31.
  check_translation(family_pairs(12, 8, {6, 7}, gen::kLargeScale), {-(Coord{1} << 29) + 17, 123457},
                    {-5, -(Coord{1} << 28)});
}

}  // namespace
}  // namespace msum::prop
