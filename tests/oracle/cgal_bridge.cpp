// SPDX-License-Identifier: Apache-2.0
// The only CGAL translation unit: builds Epeck polygons, runs minkowski_sum_2 and the Boolean
// operations of Polygon_set_2, converts exactly.
//
// CGAL is used through its public API only (it is GPL; nothing here is copied from it).
#include "oracle/cgal_bridge.hpp"

#include "support/boolean_oracle.hpp"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/Polygon_convex_decomposition_2.h>
#include <CGAL/Polygon_set_2.h>
#include <CGAL/Polygon_triangulation_decomposition_2.h>
#include <CGAL/Polygon_vertical_decomposition_2.h>
#include <CGAL/Polygon_with_holes_2.h>
#include <CGAL/Small_side_angle_bisector_decomposition_2.h>
#include <CGAL/minkowski_sum_2.h>

#include <chrono>
#include <type_traits>

namespace msum::oracle {

using Kernel = CGAL::Exact_predicates_exact_constructions_kernel;
using CPoint = Kernel::Point_2;
using CPolygon = CGAL::Polygon_2<Kernel>;
using CPwh = CGAL::Polygon_with_holes_2<Kernel>;
using CPolygonSet = CGAL::Polygon_set_2<Kernel>;
using Exact = std::remove_cv_t<std::remove_reference_t<decltype(CGAL::exact(std::declval<Kernel::FT>()))>>;

struct CgalPolygon::Impl {
  CPolygon outer;
  CPwh pwh;
  bool holes = false;
};

struct CgalPolygonSet::Impl {
  std::vector<CPwh> members;
};

namespace {

/// Exact rational from CGAL's exact field type, whichever this CGAL build selected.
/// A template, so that only the branch of the selected type is instantiated.
template <class E>
mpq_class to_mpq(const E& e) {
  if constexpr (std::is_same_v<E, mpq_class>) {
    return e;
  } else if constexpr (std::is_same_v<E, CGAL::Gmpq>) {
    return mpq_class(e.mpq());
  } else {
    // boost::multiprecision::mpq_rational (gmp_rational backend).
    return mpq_class(e.backend().data());
  }
}

/// CGAL's exact field type from an exact rational (the inverse of to_mpq).
template <class E>
E from_mpq(const mpq_class& q) {
  if constexpr (std::is_same_v<E, mpq_class>) {
    return q;
  } else if constexpr (std::is_same_v<E, CGAL::Gmpq>) {
    return CGAL::Gmpq(q.get_mpq_t());
  } else {
    return E(q.get_mpq_t());
  }
}

CPolygon to_cgal(const RatRing& ring, bool counter_clockwise) {
  CPolygon poly;
  for (const RatPoint& p : ring) poly.push_back(CPoint(Kernel::FT(from_mpq<Exact>(p.x())), Kernel::FT(from_mpq<Exact>(p.y()))));
  if (poly.is_counterclockwise_oriented() != counter_clockwise) poly.reverse_orientation();
  return poly;
}

/// CGAL's ring as it is (Polygon_set_2 gives outer boundaries counter-clockwise, holes clockwise;
/// an outer boundary may touch itself at vertices).
QRing from_cgal_as_is(const CPolygon& poly) {
  QRing ring;
  ring.reserve(poly.size());
  for (auto it = poly.vertices_begin(); it != poly.vertices_end(); ++it)
    ring.push_back({to_mpq(CGAL::exact(it->x())), to_mpq(CGAL::exact(it->y()))});
  return ring;
}

CPolygon to_cgal(const Ring& ring, bool counter_clockwise) {
  CPolygon poly;
  for (const Point& p : ring) {
    MSUM_CHECK(in_exact_range(p.x) && in_exact_range(p.y));
    // |c| < 2^31 fits an int exactly.
    poly.push_back(CPoint(static_cast<int>(p.x), static_cast<int>(p.y)));
  }
  if (poly.is_counterclockwise_oriented() != counter_clockwise) poly.reverse_orientation();
  return poly;
}

QRing from_cgal(const CPolygon& poly, bool counter_clockwise) {
  QRing ring;
  ring.reserve(poly.size());
  for (auto it = poly.vertices_begin(); it != poly.vertices_end(); ++it)
    ring.push_back({to_mpq(CGAL::exact(it->x())), to_mpq(CGAL::exact(it->y()))});
  const mpq_class a = twice_area(ring);
  if ((a > 0) != counter_clockwise) std::reverse(ring.begin(), ring.end());
  return ring;
}

std::unique_ptr<CgalPolygon::Impl> make_impl(const std::vector<Ring>& rings) {
  MSUM_CHECK(!rings.empty());
  auto impl = std::make_unique<CgalPolygon::Impl>();
  impl->outer = to_cgal(rings[0], true);
  std::vector<CPolygon> holes;
  for (std::size_t i = 1; i < rings.size(); ++i) holes.push_back(to_cgal(rings[i], false));
  impl->pwh = CPwh(impl->outer, holes.begin(), holes.end());
  impl->holes = !holes.empty();
  return impl;
}

/// TakesHoles: the strategy also decomposes polygons with holes (only then is that overload
/// instantiated).
template <class Decomposition, bool TakesHoles>
CPwh by_decomposition(const CgalPolygon::Impl& p, const CgalPolygon::Impl& q, bool holes) {
  Decomposition d;
  if constexpr (TakesHoles) {
    if (holes) return CGAL::minkowski_sum_2(p.pwh, q.pwh, d);
  }
  return CGAL::minkowski_sum_2(p.outer, q.outer, d);
}

CPwh run(const CgalPolygon::Impl& p, const CgalPolygon::Impl& q, CgalMethod method) {
  const bool holes = p.holes || q.holes;
  switch (method) {
    case CgalMethod::ReducedConvolution:
      return holes ? CGAL::minkowski_sum_2(p.pwh, q.pwh) : CGAL::minkowski_sum_2(p.outer, q.outer);
    case CgalMethod::FullConvolution:
      return CGAL::minkowski_sum_by_full_convolution_2(p.outer, q.outer);
    case CgalMethod::VerticalDecomposition:
      return by_decomposition<CGAL::Polygon_vertical_decomposition_2<Kernel>, true>(p, q, holes);
    case CgalMethod::TriangulationDecomposition:
      return by_decomposition<CGAL::Polygon_triangulation_decomposition_2<Kernel>, true>(p, q, holes);
    case CgalMethod::SmallSideAngleBisector:
      return by_decomposition<CGAL::Small_side_angle_bisector_decomposition_2<Kernel>, false>(p, q, false);
    case CgalMethod::HertelMehlhorn:
      return by_decomposition<CGAL::Hertel_Mehlhorn_convex_decomposition_2<Kernel>, false>(p, q, false);
  }
  throw InternalError("unknown CGAL method");
}

template <class RingT>
CPwh pwh_of(const std::vector<RingT>& rings) {
  MSUM_CHECK(!rings.empty());
  const CPolygon outer = to_cgal(rings[0], true);
  std::vector<CPolygon> holes;
  for (std::size_t i = 1; i < rings.size(); ++i) holes.push_back(to_cgal(rings[i], false));
  return CPwh(outer, holes.begin(), holes.end());
}

/// The union of the members as a Polygon_set_2 (one member is inserted as it is).
CPolygonSet build_set(const std::vector<CPwh>& members) {
  if (members.empty()) return CPolygonSet();
  if (members.size() == 1) return CPolygonSet(members[0]);
  CPolygonSet s;
  s.join(members.begin(), members.end());
  return s;
}

void apply(CPolygonSet& a, const CPolygonSet& b, BooleanOp op) {
  switch (op) {
    case BooleanOp::Union: a.join(b); return;
    case BooleanOp::Intersection: a.intersection(b); return;
    case BooleanOp::Difference: a.difference(b); return;
    case BooleanOp::SymmetricDifference: a.symmetric_difference(b); return;
  }
  throw InternalError("unknown Boolean operation");
}

}  // namespace

const char* to_string(CgalMethod method) {
  switch (method) {
    case CgalMethod::ReducedConvolution: return "cgal-reduced-convolution";
    case CgalMethod::FullConvolution: return "cgal-full-convolution";
    case CgalMethod::VerticalDecomposition: return "cgal-vertical";
    case CgalMethod::TriangulationDecomposition: return "cgal-triangulation";
    case CgalMethod::SmallSideAngleBisector: return "cgal-ssab";
    case CgalMethod::HertelMehlhorn: return "cgal-hertel-mehlhorn";
  }
  return "?";
}

std::vector<CgalMethod> all_cgal_methods() {
  return {CgalMethod::ReducedConvolution,         CgalMethod::FullConvolution,
          CgalMethod::VerticalDecomposition,      CgalMethod::TriangulationDecomposition,
          CgalMethod::SmallSideAngleBisector,     CgalMethod::HertelMehlhorn};
}

bool cgal_accepts(CgalMethod method, bool any_holes) {
  switch (method) {
    case CgalMethod::ReducedConvolution:
    case CgalMethod::VerticalDecomposition:
    case CgalMethod::TriangulationDecomposition: return true;
    case CgalMethod::FullConvolution:
    case CgalMethod::SmallSideAngleBisector:
    case CgalMethod::HertelMehlhorn: return !any_holes;
  }
  return false;
}

CgalPolygon::CgalPolygon(const std::vector<Ring>& rings) : impl_(make_impl(rings)) {}

CgalPolygon::CgalPolygon(const PolygonWithHoles& polygon) {
  std::vector<Ring> rings{polygon.outer().vertices()};
  for (const Polygon& h : polygon.holes()) rings.push_back(h.vertices());
  impl_ = make_impl(rings);
}

CgalPolygon::~CgalPolygon() = default;
CgalPolygon::CgalPolygon(const CgalPolygon& other) : impl_(std::make_unique<Impl>(*other.impl_)) {}
CgalPolygon& CgalPolygon::operator=(const CgalPolygon& other) {
  impl_ = std::make_unique<Impl>(*other.impl_);
  return *this;
}
bool CgalPolygon::has_holes() const { return impl_->holes; }

CgalSum cgal_minkowski_sum(const CgalPolygon& p, const CgalPolygon& q, CgalMethod method, bool convert) {
  CgalSum out;
  if (!cgal_accepts(method, p.has_holes() || q.has_holes())) {
    out.error = std::string(to_string(method)) + " does not take polygons with holes";
    return out;
  }
  try {
    const auto start = std::chrono::steady_clock::now();
    const CPwh sum = run(p.impl(), q.impl(), method);
    out.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    out.holes = sum.number_of_holes();
    out.vertices = sum.outer_boundary().size();
    for (auto h = sum.holes_begin(); h != sum.holes_end(); ++h) out.vertices += h->size();
    if (convert) {
      MSUM_CHECK(!sum.is_unbounded());
      out.region.push_back(from_cgal(sum.outer_boundary(), true));
      for (auto h = sum.holes_begin(); h != sum.holes_end(); ++h) out.region.push_back(from_cgal(*h, false));
    }
    out.ok = true;
  } catch (const std::exception& e) {
    out.error = std::string(to_string(method)) + " threw: " + e.what();
  }
  return out;
}

CgalPolygonSet::CgalPolygonSet() : impl_(std::make_unique<Impl>()) {}

CgalPolygonSet::CgalPolygonSet(const std::vector<std::vector<Ring>>& polygons) : CgalPolygonSet() {
  for (const std::vector<Ring>& rings : polygons) impl_->members.push_back(pwh_of(rings));
}

CgalPolygonSet::CgalPolygonSet(const PolygonSet& set) : CgalPolygonSet() {
  for (const PolygonWithHoles& p : set.polygons()) {
    std::vector<Ring> rings{p.outer().vertices()};
    for (const Polygon& h : p.holes()) rings.push_back(h.vertices());
    impl_->members.push_back(pwh_of(rings));
  }
}

CgalPolygonSet::CgalPolygonSet(const std::vector<RatPolygonWithHoles>& polygons) : CgalPolygonSet() {
  for (const RatPolygonWithHoles& p : polygons) {
    std::vector<RatRing> rings{p.outer};
    rings.insert(rings.end(), p.holes.begin(), p.holes.end());
    impl_->members.push_back(pwh_of(rings));
  }
}

CgalPolygonSet::~CgalPolygonSet() = default;
CgalPolygonSet::CgalPolygonSet(const CgalPolygonSet& other) : impl_(std::make_unique<Impl>(*other.impl_)) {}
CgalPolygonSet& CgalPolygonSet::operator=(const CgalPolygonSet& other) {
  impl_ = std::make_unique<Impl>(*other.impl_);
  return *this;
}
std::size_t CgalPolygonSet::size() const { return impl_->members.size(); }

CgalBoolean cgal_boolean(const CgalPolygonSet& a, const CgalPolygonSet& b, BooleanOp op, bool convert) {
  CgalBoolean out;
  try {
    using Clock = std::chrono::steady_clock;
    const auto t0 = Clock::now();
    CPolygonSet sa = build_set(a.impl().members);
    const CPolygonSet sb = build_set(b.impl().members);
    const auto t1 = Clock::now();
    apply(sa, sb, op);
    std::vector<CPwh> result;
    sa.polygons_with_holes(std::back_inserter(result));
    const auto t2 = Clock::now();
    out.ms = std::chrono::duration<double, std::milli>(t2 - t0).count();
    out.ms_op = std::chrono::duration<double, std::milli>(t2 - t1).count();
    out.cgal_polygons = result.size();
    for (const CPwh& p : result) {
      if (p.is_unbounded()) throw std::runtime_error("an unbounded result polygon");
      out.holes += p.number_of_holes();
      out.vertices += p.outer_boundary().size();
      for (auto h = p.holes_begin(); h != p.holes_end(); ++h) out.vertices += h->size();
      if (!convert) continue;
      out.region.push_back(from_cgal_as_is(p.outer_boundary()));
      for (auto h = p.holes_begin(); h != p.holes_end(); ++h) out.region.push_back(from_cgal_as_is(*h));
    }
    if (convert) out.polygons = canonical_polygons(out.region);
    out.ok = true;
  } catch (const std::exception& e) {
    out.error = std::string("CGAL ") + op_name(op) + " threw: " + e.what();
  }
  return out;
}

const char* cgal_exact_type_name() {
  if constexpr (std::is_same_v<Exact, mpq_class>) return "mpq_class (CGAL_USE_GMPXX)";
  else if constexpr (std::is_same_v<Exact, CGAL::Gmpq>) return "CGAL::Gmpq";
  else return "boost::multiprecision gmp_rational";
}

}  // namespace msum::oracle
