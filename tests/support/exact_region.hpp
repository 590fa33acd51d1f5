// SPDX-License-Identifier: Apache-2.0
// Test-only exact regions: canonical boundary comparison, point location and the point oracle.
//
// Written with bare GMP rationals and no msum kernel code, so that it checks msum (and CGAL)
// independently. A region is a bag of rings whose interior lies on their left (outer rings
// counter-clockwise, holes clockwise); how rings are linked at pinch vertices, where they start
// and whether they carry collinear vertices does not matter to anything here.
#pragma once

#include <gmpxx.h>

#include <string>
#include <vector>

#include "msum/polygon.hpp"

namespace msum::oracle {

struct QPoint {
  mpq_class x, y;
  friend bool operator==(const QPoint& a, const QPoint& b) { return a.x == b.x && a.y == b.y; }
  friend bool operator<(const QPoint& a, const QPoint& b) { return a.x < b.x || (a.x == b.x && a.y < b.y); }
};
using QRing = std::vector<QPoint>;
/// Rings with the interior on their left.
using QRegion = std::vector<QRing>;

std::string to_string(const QPoint& p);  ///< "(7/2, -3)"

/// From msum's canonical results: outer rings as given (counter-clockwise), holes as given (clockwise).
QRegion region_of(const std::vector<RatPolygonWithHoles>& polygons);
QRegion region_of(const PolygonWithHoles& polygon);
QRegion region_of(const PolygonSet& set);
/// From raw rings (outer first, then holes) in any orientation: the outer ring is turned
/// counter-clockwise and the holes clockwise.
QRegion region_of_rings(const std::vector<Ring>& rings);

/// Twice the signed area of a ring (positive when counter-clockwise).
mpq_class twice_area(const QRing& ring);
/// Area of the region: the sum of the rings' signed areas.
mpq_class area(const QRegion& region);

/// A maximal oriented boundary segment, interior on its left. The supporting line is kept as a
/// primitive integer direction (dx, dy) and offset = dx*y - dy*x (the same for every point of the
/// line); positions along it as t = dx*x + dy*y, with t0 < t1.
struct BoundarySegment {
  mpz_class dx, dy;
  mpq_class offset;
  mpq_class t0, t1;

  QPoint at(const mpq_class& t) const;
  QPoint source() const { return at(t0); }
  QPoint target() const { return at(t1); }
  std::string to_string() const;  ///< "(x0, y0) -> (x1, y1)"
  friend bool operator==(const BoundarySegment&, const BoundarySegment&) = default;
  friend bool operator<(const BoundarySegment& a, const BoundarySegment& b);
};

/// The canonical boundary: every edge of every ring, grouped by oriented supporting line, with
/// overlapping or abutting collinear pieces merged into maximal intervals, sorted. Two regular
/// closed polygonal sets are equal exactly when their canonical boundaries are equal.
std::vector<BoundarySegment> canonical_boundary(const QRegion& region);

struct RegionDiff {
  mpq_class area_a, area_b;
  std::vector<BoundarySegment> only_a, only_b;  ///< maximal segments of one side missing in the other
  bool equal() const { return area_a == area_b && only_a.empty() && only_b.empty(); }
  /// Areas, counts and the first differing segment of each side.
  std::string describe(const std::string& name_a, const std::string& name_b) const;
};

/// Exact comparison of two regions by area and canonical boundary.
RegionDiff compare_regions(const QRegion& a, const QRegion& b);

enum class Where { Outside, Boundary, Inside };
const char* to_string(Where where);

/// Exact location of a point in a region (by winding number; Boundary on any edge).
Where locate(const QRegion& region, const QPoint& p);

/// Do the closed regions a and b share a point? Exact: some edges meet, or some vertex of one lies
/// in the other (enough, since every ring of a region that meets the other region's interior
/// without touching its boundary lies entirely inside it).
bool regions_intersect(const QRegion& a, const QRegion& b);

/// The point oracle: z lies in P + Q exactly when P and z - Q share a point.
bool in_minkowski_sum(const QRegion& p, const QRegion& q, const QPoint& z);

/// Who is right about one disputed boundary segment `s` (of a or of b, claimed sums of p and q):
/// probes at the midpoint of s, offset to its left and right by 2^-10 and 2^-20 of its length, each
/// decided by the point oracle and located in a and b.
struct Adjudication {
  bool a_right = true;  ///< a agrees with the oracle at every probe
  bool b_right = true;
  std::string report;   ///< one line per probe
};
Adjudication adjudicate(const QRegion& p, const QRegion& q, const QRegion& a, const QRegion& b,
                        const BoundarySegment& s, const std::string& name_a, const std::string& name_b);

}  // namespace msum::oracle
