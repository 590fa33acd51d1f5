// SPDX-License-Identifier: Apache-2.0
// Property: P + q for a point or a segment q. A point gives the translate. A segment gives the
// same canonical polygons as an independent construction with the Boolean engine, P + [a, b] =
// (P + a) u (P + b) u the parallelograms e + [a, b] of P's edges e (a point z of the sum has
// z - [a, b] inside P, so z is in P + a, or crossing P's boundary, so in some e + [a, b]); random
// points are in the sum exactly when the segment placed there meets P. The tight set: a rod as
// long as a gap is tight all along the gap; a rod along a chord of the slab pieces is not.
#include <gtest/gtest.h>

#include <random>
#include <string>

#include "msum/boolean.hpp"
#include "msum/sum.hpp"
#include "property/property_support.hpp"
#include "support/test_polygons.hpp"

namespace msum::prop {
namespace {

// The union of every member of `parts` (one Boolean union at a time, exact).
RatPolygonSet united(const std::vector<RatPolygonSet>& parts) {
  RatPolygonSet out;
  for (const RatPolygonSet& part : parts) out = boolean_operation(out, part, BooleanOp::Union).polygons;
  return out;
}

// P + [a, b] by the Boolean engine alone (no decomposition, no convex sums).
RatPolygonSet swept_by_booleans(const RatPolygonSet& p, const RatPoint& a, const RatPoint& b) {
  std::vector<RatPolygonSet> parts{translated(p, a), translated(p, b)};
  auto edges = [&](const RatRing& r) {
    for (std::size_t i = 0; i < r.size(); ++i) {
      const RatPoint &c = r[i], &d = r[(i + 1) % r.size()];
      RatRing quad{c + a, d + a, d + b, c + b};
      if (cross_sign(c, d, a, b) == Sign::Zero) continue;  // parallel: a segment, no area
      if (orientation(quad[0], quad[1], quad[2]) == Sign::Negative) std::reverse(quad.begin(), quad.end());
      parts.push_back({{quad, {}}});
    }
  };
  for (const RatPolygonWithHoles& poly : p) {
    edges(poly.outer);
    for (const RatRing& h : poly.holes) edges(h);
  }
  return united(parts);
}

// Does the closed segment [u, v] meet the closed set P?
bool meets(const RatPolygonSet& p, const RatPoint& u, const RatPoint& v) {
  for (const RatPolygonWithHoles& poly : p) {
    bool in = locate(poly.outer, u) != Location::Outside;
    for (const RatRing& h : poly.holes) in = in && locate(h, u) != Location::Inside;
    if (in) return true;
    auto crosses = [&](const RatRing& r) {
      for (std::size_t i = 0; i < r.size(); ++i) {
        if (segments_intersect(u, v, r[i], r[(i + 1) % r.size()])) return true;
      }
      return false;
    };
    if (crosses(poly.outer)) return true;
    for (const RatRing& h : poly.holes) {
      if (crosses(h)) return true;
    }
  }
  return false;
}

using testdata::locate_set;

TEST(PropertyPointSegmentSum, APointTranslates) {
  for (gen::Family family : gen::all_families()) {
    const Operand o = operand(family, 16, 3, 1000);
    const RatPolygonSet p = rat_set(o.set);
    const RatPoint t(mpq_class(7, 3), mpq_class(-5, 2));
    Result<SumResult> r = minkowski_sum(p, PointOrSegment{t, t});
    ASSERT_TRUE(r.ok()) << r.error().describe();
    EXPECT_EQ(r.value().polygons, translated(boolean_operation(p, {}, BooleanOp::Union).polygons, t)) << gen::to_string(family);
  }
}

TEST(PropertyPointSegmentSum, ASegmentSweepsAsTheBooleanEngineSays) {
  std::mt19937_64 rng(77);
  std::uniform_int_distribution<int> coord(-300, 300);
  int checked = 0;
  std::size_t tight_features = 0;
  for (gen::Family family : gen::all_families()) {
    for (std::uint64_t seed : {1, 2}) {
      const Operand o = operand(family, 14, seed, 1000);
      const RatPolygonSet p = rat_set(o.set);
      // Random segments, one horizontal and one along an input edge's direction among them.
      const RatPoint a(Point{coord(rng), coord(rng)});
      std::vector<RatPoint> ends{RatPoint(Point{coord(rng), coord(rng)}), a + RatPoint(Point{coord(rng), 0}),
                                 RatPoint(mpq_class(coord(rng), 3), mpq_class(coord(rng), 7))};
      const RatRing& outer = p.front().outer;
      ends.push_back(a + (outer[1] - outer[0]));  // parallel to an edge of P
      for (const RatPoint& b : ends) {
        if (a == b) continue;
        SCOPED_TRACE(gen::to_string(family) + " seed " + std::to_string(seed) + ": segment " + a.to_string() + " to " + b.to_string());
        SumOptions options;
        options.tight_set = true;
        Result<SumResult> r = minkowski_sum(p, PointOrSegment{a, b}, options);
        ASSERT_TRUE(r.ok()) << r.error().describe();
        EXPECT_EQ(r.value().polygons, swept_by_booleans(p, a, b));
        // The exact rational path (slab pieces in input units) gives the same bytes and tight set
        // as the grid path (Hertel-Mehlhorn pieces).
        SumOptions rational = options;
        rational.force_rational = true;
        Result<SumResult> slow = minkowski_sum(p, PointOrSegment{a, b}, rational);
        ASSERT_TRUE(slow.ok());
        EXPECT_EQ(r.value().stats.path, SumPath::Grid);
        EXPECT_EQ(slow.value().stats.path, SumPath::Rational);
        EXPECT_EQ(slow.value().polygons, r.value().polygons);
        EXPECT_EQ(slow.value().tight.points, r.value().tight.points);
        EXPECT_EQ(slow.value().tight.segments, r.value().tight.segments);
        // Every reported tight placement: inside the sum, the rod touching P there, and none of
        // 64 points along the rod strictly inside P.
        std::vector<RatPoint> tight = r.value().tight.points;
        for (const auto& [u, v] : r.value().tight.segments) tight.push_back(RatPoint((u.x() + v.x()) / 2, (u.y() + v.y()) / 2));
        for (const RatPoint& z : tight) {
          EXPECT_EQ(locate_set(r.value().polygons, z), Location::Inside) << "tight " << z.to_string();
          EXPECT_TRUE(meets(p, z - b, z - a)) << "tight " << z.to_string();
          for (int k = 0; k <= 64; ++k) {
            const RatPoint t((z - b).x() + (b - a).x() * mpq_class(k, 64), (z - b).y() + (b - a).y() * mpq_class(k, 64));
            EXPECT_NE(locate_set(p, t), Location::Inside) << "tight " << z.to_string() << ": the rod meets int(P) at " << t.to_string();
          }
        }
        tight_features += tight.size();
        // The point oracle, on random half-grid points of the result's box.
        for (int k = 0; k < 60; ++k) {
          const RatPoint z(mpq_class(coord(rng) * 5, 2), mpq_class(coord(rng) * 5, 2));
          const Location where = locate_set(r.value().polygons, z);
          if (where == Location::Boundary) continue;
          EXPECT_EQ(where == Location::Inside, meets(p, z - b, z - a)) << "at " << z.to_string();
        }
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 2 * static_cast<int>(gen::all_families().size()) * 3);
  RecordProperty("tight_features", static_cast<int>(tight_features));
}

TEST(PropertyPointSegmentSum, ARodAsLongAsTheGapIsTightAlongIt) {
  // Two squares 1 apart; a horizontal rod of length 1 fits the gap exactly at any height in
  // (0, 2): the placements z = (3, y) (the rod from (2, y) to (3, y)) touch both squares only.
  // On the grid (Hertel-Mehlhorn pieces) and on the exact rational path (slab pieces).
  for (bool force_rational : {false, true}) {
    const RatPolygonSet p{{{Point{0, 0}, Point{2, 0}, Point{2, 2}, Point{0, 2}}, {}},
                          {{Point{3, 0}, Point{5, 0}, Point{5, 2}, Point{3, 2}}, {}}};
    SumOptions options;
    options.tight_set = true;
    options.force_rational = force_rational;
    Result<SumResult> fit = minkowski_sum(p, PointOrSegment{RatPoint(Point{0, 0}), RatPoint(Point{1, 0})}, options);
    ASSERT_TRUE(fit.ok());
    ASSERT_EQ(fit.value().polygons.size(), 1u);  // [0, 6] x [0, 2]
    EXPECT_EQ(area(fit.value().polygons), 12);
    ASSERT_EQ(fit.value().tight.segments.size(), 1u);
    EXPECT_EQ(fit.value().tight.segments[0].first, RatPoint(Point{3, 0}));
    EXPECT_EQ(fit.value().tight.segments[0].second, RatPoint(Point{3, 2}));
    EXPECT_TRUE(fit.value().tight.points.empty());
    // A shorter rod leaves a gap in the sum, and nothing tight.
    Result<SumResult> short_rod =
        minkowski_sum(p, PointOrSegment{RatPoint(Point{0, 0}), RatPoint(mpq_class(1, 2), mpq_class(0))}, options);
    ASSERT_TRUE(short_rod.ok());
    EXPECT_EQ(short_rod.value().polygons.size(), 2u);
    EXPECT_TRUE(short_rod.value().tight.points.empty() && short_rod.value().tight.segments.empty());
  }
}

TEST(PropertyPointSegmentSum, ARodAlongAChordOfThePiecesIsNotTight) {
  // A "U" cut by horizontal slab chords (or Hertel-Mehlhorn diagonals); rods along them lie
  // inside P in no piece's interior, yet they meet int(P): nothing is tight (regression:
  // chord-false-tight).
  const RatPolygonSet u{{{Point{0, 0}, Point{6, 0}, Point{6, 6}, Point{4, 6}, Point{4, 2}, Point{2, 2}, Point{2, 6},
                          Point{0, 6}},
                         {}}};
  for (bool force_rational : {true, false}) {  // slab chords (horizontal), then Hertel-Mehlhorn diagonals
    SumOptions options;
    options.tight_set = true;
    options.force_rational = force_rational;
    for (const RatPoint& b : {RatPoint(Point{1, 0}), RatPoint(Point{3, 0}), RatPoint(Point{6, 0}), RatPoint(Point{1, 1}),
                              RatPoint(Point{-1, -1}), RatPoint(Point{2, 4})}) {
      Result<SumResult> r = minkowski_sum(u, PointOrSegment{RatPoint(Point{0, 0}), b}, options);
      ASSERT_TRUE(r.ok());
      EXPECT_TRUE(r.value().tight.points.empty()) << b.to_string();
      EXPECT_TRUE(r.value().tight.segments.empty()) << b.to_string();
      EXPECT_EQ(r.value().polygons, swept_by_booleans(u, RatPoint(Point{0, 0}), b));
    }
  }
}

}  // namespace
}  // namespace msum::prop
