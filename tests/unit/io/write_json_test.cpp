// SPDX-License-Identifier: Apache-2.0
// Unit tests of the exact JSON writers (sum polygons with statistics, decomposition pieces).
#include <gtest/gtest.h>

#include "msum/io.hpp"

namespace msum {
namespace {

RatPoint rp(long x, long y) { return RatPoint(Point{x, y}); }

TEST(WriteJson, ExactStringsAndArea) {
  RatPolygonWithHoles a;
  a.outer = {rp(0, 0), rp(4, 0), rp(4, 4), rp(0, 4)};
  a.holes = {{rp(1, 1), rp(1, 3), RatPoint(mpq_class(7, 2), mpq_class(3)), rp(3, 1)}};
  EXPECT_EQ(write_json({a}),
            "{\n"
            "  \"polygons\": [\n"
            "    {\"outer\":[[\"0\",\"0\"],[\"4\",\"0\"],[\"4\",\"4\"],[\"0\",\"4\"]],"
            "\"holes\":[[[\"1\",\"1\"],[\"1\",\"3\"],[\"7/2\",\"3\"],[\"3\",\"1\"]]]}\n"
            "  ],\n"
            "  \"area\": \"23/2\"\n"
            "}\n");
}

TEST(WriteJson, EmptySetWithStatsListsEveryField) {
  SumStats s;
  s.pieces_p = 2;
  s.pieces_q = 1;
  s.convex_sums = 2;
  s.input_segments = 8;
  s.arrangement_vertices = 8;
  s.arrangement_edges = 9;
  s.arrangement_faces = 3;
  s.union_merges = 5;
  s.holes_filled = 1;
  s.collision_tests = 7;
  s.output_vertices = 6;
  s.holes = 0;
  s.ms_decompose = 0.5;
  s.ms_convex_sums = 0.25;
  s.ms_union = 1;
  s.predicates_filtered = 100;
  s.predicates_exact = 3;
  s.constructions = 4;
  EXPECT_EQ(write_json({}, &s),
            "{\n"
            "  \"polygons\": [],\n"
            "  \"area\": \"0\",\n"
            "  \"stats\": {\n"
            "    \"path\": \"grid\",\n"
            "    \"method_run\": \"decomposition\",\n"
            "    \"decomposition_p_run\": \"none\",\n"
            "    \"decomposition_q_run\": \"none\",\n"
            "    \"pieces_p\": 2,\n"
            "    \"pieces_q\": 1,\n"
            "    \"convex_sums\": 2,\n"
            "    \"input_segments\": 8,\n"
            "    \"arrangement_vertices\": 8,\n"
            "    \"arrangement_edges\": 9,\n"
            "    \"arrangement_faces\": 3,\n"
            "    \"union_merges\": 5,\n"
            "    \"holes_filled\": 1,\n"
            "    \"collision_tests\": 7,\n"
            "    \"auto_cost_convolution\": 0,\n"
            "    \"auto_cost_decomposition\": 0,\n"
            "    \"output_vertices\": 6,\n"
            "    \"holes\": 0,\n"
            "    \"ms_decompose\": 0.5,\n"
            "    \"ms_convex_sums\": 0.25,\n"
            "    \"ms_union\": 1,\n"
            "    \"ms_tight\": 0,\n"
            "    \"predicates_filtered\": 100,\n"
            "    \"predicates_exact\": 3,\n"
            "    \"constructions\": 4\n"
            "  }\n"
            "}\n");
}

TEST(WritePiecesJson, PiecesAndMetrics) {
  std::vector<ConvexPiece> pieces = {{rp(0, 0), rp(1, 0), rp(0, 1)}, {rp(1, 0), rp(1, 1), rp(0, 1)}};
  DecompositionMetrics m;
  m.pieces = 2;
  m.chords = 1;
  m.max_piece_size = 3;
  m.degree_squares = 36;
  m.max_degree = 3;
  m.chord_length = 2.5;
  m.milliseconds = 0.125;
  EXPECT_EQ(write_pieces_json(pieces, &m),
            "{\n"
            "  \"pieces\": [\n"
            "    [[\"0\",\"0\"],[\"1\",\"0\"],[\"0\",\"1\"]],\n"
            "    [[\"1\",\"0\"],[\"1\",\"1\"],[\"0\",\"1\"]]\n"
            "  ],\n"
            "  \"metrics\": {\n"
            "    \"pieces\": 2,\n"
            "    \"reflex_vertices\": 0,\n"
            "    \"steiner_points\": 0,\n"
            "    \"chords\": 1,\n"
            "    \"max_piece_size\": 3,\n"
            "    \"degree_squares\": 36,\n"
            "    \"max_degree\": 3,\n"
            "    \"chord_length\": 2.5,\n"
            "    \"milliseconds\": 0.125\n"
            "  }\n"
            "}\n");
}

}  // namespace
}  // namespace msum

namespace msum {
namespace {

TEST(WriteJson, TightSetWithExactCoordinates) {
  TightSet t;
  t.points.push_back(RatPoint(mpq_class(7, 2), mpq_class(-3)));
  t.segments.emplace_back(RatPoint(Point{0, 0}), RatPoint(mpq_class(1, 3), mpq_class(2)));
  EXPECT_EQ(write_json({}, nullptr, &t),
            "{\n"
            "  \"polygons\": [],\n"
            "  \"area\": \"0\",\n"
            "  \"tight\": {\"points\": [[\"7/2\",\"-3\"]], \"segments\": [[[\"0\",\"0\"],[\"1/3\",\"2\"]]]}\n"
            "}\n");
}

}  // namespace
}  // namespace msum
