// SPDX-License-Identifier: Apache-2.0
// The applications against CGAL 5.5: containment by the formula IFP = (P - q) \ ((B \ P) + (-Q)),
// separation by the distance from the origin to the boundary of P + (-Q).
#include <gtest/gtest.h>

#include "msum/apps.hpp"
#include "oracle/cgal_bridge.hpp"
#include "support/exact_region.hpp"
#include "support/generators.hpp"

namespace msum::oracle {
namespace {

Ring negated_ring(const Ring& r) {
  Ring out;
  for (const Point& p : r) out.push_back({-p.x, -p.y});
  return out;
}

RatPolygonSet rat_set(const std::vector<Ring>& rings) {
  RatPolygonWithHoles p;
  p.outer = to_rat_ring(rings[0]);
  for (std::size_t i = 1; i < rings.size(); ++i) p.holes.push_back(to_rat_ring(rings[i]));
  return {p};
}

// CGAL's sum region (one polygon with holes: its counter-clockwise ring and its clockwise ones).
RatPolygonWithHoles polygon_of(const QRegion& region) {
  RatPolygonWithHoles out;
  int outers = 0;
  for (const QRing& ring : region) {
    RatRing r;
    for (const QPoint& q : ring) r.push_back(RatPoint(q.x, q.y));
    if (sgn(twice_area(ring)) > 0) {
      out.outer = std::move(r);
      ++outers;
    } else {
      out.holes.push_back(std::move(r));
    }
  }
  EXPECT_EQ(outers, 1);
  return out;
}

std::vector<Ring> container(int k) {
  switch (k % 3) {
    case 0: return gen::random_simple(8 + k % 7, 100 + static_cast<std::uint64_t>(k), 40);
    case 1: return gen::comb(2 + k % 4, 200 + static_cast<std::uint64_t>(k), 40);
    default: return gen::star(4 + k % 5, 300 + static_cast<std::uint64_t>(k), 40);
  }
}

std::vector<Ring> small_piece(int k) {
  switch (k % 3) {
    case 0: return {{{0, 0}, {4, 0}, {4, 3}, {0, 3}}};
    case 1: return gen::random_simple(5, 400 + static_cast<std::uint64_t>(k), 4);
    default: return {{{0, 0}, {5, 0}, {0, 2}}};
  }
}

TEST(AppsOracle, ContainmentEqualsCgalsFormula) {
  int nonempty = 0;
  for (int k = 0; k < 18; ++k) {
    const std::vector<Ring> p = container(k), q = small_piece(k);
    SCOPED_TRACE("container " + std::to_string(k));
    auto mine = containment(rat_set(p), rat_set(q));
    ASSERT_TRUE(mine.ok());
    // B \ P for a box B exceeding P by more than Q's diameter, its sum with -Q, and (P - q) minus it.
    Coord lo_x = p[0][0].x, lo_y = p[0][0].y, hi_x = lo_x, hi_y = lo_y;
    for (const Point& v : p[0]) {
      lo_x = std::min(lo_x, v.x), hi_x = std::max(hi_x, v.x), lo_y = std::min(lo_y, v.y), hi_y = std::max(hi_y, v.y);
    }
    const Coord m = 20;
    const std::vector<std::vector<Ring>> box = {{{{lo_x - m, lo_y - m}, {hi_x + m, lo_y - m}, {hi_x + m, hi_y + m}, {lo_x - m, hi_y + m}}}};
    const CgalBoolean frame = cgal_boolean(CgalPolygonSet(box), CgalPolygonSet(std::vector<std::vector<Ring>>{p}),
                                           BooleanOp::Difference);
    ASSERT_TRUE(frame.ok) << frame.error;
    std::vector<RatPolygonWithHoles> sums;
    const CgalPolygon minus_q(std::vector<Ring>{negated_ring(q[0])});
    for (const RatPolygonWithHoles& f : frame.polygons) {
      std::vector<Ring> rings{Ring{}};
      for (const RatPoint& v : f.outer) rings[0].push_back(v.to_point());
      for (const RatRing& h : f.holes) {
        rings.emplace_back();
        for (const RatPoint& v : h) rings.back().push_back(v.to_point());
      }
      const CgalSum sum = cgal_minkowski_sum(CgalPolygon(rings), minus_q, CgalMethod::ReducedConvolution);
      ASSERT_TRUE(sum.ok) << sum.error;
      sums.push_back(polygon_of(sum.region));
    }
    Ring shifted;
    for (const Point& v : p[0]) shifted.push_back({v.x - q[0][0].x, v.y - q[0][0].y});
    const CgalBoolean ifp = cgal_boolean(CgalPolygonSet(std::vector<std::vector<Ring>>{{shifted}}), CgalPolygonSet(sums),
                                         BooleanOp::Difference);
    ASSERT_TRUE(ifp.ok) << ifp.error;
    const RegionDiff diff = compare_regions(region_of(mine.value().region), region_of(ifp.polygons));
    EXPECT_TRUE(diff.equal()) << diff.describe("msum", "CGAL");
    nonempty += !mine.value().region.empty();
  }
  EXPECT_GT(nonempty, 6);
}

// The squared distance from the origin to the segment [a, b].
mpq_class distance2_to(const QPoint& a, const QPoint& b) {
  const mpq_class dx = b.x - a.x, dy = b.y - a.y;
  mpq_class t = -(a.x * dx + a.y * dy) / (dx * dx + dy * dy);
  if (t < 0) t = 0;
  if (t > 1) t = 1;
  const mpq_class x = a.x + t * dx, y = a.y + t * dy;
  return x * x + y * y;
}

TEST(AppsOracle, SeparationIsTheDistanceToTheSumsBoundary) {
  int overlapping = 0;
  for (int k = 0; k < 24; ++k) {
    const std::vector<Ring> p = gen::random_simple(6 + k % 9, 500 + static_cast<std::uint64_t>(k), 20);
    const std::vector<Ring> q = gen::random_simple(4 + k % 5, 600 + static_cast<std::uint64_t>(k), 12);
    SCOPED_TRACE("pair " + std::to_string(k));
    auto mine = separation(rat_set(p), rat_set(q));
    ASSERT_TRUE(mine.ok());
    const CgalSum sum = cgal_minkowski_sum(CgalPolygon(p), CgalPolygon(std::vector<Ring>{negated_ring(q[0])}),
                                           CgalMethod::ReducedConvolution);
    ASSERT_TRUE(sum.ok) << sum.error;
    std::optional<mpq_class> d2;
    for (const QRing& ring : sum.region) {
      for (std::size_t i = 0; i < ring.size(); ++i) {
        const mpq_class d = distance2_to(ring[i], ring[(i + 1) % ring.size()]);
        if (!d2 || d < *d2) d2 = d;
      }
    }
    ASSERT_TRUE(d2.has_value());
    if (!mine.value().overlapping) {
      EXPECT_EQ(mine.value().length2, 0);
      continue;
    }
    ++overlapping;
    // The nearest free placement is on the sum's boundary, or nearer on its tight set.
    if (mine.value().space.tight.empty()) {
      EXPECT_EQ(mine.value().length2, *d2);
    } else {
      EXPECT_LE(mine.value().length2, *d2);
    }
  }
  EXPECT_GT(overlapping, 10);
}

}  // namespace
}  // namespace msum::oracle
