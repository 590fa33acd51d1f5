// SPDX-License-Identifier: Apache-2.0
// Property: max(area P, area Q) <= area(P + Q) <= area(hull P + hull Q), and both area routines agree.
#include <gtest/gtest.h>

#include <algorithm>

#include "property/property_support.hpp"

namespace msum::prop {
namespace {

struct Box {
  Coord x0, y0, x1, y1;
};

Box box_of(const PolygonWithHoles& poly) {
  Box b{poly.outer()[0].x, poly.outer()[0].y, poly.outer()[0].x, poly.outer()[0].y};
  for (const Point& v : poly.outer().vertices()) {
    b = {std::min(b.x0, v.x), std::min(b.y0, v.y), std::max(b.x1, v.x), std::max(b.y1, v.y)};
  }
  return b;
}

// A lower bound on the area of a set (the union of its polygons): the sum of the polygons'
// areas when their bounding boxes are pairwise disjoint (then it is exact), else the largest.
mpq_class area_lower_bound(const PolygonSet& set) {
  const auto& polys = set.polygons();
  bool disjoint = true;
  for (std::size_t i = 0; i < polys.size(); ++i)
    for (std::size_t j = i + 1; j < polys.size(); ++j) {
      const Box a = box_of(polys[i]), b = box_of(polys[j]);
      if (a.x0 <= b.x1 && b.x0 <= a.x1 && a.y0 <= b.y1 && b.y0 <= a.y1) disjoint = false;
    }
  mpq_class total = 0, largest = 0;
  for (const PolygonWithHoles& poly : polys) {
    total += poly.area();
    largest = std::max(largest, poly.area());
  }
  return disjoint ? total : largest;
}

// Area of the hull of all vertex sums of the outer rings: the sum of the two convex hulls, which
// contains P + Q.
mpq_class hull_sum_area(const PolygonSet& p, const PolygonSet& q) {
  std::vector<RatPoint> sums;
  for (const PolygonWithHoles& a : p.polygons())
    for (const Point& u : a.outer().vertices())
      for (const PolygonWithHoles& b : q.polygons())
        for (const Point& v : b.outer().vertices()) sums.push_back(RatPoint(u + v));
  mpq_class twice = twice_signed_area(convex_hull(std::move(sums)));
  return twice / 2;
}

void check_area(const std::vector<CasePair>& pairs) {
  for (const CasePair& pair : pairs) {
    SCOPED_TRACE(pair.describe());
    const auto result = run_sum(pair.p.set, pair.q.set, SumOptions{}, "P + Q");
    if (!result) continue;
    const mpq_class a = area(*result);
    const mpq_class ap = area_lower_bound(pair.p.set), aq = area_lower_bound(pair.q.set);
    EXPECT_GE(a, std::max(ap, aq)) << "area(P + Q) = " << a << ", area P = " << ap << ", area Q = " << aq;
    EXPECT_LE(a, hull_sum_area(pair.p.set, pair.q.set)) << "area(P + Q) = " << a;
    EXPECT_EQ(a, oracle::area(oracle::region_of(*result))) << "msum::area and the oracle's area differ";
  }
}

TEST(PropertyArea, SmallPairs) { check_area(family_pairs(10, 6, {1, 2, 3})); }

TEST(PropertyArea, MediumPairs) { check_area(family_pairs(40, 12, {4, 5})); }

TEST(PropertyArea, LargePairs) { check_area(family_pairs(90, 12, {6})); }

TEST(PropertyArea, MultiPolygonSets) { check_area(multi_polygon_pairs(14, 8, {7})); }

TEST(PropertyArea, LargeCoordinates) { check_area(family_pairs(16, 8, {8, 9}, gen::kLargeScale)); }

}  // namespace
}  // namespace msum::prop
