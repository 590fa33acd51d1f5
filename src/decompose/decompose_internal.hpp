// SPDX-License-Identifier: Apache-2.0
// Private interface of the decompose module: boundary corners, ray shooting, face tracing, pieces.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "msum/decompose.hpp"
#include "msum/error.hpp"
#include "msum/kernel_metrics.hpp"
#include "msum/polygon.hpp"

namespace msum::decompose_detail {

/// An error of a decomposition call (no file, ring or vertex: the caller names them).
inline Error make_error(ErrorCode code, std::string message) {
  Error e;
  e.code = code;
  e.message = std::move(message);
  return e;
}

/// A closed segment with exact endpoints. Boundary segments are directed with the region on
/// their left; chords have the region on both sides.
struct Segment {
  RatPoint a;
  RatPoint b;
};

/// Sorts chords by their ends (lexicographically) and drops repeats (a slab chord shot from both
/// of its ends, given with the same orientation).
void sort_unique(std::vector<Segment>& chords);

/// The boundary of a polygon with holes as rings with the region on the left of every edge
/// (outer ring counter-clockwise, holes clockwise). Rings may touch each other at isolated
/// points; where a vertex of one ring lies inside an edge of another, that edge is split there,
/// so that every boundary point at which two rings meet is a vertex of both.
struct Boundary {
  std::vector<Ring> rings;
  std::vector<Segment> edges;  ///< every ring edge, directed, in ring order
};

Boundary make_boundary(const PolygonWithHoles& polygon);

/// A corner of the region at a boundary point: the open angular sector swept counter-clockwise
/// from the direction apex->out to the direction apex->in. At an ordinary vertex `out` is the
/// ring's next vertex and `in` its previous one; where rings touch, the sector runs from a ring's
/// outgoing edge to the next boundary edge counter-clockwise around the apex.
struct Corner {
  Point apex;
  Point out;
  Point in;
};

/// corners[r][k]: the corner that starts with the outgoing edge of vertex k of ring r.
std::vector<std::vector<Corner>> region_corners(const Boundary& boundary);

/// Interior angle > 180 degrees. Degree 2, exact on grid points.
bool is_reflex(const Corner& corner);

/// True when the direction from corner.apex toward `toward` lies strictly inside the corner
/// (neither along one of its sides nor outside). Three orientations.
bool points_into(const Corner& corner, const RatPoint& toward);
/// The same for a grid point `toward` (|c| < 2^32), with grid orientations only.
bool points_into(const Corner& corner, const Point& toward);

/// True when a chord from the apex toward `toward` (which points_into the corner) splits it into
/// two angles of at most 180 degrees.
bool splits_convex(const Corner& corner, const RatPoint& toward);
bool splits_convex(const Corner& corner, const Point& toward);

/// The first point where the open ray from `from` through `toward` meets one of the segments
/// (closed); segments with an endpoint equal to `from` are ignored (they are incident to the
/// ray's start, and the ray leaves into the region's interior). Throws InternalError when the
/// ray meets nothing (it cannot: the region is bounded). O(segments) orientations and at most
/// one exact construction per segment crossed.
RatPoint shoot_ray(const RatPoint& from, const RatPoint& toward, const std::vector<Segment>& boundary,
                   const std::vector<Segment>& chords);

/// Faces of the subdivision of the region by `chords`: boundary segments directed with the
/// region on the left, chords undirected. Segments are split wherever an endpoint of another
/// segment lies inside them; identical chords are merged. Returns every face cycle with the
/// region on its left (counter-clockwise), collinear vertices removed.
std::vector<RatRing> trace_faces(const std::vector<Segment>& boundary, const std::vector<Segment>& chords);

/// True when the ring is a counter-clockwise convex polygon of positive area: at least three
/// vertices, no right turn, and its edge directions go around exactly once.
bool is_convex_ccw(const RatRing& ring);

/// Checks (MSUM_CHECK) that every piece is convex and counter-clockwise and that the piece
/// areas sum exactly to the polygon's area.
void check_pieces(const PolygonWithHoles& polygon, const std::vector<RatRing>& pieces);

/// Chords (or diagonals) and the resulting pieces of one method on one polygon.
struct MethodOutput {
  std::vector<RatRing> pieces;
  std::size_t chords = 0;
};

MethodOutput slab(const PolygonWithHoles& polygon, const Point& direction);
MethodOutput angle_bisector(const PolygonWithHoles& polygon);

// ---- Methods with Steiner points (Section 5.3), each on a polygon with holes. ----

MethodOutput kd(const PolygonWithHoles& polygon);
MethodOutput min_length_angle_bisector(const PolygonWithHoles& polygon);
MethodOutput angle_bisector_kd(const PolygonWithHoles& polygon);
MethodOutput improved_angle_bisector(const PolygonWithHoles& polygon);
MethodOutput reflex_angle_bisector(const PolygonWithHoles& polygon);
MethodOutput small_side_angle_bisector(const PolygonWithHoles& polygon);

// ---- Vertex-only methods: a ring of input vertices and diagonals between its positions. ----

/// A polygon with holes as weakly simple counter-clockwise rings (footnote 4): every hole is
/// joined by a bridge diagonal to the outer ring or to a hole already joined, and the ring walks
/// around the region once, visiting the two ends of every bridge twice. Rings that touch at a
/// point are already joined there and need no bridge; that point is visited once per corner of
/// the region at it. Without holes the ring is the outer ring itself. At every position the
/// corner from the direction to the next position counter-clockwise to the direction to the
/// previous one is exactly the region near that point, so index-based polygon algorithms work
/// on positions as if the ring were simple.
struct VertexRing {
  std::vector<Point> points;     ///< positions 0..n-1, counter-clockwise, region on the left
  std::vector<bool> reflex;      ///< corner at the position exceeds 180 degrees
  std::size_t bridges = 0;       ///< bridge diagonals added (each appears as two ring edges); all
                                 ///< counted on the first ring
  std::size_t size() const { return points.size(); }
  std::size_t next(std::size_t i) const { return i + 1 == points.size() ? 0 : i + 1; }
  std::size_t prev(std::size_t i) const { return i == 0 ? points.size() - 1 : i - 1; }
};

std::vector<VertexRing> make_vertex_rings(const PolygonWithHoles& polygon);

/// A diagonal between two ring positions, first < second.
using Diagonal = std::pair<std::size_t, std::size_t>;

/// Which position pairs are diagonals: the points differ, the direction to the other end lies
/// strictly inside the corner at both ends, and the open segment meets no boundary point.
/// Exact (grid orientations in __int128). Ring edges are not diagonals.
class DiagonalTable {
 public:
  /// All pairs when `reflex_only` is false; otherwise only pairs with a reflex end (the others
  /// read as false). O(n^2) pairs, O(n) per pair after a bounding-box filter.
  DiagonalTable(const VertexRing& ring, bool reflex_only);
  bool operator()(std::size_t i, std::size_t j) const { return valid_[i * n_ + j] != 0; }
  std::size_t size() const { return n_; }

 private:
  std::size_t n_ = 0;
  std::vector<unsigned char> valid_;  // symmetric n x n
};

/// A left turn a -> b -> c, or straight on (180 degrees); false for a right turn and for turning
/// back (a -> b -> a direction, as at a bridge end). Use it for every convexity test on ring
/// positions: orientation() alone reads turning back as straight.
bool convex_turn(const Point& a, const Point& b, const Point& c);

/// The open grid segment (p, q) meets the closed segment [a, b] (bounding boxes, then grid
/// orientations; exact).
bool open_segment_meets(const Point& p, const Point& q, const Point& a, const Point& b);

/// True when position j lies strictly inside the corner at position i (direction test only).
bool points_into_corner(const VertexRing& ring, std::size_t i, std::size_t j);

/// The pieces cut out by non-crossing diagonals (each a valid diagonal; duplicates are an
/// error), as counter-clockwise rings with collinear vertices removed. O(n + d log d).
std::vector<RatRing> pieces_from_diagonals(const VertexRing& ring, const std::vector<Diagonal>& diagonals);

/// Degree metrics (degree_squares, max_degree) and chord_length of the decomposition graph.
void add_graph_metrics(const PolygonWithHoles& polygon, const std::vector<RatRing>& pieces, DecompositionMetrics& metrics);
/// A ring's perimeter in doubles (display only: chord_length is (pieces - boundary) / 2).
double ring_perimeter(const RatRing& ring);

/// Each vertex-only method returns its diagonals; the caller builds and checks the pieces.
std::vector<Diagonal> naive_triangulation(const VertexRing& ring, const DiagonalTable& diagonals);
std::vector<Diagonal> min_max_degree_triangulation(const VertexRing& ring, const DiagonalTable& diagonals);
std::vector<Diagonal> min_degree_squares_triangulation(const VertexRing& ring, const DiagonalTable& diagonals);
std::vector<Diagonal> greedy_convex(const VertexRing& ring, const DiagonalTable& diagonals);
std::vector<Diagonal> hertel_mehlhorn(const VertexRing& ring, const DiagonalTable& diagonals);
/// Hertel-Mehlhorn's pass over a given triangulation (its diagonals).
std::vector<Diagonal> hertel_mehlhorn_of(const VertexRing& ring, const std::vector<Diagonal>& triangulation);
/// A triangulation by ear clipping, without the table (ear_triangulation.cpp): O(n^2). Nothing
/// when it finds no ear (then use naive_triangulation with the table).
std::optional<std::vector<Diagonal>> ear_triangulation(const VertexRing& ring);
std::vector<Diagonal> min_convex(const VertexRing& ring, const DiagonalTable& reflex_diagonals);
std::vector<Diagonal> min_degree_squares_convex(const VertexRing& ring, const DiagonalTable& reflex_diagonals);
std::vector<Diagonal> min_length_convex(const VertexRing& ring, const DiagonalTable& reflex_diagonals);
/// `mixed` on one polygon: the decomposition minimising c(D_PQ) for Q = P decomposed the same way.
std::vector<Diagonal> mixed_self(const VertexRing& ring, const DiagonalTable& reflex_diagonals);

/// The chords and pieces of any method except the convex shortcut (methods.cpp).
MethodOutput run_method(const PolygonWithHoles& polygon, const DecompositionOptions& options);

}  // namespace msum::decompose_detail
