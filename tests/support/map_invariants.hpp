// SPDX-License-Identifier: Apache-2.0
// Test support: the planar map's invariants, checked exactly (Euler, cycles, faces, labels).
#pragma once

#include <string>

#include "msum/arrangement.hpp"

namespace msum::test {

/// Empty when every invariant holds, else a description of the first violation: halfedge
/// pointers consistent, Euler's formula V - E + F = 1 + C, outer cycles counter-clockwise and
/// holes not, every face's interior point located in it and strictly inside its outer cycle and
/// outside its holes, windings zero in the unbounded face and changing across every edge by the
/// edge's multiplicities for every label. O(F (V + E)): for test-sized maps.
std::string map_invariant_violation(const PlanarMap& map);

}  // namespace msum::test
