// SPDX-License-Identifier: Apache-2.0
// Property: perfect fits (Q a mirrored hole or slot of P) agree across methods and with the oracle.
#include <gtest/gtest.h>

#include <algorithm>
#include <optional>

#include "property/property_support.hpp"

namespace msum::prop {
namespace {

// Methods agree on the pair, and the sum contains `must_contain` (where Q fits exactly) and
// matches the point oracle at probes around it and at the usual probe points.
void check_fit(const PolygonSet& p, const PolygonSet& q, bool p_holes, const oracle::QPoint& must_contain,
               std::uint64_t seed) {
  const std::vector<Config> table = configs(p_holes, false, true);
  const auto reference = run_sum(p, q, table.front().options, table.front().name);
  if (!reference) return;
  for (std::size_t k = 1; k < table.size(); ++k) {
    SCOPED_TRACE(table[k].name);
    const auto result = run_sum(p, q, table[k].options, table[k].name);
    if (result) expect_same(*result, *reference, table[k].name, table.front().name);
  }
  const oracle::QRegion rp = oracle::region_of(p), rq = oracle::region_of(q);
  const oracle::QRegion sum = oracle::region_of(*reference);
  EXPECT_NE(oracle::locate(sum, must_contain), oracle::Where::Outside)
      << "the perfect-fit placement " << oracle::to_string(must_contain) << " is missing from the sum";
  std::vector<oracle::QPoint> probes = probe_points(*reference, 30, seed);
  const mpq_class d(1, 997);
  for (int dx = -1; dx <= 1; ++dx)
    for (int dy = -1; dy <= 1; ++dy) probes.push_back({must_contain.x + dx * d, must_contain.y + dy * d});
  // Every method reports the same tight set, and the exact-fit placement is in it (as an isolated
  // point or on a segment), unless it lies on the sum's boundary.
  std::optional<TightSet> tight;
  for (const Config& c : table) {
    SumOptions o = c.options;
    o.tight_set = true;
    Result<SumResult> r = minkowski_sum(p, q, o);
    if (!r) continue;
    if (!tight) tight = r.value().tight;
    EXPECT_EQ(r.value().tight, *tight) << c.name << " reports another tight set than " << table.front().name;
  }
  if (tight && oracle::locate(sum, must_contain) == oracle::Where::Inside) {
    const RatPoint fit(must_contain.x, must_contain.y);
    bool found = std::find(tight->points.begin(), tight->points.end(), fit) != tight->points.end();
    for (const auto& [a, b] : tight->segments) found = found || on_segment(fit, a, b);
    EXPECT_TRUE(found) << "the exact fit " << oracle::to_string(must_contain) << " is not in the tight set ("
                       << tight->points.size() << " points, " << tight->segments.size() << " segments)";
  }
  for (const oracle::QPoint& z : probes) {
    const bool truth = oracle::in_minkowski_sum(rp, rq, z);
    const oracle::Where where = oracle::locate(sum, z);
    EXPECT_EQ(where != oracle::Where::Outside, truth)
        << "at " << oracle::to_string(z) << " the oracle says " << (truth ? "in" : "out") << ", the result "
        << oracle::to_string(where);
  }
}

Ring reflected(const Ring& ring) {
  Ring out;
  for (const Point& v : ring) out.push_back({-v.x, -v.y});
  return out;
}

// Q = -H for a hole H of P: at z = 0, z - Q = H touches P along the whole hole boundary.
TEST(PropertyPerfectFit, MirroredHoleFitsExactly) {
  for (gen::Family f : {gen::Family::Holes, gen::Family::StarHoles, gen::Family::TouchingHoles}) {
    for (int size : {1, 4, 9}) {
      for (std::uint64_t seed : {1u, 2u}) {
        const gen::Case c = gen::make_case(f, size, seed);
        const PolygonSet p = gen::to_polygon_set(c.rings);
        for (std::size_t h = 1; h < c.rings.size() && h <= 2; ++h) {
          SCOPED_TRACE(c.describe() + ", Q = -(hole " + std::to_string(h) + ")");
          check_fit(p, gen::to_polygon_set({reflected(c.rings[h])}), true, {0, 0}, seed * 10 + h);
        }
      }
    }
  }
}

// A U-shaped P whose slot [10, 20] x [5, 20] is exactly as wide as Q (a square, or the slot's
// own mirror image): Q slides along the slot, the sum's slot closes into a tight segment.
TEST(PropertyPerfectFit, SquareSlidesThroughSlot) {
  const Ring u = {{0, 0}, {30, 0}, {30, 20}, {20, 20}, {20, 5}, {10, 5}, {10, 20}, {0, 20}};
  const PolygonSet p = gen::to_polygon_set({u});
  {
    SCOPED_TRACE("Q = [0, 10]^2");
    const Ring square = {{0, 0}, {10, 0}, {10, 10}, {0, 10}};
    // z - Q = [zx - 10, zx] x [zy - 10, zy] sits in the slot at z = (20, 15).
    check_fit(p, gen::to_polygon_set({square}), false, {20, 15}, 1);
  }
  {
    SCOPED_TRACE("Q = -slot");
    const Ring slot = {{10, 5}, {20, 5}, {20, 20}, {10, 20}};
    check_fit(p, gen::to_polygon_set({reflected(slot)}), false, {0, 0}, 2);
  }
  {
    SCOPED_TRACE("Q = triangle wedged in the slot");
    const Ring wedge = {{-5, 0}, {5, 0}, {0, 10}};
    // z - Q has its top edge from (zx - 5, zy) to (zx + 5, zy): wedged at z = (15, 20).
    check_fit(p, gen::to_polygon_set({wedge}), false, {15, 20}, 3);
  }
}

}  // namespace
}  // namespace msum::prop
