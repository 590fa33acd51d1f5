// SPDX-License-Identifier: Apache-2.0
// Private: every pair of segments that share a point, by an exact Bentley–Ottmann sweep.
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "msum/kernel.hpp"

namespace msum::detail {

/// A segment between two points of a point array, by index (a != b as indices; the two points
/// may be equal by value, and then the segment is the single point).
struct SweepSegment {
  std::uint32_t a, b;
};

/// Every pair (i, j), i < j, of segments that share at least one point (crossing, touching,
/// T-junction, shared endpoint, collinear overlap), each pair exactly once, sorted. Points are
/// compared by value, never by index.
///
/// Exact: decided by the kernel's predicates only; crossing points are built exactly.
/// Time O((n + k) log n) and space O(n + k) for n segments and k reported pairs (k counts every
/// pair, so n segments through one point cost n^2 / 2).
std::vector<std::pair<std::uint32_t, std::uint32_t>> intersecting_pairs(const std::vector<RatPoint>& points,
                                                                        const std::vector<SweepSegment>& segments);

}  // namespace msum::detail
