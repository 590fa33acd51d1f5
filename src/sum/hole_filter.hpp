// SPDX-License-Identifier: Apache-2.0
// Private: drop the holes of one operand that the other operand covers anyway (hole_filter.cpp).
#pragma once

#include <optional>

#include "msum/polygon.hpp"

namespace msum::detail {

/// `p` without the holes whose bounding box is no wider or no taller than the bounding box of
/// each component of `q`; then p' ⊕ q = p ⊕ q exactly. Counts the holes dropped in `filled`.
/// Returns nothing when no hole is dropped (then p itself is the answer; no copy is made).
std::optional<PolygonSet> fill_covered_holes(const PolygonSet& p, const PolygonSet& q, std::size_t* filled = nullptr);

}  // namespace msum::detail
