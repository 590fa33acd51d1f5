// SPDX-License-Identifier: Apache-2.0
// The convolution segments (counts, weights, the half-open rule for parallel edges), the
// collision test, and what `auto` chooses and reports.
#include <gtest/gtest.h>

#include <map>
#include <string>

#include "msum/io.hpp"
#include "msum/sum.hpp"
#include "sum/convolution.hpp"
#include "support/generators.hpp"

namespace msum {
namespace {

using detail::ConvolutionKind;

PolygonSet set_of(std::vector<Ring> rings) { return gen::to_polygon_set({std::move(rings)}); }
Ring square(Coord x0, Coord y0, Coord w) { return {{x0, y0}, {x0 + w, y0}, {x0 + w, y0 + w}, {x0, y0 + w}}; }

// Net weight of each directed segment (source, target), for comparing multisets.
std::map<std::string, int> weights(const std::vector<WeightedSegment>& s) {
  std::map<std::string, int> out;
  for (const WeightedSegment& w : s) out[w.source.to_string() + " -> " + w.target.to_string()] += w.weight;
  return out;
}

TEST(ConvolutionSegments, ConvexPairsGiveEachEdgeOnceEvenWhenEdgesAreParallel) {
  // Two axis-parallel squares: every edge of one is parallel to an edge of the other. The
  // convolution of two convex polygons is the merged edge cycle: 4 + 4 segments, each once.
  const PolygonSet p = set_of({square(0, 0, 2)}), q = set_of({square(0, 0, 1)});
  for (ConvolutionKind kind : {ConvolutionKind::Reduced, ConvolutionKind::Full}) {
    const std::vector<WeightedSegment> s = detail::convolution_segments(p, q, kind);
    ASSERT_EQ(s.size(), 8u);
    for (const WeightedSegment& w : s) EXPECT_EQ(w.weight, 1);
    EXPECT_EQ(weights(s).size(), 8u) << "no segment twice";
  }
}

TEST(ConvolutionSegments, FullAddsReflexSegmentsWithNegativeWeight) {
  // An L (one reflex vertex) and a triangle: the reduced convolution is the full one without the
  // reflex vertex's segments, which all have weight -1.
  const PolygonSet l = set_of({{{0, 0}, {4, 0}, {4, 2}, {2, 2}, {2, 4}, {0, 4}}});
  const PolygonSet t = set_of({{{0, 0}, {3, 1}, {1, 3}}});
  const std::vector<WeightedSegment> full = detail::convolution_segments(l, t, ConvolutionKind::Full);
  const std::vector<WeightedSegment> reduced = detail::convolution_segments(l, t, ConvolutionKind::Reduced);
  std::size_t negative = 0;
  for (const WeightedSegment& w : full) negative += w.weight < 0 ? 1 : 0;
  EXPECT_GT(negative, 0u);
  EXPECT_EQ(full.size(), reduced.size() + negative);
  for (const WeightedSegment& w : reduced) EXPECT_EQ(w.weight, 1);
  // Every reflex segment starts at the reflex vertex (2, 2) plus a vertex of the triangle.
  for (const WeightedSegment& w : full) {
    if (w.weight > 0) continue;
    const Point a = w.source.to_point();
    EXPECT_TRUE((a == Point{2, 2} || a == Point{5, 3} || a == Point{3, 5})) << w.source.to_string();
  }
  // The full convolution's cycles close: every point has as much weight in as out.
  std::map<std::string, int> balance;
  for (const WeightedSegment& w : full) {
    balance[w.source.to_string()] -= w.weight;
    balance[w.target.to_string()] += w.weight;
  }
  for (const auto& [point, b] : balance) EXPECT_EQ(b, 0) << point;
}

TEST(CollisionTest, TouchingCountsAndHolesDoNot) {
  // P: a frame [0, 10]^2 minus (2, 8)^2; Q: the unit square. z - Q = [z - 1, z]^2.
  const PolygonSet p = set_of({square(0, 0, 10), square(2, 2, 6)});
  const PolygonSet q = set_of({square(0, 0, 1)});
  detail::CollisionTest test(p, q);
  EXPECT_FALSE(test.meets(RatPoint(mpq_class(5), mpq_class(5))));        // inside the hole
  EXPECT_TRUE(test.meets(RatPoint(mpq_class(3), mpq_class(5))));         // touches the hole's wall x = 2
  EXPECT_FALSE(test.meets(RatPoint(mpq_class(31, 10), mpq_class(5))));   // a tenth away from it
  EXPECT_TRUE(test.meets(RatPoint(mpq_class(1, 2), mpq_class(1, 2))));   // overlaps the frame
  EXPECT_FALSE(test.meets(RatPoint(mpq_class(-1, 3), mpq_class(5))));    // outside, west
  EXPECT_TRUE(test.meets(RatPoint(mpq_class(0), mpq_class(11))));        // touches the corner (0, 10)
  // z - Q around P entirely: Q much larger than P.
  detail::CollisionTest around(set_of({square(4, 4, 1)}), set_of({square(0, 0, 100)}));
  EXPECT_TRUE(around.meets(RatPoint(mpq_class(50), mpq_class(50))));
}

SumResult sum(const PolygonSet& p, const PolygonSet& q, SumMethod m = SumMethod::Auto) {
  SumOptions o;
  o.method = m;
  return minkowski_sum(p, q, o).take();
}

PolygonSet read(const std::string& spec) {
  const ParsedInput in = parse_polygon_file(std::string(MSUM_TEST_DATA) + "/cgal/" + spec).take();
  const GridMapping grid = choose_grid({&in}, {}).take();
  return to_polygon_set(in, grid).take();
}

TEST(AutoMethod, TwoConvexPolygonsAreOneConvexSum) {
  const SumResult r = sum(set_of({square(0, 0, 3)}), set_of({{{0, 0}, {2, 1}, {1, 2}}}));
  EXPECT_EQ(r.stats.method_run, SumMethod::Decomposition);
  EXPECT_EQ(r.stats.decomposition_p_run, DecompositionMethod::None);
  EXPECT_EQ(r.stats.convex_sums, 1u);
  EXPECT_EQ(r.polygons, sum(set_of({square(0, 0, 3)}), set_of({{{0, 0}, {2, 1}, {1, 2}}}),
                            SumMethod::ReducedConvolution).polygons);
}

TEST(AutoMethod, EverydayPairsTakeTheReducedConvolution) {
  const SumResult r = sum(read("bench/chain.dat:1"), read("bench/chain.dat:2"));
  EXPECT_EQ(r.stats.method_run, SumMethod::ReducedConvolution);
  EXPECT_GT(r.stats.input_segments, 0u);
  EXPECT_EQ(r.stats.pieces_p, 0u);
}

TEST(AutoMethod, DenseConvolutionsTakeTheDecomposition) {
  // star_100 + star_100: 3252 reduced segments whose arrangement has 58709 vertices.
  const PolygonSet p = read("test/star_100_1.dat"), q = read("test/star_100_2.dat");
  const SumResult r = sum(p, q);
  EXPECT_EQ(r.stats.method_run, SumMethod::Decomposition);
  EXPECT_EQ(r.stats.decomposition_p_run, DecompositionMethod::SmallSideAngleBisector);
  EXPECT_GT(r.stats.auto_cost_convolution, r.stats.auto_cost_decomposition);
}

TEST(AutoMethod, AnExplicitMethodIsRunAsAsked) {
  const PolygonSet p = read("bench/knife.dat:1"), q = read("bench/knife.dat:2");
  for (SumMethod m : {SumMethod::ReducedConvolution, SumMethod::FullConvolution, SumMethod::Decomposition}) {
    const SumResult r = sum(p, q, m);
    EXPECT_EQ(r.stats.method_run, m);
    EXPECT_EQ(r.stats.auto_cost_convolution, 0);
  }
}

// Regression (fuzz corpus pwh1+deg_square): with the tight set asked for, the full convolution
// summed the unfilled inputs, and its winding number is zero where z - Q encloses P's hole.
TEST(FullConvolution, HoleCoveredByQWithTheTightSet) {
  const PolygonSet frame = set_of({square(0, 0, 100), square(30, 30, 40)});
  const PolygonSet big = set_of({square(0, 0, 100)});
  SumOptions o;
  o.method = SumMethod::FullConvolution;
  o.tight_set = true;
  const SumResult full = minkowski_sum(frame, big, o).take();
  o.method = SumMethod::Decomposition;
  const SumResult reference = minkowski_sum(frame, big, o).take();
  EXPECT_EQ(full.polygons, reference.polygons);
  ASSERT_EQ(full.polygons.size(), 1u);
  EXPECT_TRUE(full.polygons[0].holes.empty());
  EXPECT_EQ(full.tight, reference.tight);
}

}  // namespace
}  // namespace msum
