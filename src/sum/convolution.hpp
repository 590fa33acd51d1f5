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

/// Exact collision test at points z: does P meet z - Q (closed sets: touching counts), i.e. is z
/// in P + Q? Boundaries are tested where their boxes overlap (a sweep in x against P's edges,
/// sorted once), each pair by one point-in-parallelogram test on grid corners; then one vertex of
/// every polygon of each set is located in the other. O(n log n + m + k) per point for k pairs of
/// edges with overlapping boxes. Keeps its arrays from call to call (one per thread).
class CollisionTest {
 public:
  CollisionTest(const PolygonSet& p, const PolygonSet& q);
  bool meets(const RatPoint& z);

 private:
  struct Edge {
    Point a, b;
    double x0, x1, y0, y1;  // a box containing the segment (exact for P's edges)
  };
  bool boundaries_meet(const RatPoint& z);

  PolygonSet p_, q_;  // copies (O(m + n)): a test never outlives its operands
  std::vector<Edge> p_edges_, q_edges_, b_boxes_;  // b_boxes_: Q's edges with the boxes of z - Q
  std::vector<const Edge*> active_p_, active_b_;
};

}  // namespace msum::detail
