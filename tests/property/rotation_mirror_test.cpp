// SPDX-License-Identifier: Apache-2.0
// Property: a 90-degree rotation or a mirror of both operands moves the sum the same way, exactly.
#include <gtest/gtest.h>

#include "property/property_support.hpp"

namespace msum::prop {
namespace {

void check_motion(const std::vector<CasePair>& pairs, Motion m, const char* name) {
  std::size_t index = 0;
  for (const CasePair& pair : pairs) {
    SCOPED_TRACE(pair.describe());
    SCOPED_TRACE(name);
    // Every other pair by vertical slabs: their direction does not move with the inputs, so the
    // moved inputs are cut differently and only the sums agree.
    SumOptions options;
    const bool slabs = index++ % 2 == 1;
    if (slabs) options.decomposition_p = options.decomposition_q = {DecompositionMethod::Slab, {0, 1}};
    SCOPED_TRACE(slabs ? "slab(0,1) decompositions" : "default decompositions");
    const auto base = run_sum(pair.p.set, pair.q.set, options, "P + Q");
    if (!base) continue;
    // from_rings normalises the orientation that a mirror reverses.
    const Operand mp = operand_from_rings(pair.p, move_rings(pair.p.c.rings, m));
    const Operand mq = operand_from_rings(pair.q, move_rings(pair.q.c.rings, m));
    const auto moved = run_sum(mp.set, mq.set, options, std::string(name) + "(P) + " + name + "(Q)");
    if (moved) expect_same(*moved, move_result(*base, m), std::string(name) + "(P) + " + name + "(Q)",
                           std::string(name) + "(P + Q)");
  }
}

TEST(PropertyRotationMirror, RotateSmallPairs) { check_motion(family_pairs(12, 8, {1, 2}), Motion::Rotate90, "rot"); }

TEST(PropertyRotationMirror, MirrorSmallPairs) { check_motion(family_pairs(12, 8, {3, 4}), Motion::Mirror, "mirror"); }

TEST(PropertyRotationMirror, MediumPairs) {
  check_motion(family_pairs(40, 12, {5, 6}), Motion::Rotate90, "rot");
  check_motion(family_pairs(40, 12, {7, 8}), Motion::Mirror, "mirror");
}

TEST(PropertyRotationMirror, LargeCoordinates) {
  check_motion(family_pairs(12, 8, {9, 10}, gen::kLargeScale), Motion::Rotate90, "rot");
  check_motion(family_pairs(12, 8, {11, 12}, gen::kLargeScale), Motion::Mirror, "mirror");
}

}  // namespace
}  // namespace msum::prop
