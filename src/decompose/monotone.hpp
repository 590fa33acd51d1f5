// SPDX-License-Identifier: Apache-2.0
// Private interface of the O(n log n) triangulation of a polygon with holes (monotone_*.cpp).
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <vector>

#include "decompose/decompose_internal.hpp"
#include "msum/polygon.hpp"

namespace msum::decompose_detail {

/// The rings of a polygon with holes as one vertex list: vertex v lies on one ring, next[v] and
/// prev[v] are its neighbours there, and the region lies to the left of every edge v -> next[v]
/// (outer ring counter-clockwise, holes clockwise). Edge v is the edge v -> next[v].
struct RingVertices {
  std::vector<Point> points;
  std::vector<std::size_t> next;
  std::vector<std::size_t> prev;
  std::size_t size() const { return points.size(); }
};

RingVertices ring_vertices(const PolygonWithHoles& polygon);

/// The sweep order of de Berg et al., Section 3.2: p is above q when p.y > q.y, or p.y == q.y
/// and p.x < q.x (the plane sheared by an infinitesimal amount, so that no two vertices share a
/// sweep line). Exact: integer comparisons only.
inline bool above(const Point& p, const Point& q) { return p.y != q.y ? p.y > q.y : p.x < q.x; }

/// A diagonal between two vertices of a RingVertices.
using VertexPair = std::pair<std::size_t, std::size_t>;

/// The diagonals that cut the region into pieces monotone in the sweep order (de Berg et al.,
/// Computational Geometry, 3rd ed., Section 3.2, MakeMonotone), by a plane sweep in
/// O(n log n). Nothing when two rings touch (a repeated point, or a vertex inside another ring's
/// edge): the sweep detects that and the caller takes the bridged path instead.
std::optional<std::vector<VertexPair>> monotone_diagonals(const RingVertices& rings);

/// A triangle of vertex indices, counter-clockwise, of positive area.
using Triangle = std::array<std::size_t, 3>;

/// A triangulation of the region: n - 2 + 2h triangles for n vertices and h holes, every vertex
/// used (collinear ones included). Nothing when rings touch (see monotone_diagonals).
std::optional<std::vector<Triangle>> monotone_triangulation(const RingVertices& rings);

/// Hertel-Mehlhorn on a triangulation of the region (hertel_mehlhorn.cpp): the convex pieces
/// left after removing every diagonal not essential at either end, as vertex cycles
/// (counter-clockwise), and the number of diagonals kept. O(n).
struct VertexPieces {
  std::vector<std::vector<std::size_t>> pieces;
  std::size_t diagonals = 0;
};
VertexPieces hertel_mehlhorn_of_triangles(const RingVertices& rings, const std::vector<Triangle>& triangles);

/// Fills the n x n table `valid` (all zero on entry) with the diagonals of a vertex ring, all of
/// them or only those with a reflex end, by walking the swept triangulation of the polygon from
/// each source (visibility_table.cpp). False, leaving `valid` untouched, where rings touch.
bool visibility_table(const VertexRing& ring, bool reflex_only, std::vector<unsigned char>& valid);

/// The pairs of reflex vertices (each pair lexicographically ordered, sorted) whose open segment
/// lies in the open interior of the polygon, by the same walk (visibility_table.cpp); nothing
/// where rings touch. For the eliminators of the small-side AB, which start on the whole polygon.
std::optional<std::vector<std::pair<Point, Point>>> visible_reflex_pairs(const PolygonWithHoles& polygon);

/// naive-triangulation (false) or hertel-mehlhorn (true) on the swept triangulation
/// (swept_methods.cpp); nothing when rings touch.
std::optional<MethodOutput> swept_decomposition(const PolygonWithHoles& polygon, bool hertel_mehlhorn);

}  // namespace msum::decompose_detail
