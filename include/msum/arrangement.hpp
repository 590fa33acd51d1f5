// SPDX-License-Identifier: Apache-2.0
// The exact planar map: labelled weighted segments cut into a DCEL with faces (paper Section 2).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "msum/polygon.hpp"

namespace msum {

namespace detail {
struct SplitResult;
}  // namespace detail

/// A directed input segment of operand `label`. `weight` is its multiplicity in the direction
/// source -> target (a negative weight runs the other way): the winding number of `label` grows
/// by `weight` when crossing it from its right side to its left (+1 for an edge of a
/// counter-clockwise ring).
struct WeightedSegment {
  RatPoint source;
  RatPoint target;
  int weight = 1;
  std::uint32_t label = 0;
};

/// A vertex of a closed ring whose outgoing edge (to the next vertex of its ring) lies on the line
/// through line_points[line0] and line_points[line1]: a piece of a longer input edge whose ends
/// may be constructed points. Side tests and crossings use the line's points, which keeps
/// input-sized numbers on the fixed-width path.
struct SupportedVertex {
  RatPoint point;
  std::uint32_t line0 = 0, line1 = 0;
};

/// Closed rings of SupportedVertex: ring r is vertices[starts[r] .. starts[r + 1]) (starts ends
/// with vertices.size()), each edge with weight +1 and label 0. Rings of one group are known to
/// meet only at common vertices (the boundary of one partial union): their edge pairs are never
/// tested for intersection. groups[r] is ring r's group; kNoGroup tests it against everything.
struct SupportedRings {
  std::vector<SupportedVertex> vertices;
  std::vector<std::uint32_t> starts{0};
  std::vector<std::uint32_t> groups;
  static constexpr std::uint32_t kNoGroup = UINT32_MAX;
};

/// The boundary of the union of the regions bounded by `a` and by `b` (each: rings with the
/// region on their left that meet only at common vertices, every ring's edge k running from
/// vertex k to k + 1 in the direction line_points[line0] -> line_points[line1]), as rings of the
/// same kind in one group. Only the edges near the other region are cut and classified
/// (src/arrangement/region_union.cpp); no faces are built. nullopt when a point's double
/// approximation is unreliable (then use a PlanarMap of both). `cut` receives the number of
/// vertices and edges of the edges cut (the window near both regions).
/// A workspace keeps its arrays' storage from call to call (most merges of a union are small,
/// and allocation was a tenth of their cost); one per thread, freed with it.
struct CutSize {
  std::size_t vertices = 0, edges = 0;
};
class RegionUnionWorkspace {
 public:
  RegionUnionWorkspace();
  ~RegionUnionWorkspace();
  RegionUnionWorkspace(const RegionUnionWorkspace&) = delete;
  RegionUnionWorkspace& operator=(const RegionUnionWorkspace&) = delete;
  struct Impl;
  Impl& impl() { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
};
std::optional<SupportedRings> unite_regions(const SupportedRings& a, const SupportedRings& b,
                                            const std::vector<const RatPoint*>& line_points, CutSize* cut = nullptr,
                                            RegionUnionWorkspace* workspace = nullptr);

/// Where a point lies in a planar map.
struct MapLocation {
  enum class Kind { Vertex, Edge, Face } kind = Kind::Face;
  std::uint32_t index = 0;  ///< vertex, edge (halfedges 2e, 2e+1) or face (0 = unbounded)
};

/// How the planar map finds the pairs of segments to test for intersection.
enum class PairSearch {
  Auto,     ///< the cheaper of the two by a cost estimate (split_segments.cpp, use_sweep)
  BoxScan,  ///< sort by left end, test every pair whose bounding boxes overlap
  Sweep,    ///< Bentley-Ottmann: O((n + k) log n) for k pairs that meet
};

struct PlanarMapOptions {
  std::uint32_t labels = 1;  ///< labels are 0 .. labels - 1
  /// Drop edges where every label's multiplicities cancel (forward = backward): they separate
  /// faces with equal windings. Unions use it; the tight set needs them kept.
  bool drop_cancelled = false;
  PairSearch pair_search = PairSearch::Auto;
};

/// The arrangement of labelled weighted segments as a doubly connected edge list.
///
/// Vertices are every segment end and every intersection, in lexicographic order. Edge e is the
/// halfedge pair 2e (from the smaller vertex to the larger) and 2e + 1. For every label, each
/// edge keeps how many input segments of that label run along it in each direction, so nothing is
/// lost where segments overlap or cancel; and the index of one input segment containing it (its
/// support: crossings are computed from supports, which keeps input-sized numbers on the
/// fixed-width path). Face 0 is the unbounded face; every other face has one outer boundary
/// cycle, and every face lists the outer cycles of the components directly inside it (holes).
/// Each face knows the winding number of every label.
class PlanarMap {
 public:
  using Options = PlanarMapOptions;

  PlanarMap() = default;
  explicit PlanarMap(const std::vector<WeightedSegment>& segments, Options options = {});
  /// Closed rings of label 0, each edge with weight +1 in its direction (a counter-clockwise ring
  /// adds 1 inside, a clockwise ring subtracts 1). `keep_cancelled` as !Options::drop_cancelled.
  explicit PlanarMap(const std::vector<const std::vector<RatPoint>*>& rings, bool keep_cancelled = false);
  /// Rings on supporting lines given by points of `line_points` (SupportedRings). Each ring's
  /// consecutive edges share one pool point, so they are recognised by index, without exact
  /// comparisons of constructed points. support(e) indexes rings.vertices (the edge's first vertex).
  PlanarMap(const SupportedRings& rings, const std::vector<RatPoint>& line_points, Options options);
  /// The same with the line points given by address (callers need not copy them), and the rings
  /// of several parts at once: part g's rings are all in group g (their own groups are ignored),
  /// and support(e) indexes the parts' vertices one after another.
  PlanarMap(const std::vector<const SupportedRings*>& parts, const std::vector<const RatPoint*>& line_points,
            Options options);
  /// Segments given by index into a point pool, with supports: the internal constructor that the
  /// other three and overlay() use.
  explicit PlanarMap(detail::SplitResult&& split, Options options);

  static constexpr std::uint32_t kNone = UINT32_MAX;

  /// Halfedge h's twin is h ^ 1 (edge e is the pair 2e, 2e + 1), so it is not stored.
  struct Halfedge {
    std::uint32_t origin;  ///< vertex index
    std::uint32_t next;    ///< next halfedge around the face on the left
    std::uint32_t face;    ///< the face on the left
    std::int32_t weight;   ///< label 0: winding on the left minus winding on the right
    std::int32_t coverage; ///< label 0: winding number of the face on the left
  };
  struct Face {
    std::uint32_t outer = kNone;        ///< a halfedge of the outer boundary cycle (kNone: unbounded face)
    std::uint32_t first_hole = 0;       ///< holes: hole_halfedges()[first_hole .. first_hole + hole_count)
    std::uint32_t hole_count = 0;
  };

  std::uint32_t label_count() const { return labels_; }
  const std::vector<RatPoint>& vertices() const { return vertices_; }
  const std::vector<Halfedge>& halfedges() const { return halfedges_; }
  const std::vector<Face>& faces() const { return faces_; }
  /// One halfedge of each hole (outer cycle of a component inside the face), by face.
  const std::vector<std::uint32_t>& hole_halfedges() const { return hole_halfedges_; }
  static std::uint32_t twin(std::uint32_t h) { return h ^ 1u; }
  std::uint32_t target(std::uint32_t h) const { return halfedges_[twin(h)].origin; }
  std::size_t edge_count() const { return halfedges_.size() / 2; }
  /// Vertices with at least one edge (points where all edges cancelled are left out).
  std::size_t vertex_count() const { return connected_vertices_; }
  std::size_t bounded_face_count() const { return faces_.empty() ? 0 : faces_.size() - 1; }
  std::size_t component_count() const { return components_; }
  /// Candidate pairs whose bounding boxes overlapped, and proper crossings constructed.
  std::size_t candidate_pairs() const { return candidate_pairs_; }
  std::size_t crossings() const { return crossings_; }

  /// True when every label's weighted segments form closed cycles (rings, boundaries of sets),
  /// so that winding numbers exist; otherwise every winding() is 0.
  bool windings_defined() const { return windings_defined_; }
  /// Winding number of `label` in face f (0 in the unbounded face).
  std::int32_t winding(std::uint32_t face, std::uint32_t label) const { return windings_[face * labels_ + label]; }
  /// Input segments of `label` running along edge e from its smaller vertex to its larger one
  /// (forward) and back (backward), counted with their weights.
  std::uint32_t forward(std::uint32_t edge, std::uint32_t label) const { return counts_[(edge * labels_ + label) * 2]; }
  std::uint32_t backward(std::uint32_t edge, std::uint32_t label) const {
    return counts_[(edge * labels_ + label) * 2 + 1];
  }
  /// Index of an input segment (in construction order) that contains edge e.
  std::uint32_t support(std::uint32_t edge) const { return supports_[edge]; }

  /// Outgoing halfedges of vertex v, sorted by angle in [0, 2 pi) from the direction (1, 0).
  std::vector<std::uint32_t> outgoing(std::uint32_t v) const;

  /// The origins of the cycle of `next` through halfedge `start`, in order (a face's outer
  /// boundary or one of its holes), as they are in the map (straight vertices kept).
  RatRing cycle_points(std::uint32_t start) const;

  /// Exact point location: the vertex equal to p, else the edge whose interior contains p, else
  /// the face whose interior contains p. One query costs O(E): locate many points in one call.
  MapLocation locate(const RatPoint& p) const;
  /// The same for many points at once: binary search among the vertices, then one upward sweep
  /// over the points and the edges spanning their heights (the ray shooting of face
  /// construction), O((V + E + Q) log(E + Q)) plus the edges spanning each query's height.
  std::vector<MapLocation> locate(const std::vector<RatPoint>& points) const;

  /// A point strictly inside bounded face f (certified: exact predicates only). O(size of f's cycles) per call.
  RatPoint interior_point(std::uint32_t face) const;

  /// Boundary rings of the region where label 0's winding is positive, interior on the left:
  /// counter-clockwise outer rings and clockwise holes, split at vertices where the region pinches.
  std::vector<std::vector<std::uint32_t>> boundary_cycles() const;
  /// The same for any face filter: `in[f]` says whether face f belongs to the region.
  std::vector<std::vector<std::uint32_t>> boundary_cycles(const std::vector<char>& in) const;
  /// The same as halfedge cycles (each halfedge has the region on its left).
  std::vector<std::vector<std::uint32_t>> boundary_halfedge_cycles(const std::vector<char>& in) const;

  /// The region of faces with `in[f]` as canonical polygons with holes: each boundary ring's
  /// orientation is one predicate at its smallest vertex, and each hole goes to the polygon of the
  /// region on its inner side (faces joined across edges), so no point location is needed.
  std::vector<RatPolygonWithHoles> region_polygons(const std::vector<char>& in) const;

  /// Edges and vertices chosen by the flags, as maximal segments (collinear chosen edges joined)
  /// and the chosen vertices on no chosen edge; sorted (PointsAndSegments).
  PointsAndSegments points_and_segments(const std::vector<char>& edge_in, const std::vector<char>& vertex_in) const;

  /// The map of both maps' edges together, with b's labels renumbered after a's
  /// (label_count() = a.label_count() + b.label_count()); supports index a's edges, then b's.
  static PlanarMap overlay(const PlanarMap& a, const PlanarMap& b, bool drop_cancelled = false);

 private:
  void build(detail::SplitResult&& split);

  std::uint32_t labels_ = 1;
  std::vector<RatPoint> vertices_;
  std::vector<Halfedge> halfedges_;
  std::vector<Face> faces_;
  std::vector<std::uint32_t> hole_halfedges_;
  std::vector<std::int32_t> windings_;
  std::vector<std::uint32_t> counts_;
  std::vector<std::uint32_t> supports_;
  bool windings_defined_ = true;
  std::size_t components_ = 0;
  std::size_t connected_vertices_ = 0;
  std::size_t candidate_pairs_ = 0;
  std::size_t crossings_ = 0;
  // The outgoing halfedge of smallest angle at each vertex (kNone: no edge). The others follow
  // clockwise: next(twin(g)) leaves g's origin just clockwise of g.
  std::vector<std::uint32_t> vertex_out_;
};

/// The map that the unions and the tight set build (label 0 only).
using Arrangement = PlanarMap;

}  // namespace msum
