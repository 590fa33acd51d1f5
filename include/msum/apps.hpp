// SPDX-License-Identifier: Apache-2.0
// Applications of exact sums: configuration-space obstacles and translational motion planning
// in the closed free space (the paper's Section 1 and Fig. 4).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "msum/arrangement.hpp"
#include "msum/kernel_metrics.hpp"
#include "msum/sum.hpp"

namespace msum {

/// A polygonal robot translating among polygonal obstacles: the robot's vertices are relative to
/// its reference point, and a placement z puts the robot at robot + z.
struct Scene {
  RatPolygonSet robot;      ///< one valid polygon (from_rat_rings), relative to the reference point
  RatPolygonSet obstacles;  ///< valid polygons; they may overlap or touch
  RatPoint start, goal;     ///< placements of the reference point
};

/// The configuration space of a translating robot R among obstacles O. A placement z is forbidden
/// when the robot overlaps an obstacle's interior, int(R + z) meets int(O), i.e. z lies in
/// C = int(O) + (-R); touching is allowed. C is the interior of `forbidden` = O + (-R) minus its
/// tight set, so the closed free space is the complement of int(forbidden), plus `tight`
/// (zero-width passages and exact-fit placements inside the forbidden polygons).
struct ConfigurationSpace {
  RatPolygonSet obstacles;  ///< the union of the obstacles (canonical)
  RatPolygonSet forbidden;  ///< O + (-R), canonical
  TightSet tight;           ///< free placements inside `forbidden`
  SumStats stats;           ///< of the sum
  double ms_union = 0;      ///< uniting the obstacles
};

/// O + (-R) with its tight set, O the union of `obstacles`. options.tight_set is implied.
/// Errors: those of minkowski_sum (a budget's limit throws LimitExceeded).
Result<ConfigurationSpace> configuration_space(const RatPolygonSet& obstacles, const RatPolygonSet& robot,
                                               const SumOptions& options = {});

/// The closed free space of a configuration space as a planar map: the forbidden polygons'
/// boundaries and the tight segments, each face free where no forbidden polygon covers it, every
/// edge free (a boundary or a tight segment), plus the isolated tight points. Immutable; queries
/// are exact.
class FreeSpace {
 public:
  explicit FreeSpace(const ConfigurationSpace& space);

  /// z is a free placement: the robot at z overlaps no obstacle's interior. O(E).
  bool contains(const RatPoint& z) const;
  /// Every point of the closed segment [a, b] is free (a and b included): both ends located
  /// (O(E) each), then passage_free.
  bool segment_free(const RatPoint& a, const RatPoint& b) const;
  /// The same for ends already known to be free (the planner's nodes): the edges near [a, b]
  /// (a uniform grid), each piece between them read off the map where it leaves an edge or a
  /// vertex; only a piece with neither end on an edge is located (O(E)).
  bool passage_free(const RatPoint& a, const RatPoint& b) const;
  /// The connected component of the free space that holds z, or nullopt when z is not free.
  /// Components are numbered from 0; an isolated tight point is a component of its own.
  std::optional<std::uint32_t> component(const RatPoint& z) const;
  /// The map's vertices in component c: the corners a shortest path may turn at.
  std::vector<RatPoint> component_vertices(std::uint32_t c) const;
  /// For each of component_vertices(c), in order: its two neighbours where exactly two edges meet
  /// there, both of forbidden boundaries (a plain corner), nullopt elsewhere (junctions, tight
  /// parts). A shortest path bends at a plain corner v coming from u only when the line uv has
  /// both neighbours on one closed side (it is tangent there).
  std::vector<std::optional<std::pair<RatPoint, RatPoint>>> component_corners(std::uint32_t c) const;
  /// Component c as polygons (its free faces; empty for the unbounded face) and the parts of it
  /// that bound no area: tight segments and points, and free boundary edges bordering no free face
  /// of c. For pictures of an unreachable goal.
  RatPolygonSet component_region(std::uint32_t c) const;
  PointsAndSegments component_degenerate(std::uint32_t c) const;
  /// True when c contains the unbounded face (it is not enclosed).
  bool component_unbounded(std::uint32_t c) const;
  /// Every component but the unbounded face's, as polygons and the parts that bound no area (as
  /// component_region and component_degenerate): the free placements enclosed by forbidden ones.
  RatPolygonSet enclosed_region() const;
  PointsAndSegments enclosed_degenerate() const;
  /// The free placement nearest to z (z itself when it is free), exactly: the nearest point of a
  /// map edge or an isolated tight point, by exact squared distances. O(E).
  RatPoint nearest(const RatPoint& z) const;
  /// The least t >= 0 with z + t d free (d != 0): 0 when z is free, else where the ray from z first
  /// meets an edge or an isolated tight point. nullopt when it meets none (no forbidden placement
  /// lies ahead: only when z is free, or the map is empty). O(E).
  std::optional<mpq_class> first_free_along(const RatPoint& z, const RatPoint& d) const;
  const PlanarMap& map() const { return map_; }

 private:
  std::uint32_t face_component(std::uint32_t face) const;
  /// Faces (bounded, free) and edges and vertices chosen by a component filter.
  template <class Keep>
  RatPolygonSet region_where(Keep keep) const;
  template <class Keep>
  PointsAndSegments degenerate_where(Keep keep) const;
  PlanarMap map_;
  std::vector<char> face_free_;
  std::vector<RatPoint> tight_points_;    ///< sorted
  std::vector<std::uint32_t> component_;  ///< by vertex, then edge, then face (kNone: not free)
  std::uint32_t components_ = 0;
  struct Box {
    double lo_x, lo_y, hi_x, hi_y;
  };
  std::vector<Box> edge_boxes_;  ///< approximate boxes of the edges, widened by their error bound
  // A uniform grid of about E cells over the edge boxes: cell k holds the edges whose box meets
  // it, cell_edges_[cell_start_[k] .. cell_start_[k + 1]).
  double grid_x_ = 0, grid_y_ = 0, cell_w_ = 1, cell_h_ = 1;
  std::uint32_t grid_n_ = 0;
  std::vector<std::uint32_t> cell_start_, cell_edges_;
  void build_grid();
  std::uint32_t column(double x) const;
  std::uint32_t row(double y) const;
  /// The edges whose boxes may meet the segment [a, b] (a superset; each once).
  std::vector<std::uint32_t> edges_near(const RatPoint& a, const RatPoint& b) const;
  struct Cut;  // where a segment meets an edge (free_space.cpp)
  static constexpr std::uint32_t kAlongEdge = 0xfffffffeu, kUnknown = 0xffffffffu;
  std::uint32_t face_leaving(const Cut* cuts, std::size_t count, const RatPoint& to) const;
};

struct PlanOptions {
  /// The Euclidean shortest path (exact comparison of lengths: sums of square roots); otherwise
  /// any path, found greedily (fewer visibility tests).
  bool shortest = false;
  /// false: every vertex of the start's component is tried from every node, not only those the
  /// line reaches tangentially (the same length, more visibility tests; for tests).
  bool reduced_graph = true;
  SumOptions sum;  ///< for the configuration space
};

struct PlanStats {
  std::size_t nodes = 0;             ///< visibility-graph nodes: the start component's vertices, start, goal
  std::size_t visibility_tests = 0;  ///< segments tested for lying in the free space
  std::size_t expanded = 0;          ///< nodes whose visibility was searched
  double ms_cspace = 0;              ///< configuration space (union of the obstacles and the sum)
  double ms_free_space = 0;          ///< the free-space map and its components
  double ms_search = 0;              ///< the path search
};

struct PlanResult {
  bool reachable = false;
  /// Placements from start to goal (both included; a single point when they are equal); each
  /// segment between consecutive placements lies in the closed free space.
  std::vector<RatPoint> path;
  double length = 0;  ///< the path's length (an approximation of the exact sum of square roots)
  /// sum of |path[i + 1] - path[i]|, exactly: one term per segment.
  std::vector<RationalRootTerm> length_terms;
  ConfigurationSpace space;
  /// Unreachable only: the free-space component of the start (region_polygons of its faces, and
  /// its degenerate parts), which does not contain the goal.
  RatPolygonSet start_component;
  PointsAndSegments start_component_degenerate;
  bool start_component_unbounded = false;  ///< it holds the unbounded face (all around the obstacles)
  PlanStats stats;
};

/// A path for the robot's reference point from scene.start to scene.goal in the closed free space
/// (contact allowed). The visibility graph of the free space (its map's vertices in the start's
/// component, the start and the goal) is searched lazily: a node's visible neighbours are found
/// when it is expanded, each by FreeSpace::passage_free; O(N^2 E) in the worst case for N nodes and
/// E map edges. Only edges that reach a plain corner tangentially are tried (the reduced
/// visibility graph; PlanOptions::reduced_graph). The graph holds a shortest path (it bends only
/// at corners of the free space's boundary, tight segments included), so `shortest` is exact: A* with the straight-line distance to
/// the goal, every comparison of lengths exact. Errors: ErrorCode::Blocked when the start or the
/// goal is not free (the message names the obstacle the robot overlaps there), those of
/// configuration_space otherwise.
Result<PlanResult> plan_path(const Scene& scene, const PlanOptions& options = {});

/// The translations t with Q + t inside P (the inner-fit region), exactly.
struct Containment {
  RatPolygonSet region;          ///< the regularised part, canonical
  PointsAndSegments degenerate;  ///< placements that bound no area: exact fits (a point, a segment)
  ConfigurationSpace space;      ///< of the frame B \ P and Q (for pictures)
  bool empty() const { return region.empty() && degenerate.empty(); }
  /// One placement: the lexicographically smallest point of the region and its degenerate parts.
  std::optional<RatPoint> one() const;
};

/// {t : Q + t is a subset of P}. P is framed by a box B that exceeds it by more than Q's diameter
/// on every side; a translation puts Q inside P exactly when Q + t misses int(B \ P) and lies
/// inside B, i.e. when t is a free placement of the robot Q among the obstacle B \ P enclosed by
/// the frame's C-obstacle: the free space's components other than the unbounded face's
/// (FreeSpace::enclosed_region). Exact fits are the tight set's parts there. Errors: those of
/// configuration_space.
Result<Containment> containment(const RatPolygonSet& p, const RatPolygonSet& q, const SumOptions& options = {});

/// The least translation v that separates Q from P: int(P) and int(Q + v) disjoint.
struct Separation {
  bool overlapping = false;  ///< int(P) and int(Q) overlap (v = 0 otherwise)
  RatPoint vector;           ///< v, exact
  mpq_class length2;         ///< |v|^2, exact
  ConfigurationSpace space;  ///< of the obstacle P and the robot Q
};

/// The penetration depth: v is the free placement of Q among P nearest the origin
/// (FreeSpace::nearest), which lies on the boundary of P + (-Q) or on its tight set. Errors: those of
/// configuration_space.
Result<Separation> separation(const RatPolygonSet& p, const RatPolygonSet& q, const SumOptions& options = {});
/// The least v = t d (t >= 0) that separates them along the direction d != 0
/// (FreeSpace::first_free_along). Bounded P and Q always separate along every direction.
Result<Separation> separation_along(const RatPolygonSet& p, const RatPolygonSet& q, const RatPoint& d,
                                    const SumOptions& options = {});

/// The index of an obstacle whose interior the robot at z overlaps, or nullopt when there is none.
std::optional<std::size_t> overlapped_obstacle(const Scene& scene, const RatPoint& z);

}  // namespace msum
