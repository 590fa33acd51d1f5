// SPDX-License-Identifier: Apache-2.0
// Private: ray shooting in a planar map, shared by face construction and point location.
#pragma once

#include <cstdint>
#include <vector>

#include "msum/arrangement.hpp"

namespace msum::detail {

/// Order by y, then x (exact): the order of the upward sweep.
bool yx_less(const RatPoint& a, const RatPoint& b);

/// For each origin p, the first edge hit by the ray from p going west at height p.y + epsilon
/// (symbolically perturbed upward: an edge counts when its lower end is at or below p.y and its
/// upper end above), as its downward halfedge, whose left face is the face just west of p; or
/// PlanarMap::kNone when the ray hits nothing. Uses the vertices and the halfedges' origins only. A
/// sweep upward over the origins keeps the edges spanning the current height; each query scans
/// them: O((E + Q) log + sum of spans). With `on_edge`, it also receives per origin the edge
/// whose interior holds it, if a non-horizontal one does (kNone otherwise); without it, no origin
/// may lie inside an edge.
std::vector<std::uint32_t> shoot_west(const PlanarMap& map, const std::vector<RatPoint>& origins,
                                      std::vector<std::uint32_t>* on_edge = nullptr);

}  // namespace msum::detail
