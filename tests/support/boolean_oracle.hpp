// SPDX-License-Identifier: Apache-2.0
// Test-only exact checks of Boolean operations: the point truth, canonical polygons from raw
// boundary rings, and the expected degenerate part of an intersection.
//
// Bare GMP rationals over exact_region.hpp and no msum kernel code (canonicalize aside, which is
// the contract's definition of "canonical"), so that it checks msum and CGAL independently.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "msum/boolean.hpp"
#include "support/exact_region.hpp"

namespace msum::oracle {

/// "union", "intersection", "difference", "xor" (msum's names, without calling msum).
std::string op_name(BooleanOp op);

/// Is z in the interior of op(A, B)? Decided from where z lies in A and in B; nullopt when z is
/// on the boundary of A or of B (the regularised result cannot be read off there).
std::optional<bool> in_boolean(const QRegion& a, const QRegion& b, BooleanOp op, const QPoint& z);

/// Who is right about a disputed boundary segment `s` of x or y, claimed results of op(A, B):
/// probes beside the midpoint of s, to its left and right by 2^-10, 2^-20 and 2^-30 of its length,
/// each decided by in_boolean (probes on a boundary of A or B are skipped) and located in x and y.
Adjudication adjudicate_boolean(const QRegion& a, const QRegion& b, BooleanOp op, const QRegion& x,
                                const QRegion& y, const BoundarySegment& s, const std::string& name_x,
                                const std::string& name_y);

/// Canonical polygons with holes (polygon.hpp, canonicalize) from boundary rings with the interior
/// on their left that may touch themselves or each other at vertices, however they are linked
/// there (CGAL gives one polygon with holes per connected boundary, and relatively simple rings):
/// the boundary edges are relinked at each vertex so that every ring bounds one face (each edge
/// continues with the first boundary edge clockwise from its reverse), rings are cut at repeated
/// vertices, counter-clockwise loops become outer rings and each clockwise loop a hole of the
/// smallest outer ring that contains it. So regions touching at a point are separate polygons,
/// and a hole touching its outer ring is a hole of its own (docs/design/arrangement.md).
std::vector<RatPolygonWithHoles> canonical_polygons(const QRegion& rings);

/// Exact points and maximal segments, like msum's PointsAndSegments but in QPoints.
struct QPointsAndSegments {
  std::vector<QPoint> points;                        ///< sorted
  std::vector<std::pair<QPoint, QPoint>> segments;   ///< ends in lexicographic order; sorted
  friend bool operator==(const QPointsAndSegments&, const QPointsAndSegments&) = default;
  std::string to_string() const;
};
QPointsAndSegments to_q(const PointsAndSegments& s);

/// The degenerate part of the closed intersection A ∩ B given its regularised result R: the
/// segments where the boundaries of A and B overlap with the interiors on opposite sides, and the
/// vertices of A on the boundary of B (and of B on A's) that are neither in R nor on such a
/// segment. A and B are regular closed sets described by rings with the interior on their left
/// (no two edges of one region overlapping); every degenerate point is such a vertex, since where
/// boundaries cross or overlap with the interiors on one side the intersection has area.
QPointsAndSegments expected_intersection_degenerate(const QRegion& a, const QRegion& b, const QRegion& r);

}  // namespace msum::oracle
