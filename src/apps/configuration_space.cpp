// SPDX-License-Identifier: Apache-2.0
// Configuration-space obstacles of a translating robot: O + (-R) with its tight set (paper Section 1).
//
// The robot at z overlaps an obstacle's interior exactly when z is in int(O) + (-R) (R is the
// closure of its interior, so R + z meets the open set int(O) only through int(R + z)); that set
// is the sum's interior minus its tight set (DESIGN.md, "the tight set"). Overlapping or touching
// obstacles are united first: for an open set U, int(R + z) misses U exactly when it misses the
// closure of U, so the union forbids the same placements, and its sum has fewer pieces.
#include <chrono>

#include "msum/apps.hpp"
#include "msum/boolean.hpp"

namespace msum {

Result<ConfigurationSpace> configuration_space(const RatPolygonSet& obstacles, const RatPolygonSet& robot,
                                               const SumOptions& options) {
  ConfigurationSpace out;
  const auto t0 = std::chrono::steady_clock::now();
  BooleanOptions boolean_options;
  boolean_options.budget = options.budget;
  {
    const Stage uniting("uniting the obstacles");
    out.obstacles = boolean_operation(obstacles, {}, BooleanOp::Union, boolean_options).polygons;
  }
  out.ms_union = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  if (out.obstacles.empty()) return out;  // no obstacle: everything is free

  SumOptions sum_options = options;
  sum_options.tight_set = true;
  auto sum = minkowski_sum(out.obstacles, negated(robot), sum_options);
  if (!sum) return sum.error();
  out.forbidden = std::move(sum.value().polygons);
  out.tight = std::move(sum.value().tight);
  out.stats = sum.value().stats;
  return out;
}

}  // namespace msum
