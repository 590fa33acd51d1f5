// SPDX-License-Identifier: Apache-2.0
// Private: the convolution segments of two polygon sets, and the exact collision test at a point.
#pragma once

#include <cstddef>
#include <vector>

#include "msum/arrangement.hpp"
#include "msum/polygon.hpp"

namespace msum::detail {

/// Which segments of the convolution to generate (docs/design/convolution.md).
enum class ConvolutionKind {
  Full,     ///< every segment, weight +1 at convex and -1 at reflex vertices: P + Q = {winding > 0}
  Reduced,  ///< convex vertices only (Behar & Lien 2011): a superset of the boundary of P + Q
};

/// The convolution segments of P and Q: for every vertex v of a ring of P and every edge e of a
/// ring of Q whose direction the ring of P sweeps at v, the segment v + e (in e's direction), and
/// symmetrically every edge of P at the vertices of Q. Rings are read with their interior on the
/// left (outer rings counter-clockwise, holes clockwise); straight vertices are skipped. Parallel
/// edges are ordered as if Q's directions were turned by an infinitesimal counter-clockwise angle,
/// so that each pair of rings gives closed cycles and no segment is counted twice. Edges are
/// found by binary search in the edges of the other set sorted by angle: O((m + n) log(m + n) + k)
/// for k segments.
std::vector<WeightedSegment> convolution_segments(const PolygonSet& p, const PolygonSet& q, ConvolutionKind kind);

/// Exact collision test: does P meet z - Q (closed sets: touching counts)? Boundaries are tested
/// pairwise where their boxes overlap (a sweep in x), then one vertex of every polygon of each set
/// is located in the other. O((m + n) log(m + n) + k) for k pairs of edges with overlapping boxes.
bool meets_reflected(const PolygonSet& p, const PolygonSet& q, const RatPoint& z);

}  // namespace msum::detail
