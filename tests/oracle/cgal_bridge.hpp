// SPDX-License-Identifier: Apache-2.0
// CGAL 5.5 Minkowski sums and Boolean operations behind a CGAL-free interface (test and benchmark
// use only, never msum).
//
// Only cgal_bridge.cpp includes CGAL, so the heavy templates are compiled once and shared by the
// oracle tests and the comparison benchmarks. Inputs are grid rings or exact rational rings;
// results are exact regions (exact_region.hpp) or canonical rational polygons, converted from
// CGAL's exact number type without passing through doubles.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "msum/boolean.hpp"
#include "msum/polygon.hpp"
#include "support/exact_region.hpp"

namespace msum::oracle {

/// CGAL's ways to compute a Minkowski sum (CGAL/minkowski_sum_2.h).
enum class CgalMethod {
  ReducedConvolution,          ///< minkowski_sum_2(P, Q): the default
  FullConvolution,             ///< minkowski_sum_by_full_convolution_2 (simple polygons only)
  VerticalDecomposition,       ///< Polygon_vertical_decomposition_2 (takes holes)
  TriangulationDecomposition,  ///< Polygon_triangulation_decomposition_2 (takes holes)
  SmallSideAngleBisector,      ///< Small_side_angle_bisector_decomposition_2 (simple polygons only)
  HertelMehlhorn,              ///< Hertel_Mehlhorn_convex_decomposition_2 (simple polygons only)
};

const char* to_string(CgalMethod method);
std::vector<CgalMethod> all_cgal_methods();
/// Whether CGAL 5.5 can sum with `method` when one of the inputs has holes.
bool cgal_accepts(CgalMethod method, bool any_holes);

/// A polygon (with holes) in CGAL's Epeck representation, built once so that timings exclude it.
class CgalPolygon {
 public:
  /// Rings: outer first, then holes, in any orientation (normalised here).
  explicit CgalPolygon(const std::vector<Ring>& rings);
  explicit CgalPolygon(const PolygonWithHoles& polygon);
  ~CgalPolygon();
  CgalPolygon(const CgalPolygon&);
  CgalPolygon& operator=(const CgalPolygon&);
  bool has_holes() const;

  struct Impl;
  const Impl& impl() const { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
};

struct CgalSum {
  bool ok = false;
  std::string error;   ///< what CGAL threw, when !ok
  QRegion region;      ///< outer boundary counter-clockwise, holes clockwise
  std::size_t holes = 0;
  std::size_t vertices = 0;
  double ms = 0;       ///< minkowski_sum_2 alone (no conversion in or out)
};

/// P + Q by CGAL. With `convert` false the result is only timed (region left empty).
CgalSum cgal_minkowski_sum(const CgalPolygon& p, const CgalPolygon& q, CgalMethod method, bool convert = true);

// ---- Boolean operations (CGAL/Boolean_set_operations_2.h, Polygon_set_2 over Epeck) ----------

/// A set of polygons with holes in CGAL's Epeck representation (Polygon_with_holes_2 values),
/// built once so that timings exclude the conversion. Members may overlap: the set is their
/// union. Every member must be a valid polygon with holes (rings may touch at vertices).
class CgalPolygonSet {
 public:
  CgalPolygonSet();
  /// Each polygon as rings: outer first, then holes, in any orientation (normalised here).
  explicit CgalPolygonSet(const std::vector<std::vector<Ring>>& polygons);
  explicit CgalPolygonSet(const PolygonSet& set);
  /// Exact rational polygons (msum's results, fed back), in any orientation.
  explicit CgalPolygonSet(const std::vector<RatPolygonWithHoles>& polygons);
  ~CgalPolygonSet();
  CgalPolygonSet(const CgalPolygonSet&);
  CgalPolygonSet& operator=(const CgalPolygonSet&);
  std::size_t size() const;  ///< members

  struct Impl;
  const Impl& impl() const { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
};

struct CgalBoolean {
  bool ok = false;
  std::string error;  ///< what CGAL threw, when !ok
  /// CGAL's polygons with holes, cut at touching vertices and canonicalised
  /// (boolean_oracle.hpp, canonical_polygons): comparable byte for byte with msum's result.
  std::vector<RatPolygonWithHoles> polygons;
  QRegion region;             ///< CGAL's rings as they came (outer counter-clockwise, holes clockwise)
  std::size_t cgal_polygons = 0, holes = 0, vertices = 0;  ///< of CGAL's own output
  /// Polygon_set_2 built from A's members, the operation with B's members, and the polygons with
  /// holes read out (CGAL values): the work msum's boolean_operation does, from CGAL inputs.
  double ms = 0;
  double ms_op = 0;  ///< the operation and the read-out alone (both sets already built)
};

/// op(A, B) by CGAL: join, intersection, difference or symmetric_difference of Polygon_set_2.
/// With `convert` false the result is only timed (polygons and region left empty).
CgalBoolean cgal_boolean(const CgalPolygonSet& a, const CgalPolygonSet& b, BooleanOp op, bool convert = true);

/// The exact number type behind Epeck's FT in this build, e.g. "mpq_class" (for the docs).
const char* cgal_exact_type_name();

}  // namespace msum::oracle
