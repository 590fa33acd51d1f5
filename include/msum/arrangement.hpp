// SPDX-License-Identifier: Apache-2.0
// Exact planar arrangement of weighted segments with coverage counts per face (paper Section 2).
#pragma once

#include <cstdint>
#include <vector>

#include "msum/kernel.hpp"

namespace msum {

namespace detail {
struct SplitResult;
}  // namespace detail

/// A directed input segment; `weight` is how much the coverage grows when crossing it from its
/// right side to its left side (+1 for an edge of a counter-clockwise ring).
struct WeightedSegment {
  RatPoint source;
  RatPoint target;
  int weight = 1;
};

/// The arrangement of a set of weighted segments: every intersection is a vertex, overlapping
/// parts are merged into one edge whose weight is the sum, and each halfedge knows the coverage
/// of the face on its left (the unbounded face has coverage 0).
class Arrangement {
 public:
  explicit Arrangement(const std::vector<WeightedSegment>& segments);
  /// The arrangement of closed rings, each edge with weight +1 in its direction (so a
  /// counter-clockwise ring adds 1 inside and a clockwise ring subtracts 1).
  /// With `keep_cancelled`, edges where the weights of overlapping input edges cancel stay in the
  /// arrangement (both sides have the same coverage); the tight set lives on such edges.
  explicit Arrangement(const std::vector<const std::vector<RatPoint>*>& rings, bool keep_cancelled = false);

  struct Halfedge {
    std::uint32_t origin;  ///< vertex index
    std::uint32_t twin;
    std::uint32_t next;    ///< next halfedge around the face on the left
    std::int32_t weight;   ///< coverage on the left minus coverage on the right
    std::int32_t coverage; ///< coverage of the face on the left
  };

  const std::vector<RatPoint>& vertices() const { return vertices_; }
  const std::vector<Halfedge>& halfedges() const { return halfedges_; }
  std::uint32_t target(std::uint32_t h) const { return halfedges_[halfedges_[h].twin].origin; }
  std::size_t edge_count() const { return halfedges_.size() / 2; }
  /// Vertices with at least one edge (points where all edges cancelled are left out).
  std::size_t vertex_count() const { return connected_vertices_; }
  std::size_t bounded_face_count() const { return bounded_faces_; }
  std::size_t component_count() const { return components_; }
  /// Candidate pairs whose bounding boxes overlapped, and proper crossings constructed.
  std::size_t candidate_pairs() const { return candidate_pairs_; }
  std::size_t crossings() const { return crossings_; }

  /// Boundary rings of the region with coverage > 0, interior on the left: counter-clockwise
  /// outer rings and clockwise holes, split at vertices where the region pinches.
  std::vector<std::vector<std::uint32_t>> boundary_cycles() const;

 private:
  void build(detail::SplitResult&& split);
  std::vector<RatPoint> vertices_;
  std::vector<Halfedge> halfedges_;
  std::size_t bounded_faces_ = 0;
  std::size_t components_ = 0;
  std::size_t connected_vertices_ = 0;
  std::size_t candidate_pairs_ = 0;
  std::size_t crossings_ = 0;
  // Outgoing halfedges of vertex v, counter-clockwise: out_[first_[v] .. first_[v + 1]).
  std::vector<std::uint32_t> first_, out_, position_;
};

}  // namespace msum
