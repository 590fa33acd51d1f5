// SPDX-License-Identifier: Apache-2.0
// Tight sets: a corridor exactly as wide as Q gives a segment, a hole Q fits exactly a point.
#include <gtest/gtest.h>

#include <optional>

#include "msum/sum.hpp"
#include "support/exact_region.hpp"
#include "support/generators.hpp"
#include "support/test_polygons.hpp"

namespace msum {
namespace {

using testdata::rect;

PolygonSet set_of(std::vector<Ring> rings) { return PolygonSet({PolygonWithHoles::from_rings(std::move(rings)).take()}); }

// Every decomposition and every union, the convolutions (whose tight set comes from their own
// arrangement) and auto.
std::vector<SumOptions> all_methods() {
  std::vector<SumOptions> out;
  for (SumMethod m : {SumMethod::ReducedConvolution, SumMethod::FullConvolution, SumMethod::Auto}) {
    SumOptions o;
    o.method = m;
    o.tight_set = true;
    out.push_back(o);
  }
  for (DecompositionMethod d : all_decomposition_methods()) {
    for (UnionMethod u : {UnionMethod::Arrangement, UnionMethod::DivideConquer, UnionMethod::Incremental}) {
      SumOptions o;
      o.method = SumMethod::Decomposition;
      o.decomposition_p.method = o.decomposition_q.method = d;
      o.union_method = u;
      o.tight_set = true;
      out.push_back(o);
    }
  }
  return out;
}

TEST(TightSet, SlotAsWideAsTheSquareIsASegment) {
  // A U whose slot [10,20] x [10,20] is exactly as wide as Q: Q slides down it from y = 25 (the
  // top of the sum, on its boundary) to y = 15 (resting on the slot's floor).
  PolygonSet u = set_of({{{0, 0}, {30, 0}, {30, 20}, {20, 20}, {20, 10}, {10, 10}, {10, 20}, {0, 20}}});
  PolygonSet q = set_of({rect(-5, -5, 5, 5)});
  for (const SumOptions& o : all_methods()) {
    SumResult r = minkowski_sum(u, q, o).take();
    ASSERT_TRUE(r.has_tight_set);
    EXPECT_TRUE(r.tight.points.empty());
    ASSERT_EQ(r.tight.segments.size(), 1u) << to_string(o.decomposition_p.method);
    EXPECT_EQ(r.tight.segments[0].first, RatPoint(Point{15, 15}));
    EXPECT_EQ(r.tight.segments[0].second, RatPoint(Point{15, 25}));
  }
}

TEST(TightSet, HoleThatQFitsExactlyIsAnIsolatedPoint) {
  // The hole filter fills this hole (it is no wider than Q) without changing the set; the tight
  // set still finds the one placement where Q fills the hole.
  PolygonSet frame = set_of({rect(0, 0, 30, 30), rect(10, 10, 20, 20)});
  PolygonSet q = set_of({rect(-5, -5, 5, 5)});
  for (const SumOptions& o : all_methods()) {
    SumResult r = minkowski_sum(frame, q, o).take();
    EXPECT_EQ(r.stats.holes_filled, 1u);
    EXPECT_TRUE(r.tight.segments.empty());
    ASSERT_EQ(r.tight.points.size(), 1u);
    EXPECT_EQ(r.tight.points[0], RatPoint(Point{15, 15}));
  }
  // Greedy-convex cannot take the unfilled hole; the tight set is found with slab pieces then.
  SumOptions greedy;
  greedy.decomposition_p.method = greedy.decomposition_q.method = DecompositionMethod::GreedyConvex;
  greedy.tight_set = true;
  SumResult r = minkowski_sum(frame, q, greedy).take();
  ASSERT_EQ(r.tight.points.size(), 1u);
  EXPECT_EQ(r.tight.points[0], RatPoint(Point{15, 15}));
}

TEST(TightSet, LooseFitsAreNotTight) {
  // The slot is wider than Q: every placement inside can move, nothing is tight.
  PolygonSet u = set_of({{{0, 0}, {30, 0}, {30, 20}, {20, 20}, {20, 10}, {10, 10}, {10, 20}, {0, 20}}});
  PolygonSet q = set_of({rect(-4, -4, 4, 4)});
  for (const SumOptions& o : all_methods()) EXPECT_TRUE(minkowski_sum(u, q, o).take().tight.empty());
  // Two convex shapes never have a tight placement.
  EXPECT_TRUE(minkowski_sum(set_of({rect(0, 0, 3, 2)}), q, all_methods()[0]).take().tight.empty());
}

TEST(TightSet, NotComputedUnlessAsked) {
  SumResult r = minkowski_sum(set_of({rect(0, 0, 3, 2)}), set_of({rect(0, 0, 1, 1)})).take();
  EXPECT_FALSE(r.has_tight_set);
}

TEST(TightSet, CombWhoseGapsFitTheSquareExactlyHasOneSegmentPerGap) {
  // Teeth [0,10], [20,30], [40,50], [60,70] rise from a base [0,70] x [0,10] to y = 40; the gaps
  // are exactly as wide as Q, which slides in each from the rim (y = 45) down to y = 15.
  PolygonSet comb = set_of({{{0, 0}, {70, 0}, {70, 40}, {60, 40}, {60, 10}, {50, 10}, {50, 40}, {40, 40}, {40, 10},
                             {30, 10}, {30, 40}, {20, 40}, {20, 10}, {10, 10}, {10, 40}, {0, 40}}});
  PolygonSet q = set_of({rect(-5, -5, 5, 5)});
  for (const SumOptions& o : all_methods()) {
    SumResult r = minkowski_sum(comb, q, o).take();
    EXPECT_TRUE(r.tight.points.empty());
    ASSERT_EQ(r.tight.segments.size(), 3u);
    for (std::size_t k = 0; k < 3; ++k) {
      const Coord x = 15 + 20 * static_cast<Coord>(k);
      EXPECT_EQ(r.tight.segments[k].first, RatPoint(Point{x, 15}));
      EXPECT_EQ(r.tight.segments[k].second, RatPoint(Point{x, 45}));
    }
  }
}

}  // namespace
}  // namespace msum

namespace msum {
namespace {

// Every method reports the same tight set (docs/DESIGN.md), and every tight feature lies in the
// sum by the independent point oracle. (These generated pairs have no exact fits, so their tight
// sets are empty: the test checks that no method invents one.)
TEST(TightSet, EveryMethodReportsTheSameSetOnGeneratedPairs) {
  using gen::Family;
  const std::vector<std::pair<gen::Case, gen::Case>> pairs = {
      {gen::make_case(Family::Comb, 6, 3), gen::make_case(Family::Comb, 3, 4, 400)},
      {gen::make_case(Family::Fork, 4, 5), gen::make_case(Family::Star, 5, 6, 300)},
      {gen::make_case(Family::Holes, 4, 7), gen::make_case(Family::RandomSimple, 8, 8, 200)},
      {gen::make_case(Family::TouchingHoles, 4, 9), gen::make_case(Family::Knife, 4, 10, 300)},
      {gen::make_case(Family::CollinearComb, 5, 11), gen::make_case(Family::CollinearComb, 3, 12, 500)},
  };
  for (const auto& [a, b] : pairs) {
    SCOPED_TRACE(a.describe() + " + " + b.describe());
    const PolygonSet p = gen::to_polygon_set(a.rings), q = gen::to_polygon_set(b.rings);
    std::optional<TightSet> first;
    for (const SumOptions& o : all_methods()) {
      SumResult r = minkowski_sum(p, q, o).take();
      if (!first) first = r.tight;
      EXPECT_EQ(r.tight, *first) << to_string(o.decomposition_p.method);
    }
    const oracle::QRegion rp = oracle::region_of(p), rq = oracle::region_of(q);
    auto q_of = [](const RatPoint& z) { return oracle::QPoint{z.x(), z.y()}; };
    for (const RatPoint& z : first->points) EXPECT_TRUE(oracle::in_minkowski_sum(rp, rq, q_of(z)));
    for (const auto& [s, t] : first->segments) {
      EXPECT_TRUE(oracle::in_minkowski_sum(rp, rq, q_of(s)));
      EXPECT_TRUE(oracle::in_minkowski_sum(rp, rq, q_of(t)));
    }
  }
}

}  // namespace
}  // namespace msum
