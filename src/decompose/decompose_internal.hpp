// SPDX-License-Identifier: Apache-2.0
// Private interface of the decompose module: boundary corners, ray shooting, face tracing, pieces.
#pragma once

#include <cstddef>
#include <vector>

#include "msum/decompose.hpp"
#include "msum/polygon.hpp"

namespace msum::decompose_detail {

/// A closed segment with exact endpoints. Boundary segments are directed with the region on
/// their left; chords have the region on both sides.
struct Segment {
  RatPoint a;
  RatPoint b;
};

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

MethodOutput greedy_convex(const Ring& outer);
MethodOutput slab(const PolygonWithHoles& polygon, const Point& direction);
MethodOutput angle_bisector(const PolygonWithHoles& polygon);

}  // namespace msum::decompose_detail
