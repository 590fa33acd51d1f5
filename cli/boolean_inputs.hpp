// SPDX-License-Identifier: Apache-2.0
// The two operands of `msum boolean` and `msum bench --op` as exact polygon sets on the common grid.
#pragma once

#include "inputs.hpp"
#include "msum/boolean.hpp"

namespace msum::cli {

struct BooleanOperands {
  RatPolygonSet a, b;
};

/// The first two loaded inputs as exact sets (grid coordinates; unscale results for output).
inline BooleanOperands boolean_operands(const Inputs& in) {
  BooleanOperands out;
  for (const PolygonWithHoles& p : in.sets[0].polygons()) out.a.push_back(to_rat(p));
  for (const PolygonWithHoles& p : in.sets[1].polygons()) out.b.push_back(to_rat(p));
  return out;
}

}  // namespace msum::cli
