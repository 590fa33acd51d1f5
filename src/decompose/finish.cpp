// SPDX-License-Identifier: Apache-2.0
// Checks and metrics of every decomposition: decompose() and the mixed decompositions.
//
// Step by step: check_pieces, the reflex count of the input rings, Steiner points (piece vertices that are not input vertices),
// add_graph_metrics and the largest piece. O(n log n + pieces' vertices) plus the graph metrics.
// Predicates: grid orientations (kernel) and exact rational point comparisons.
#include "decompose/finish.hpp"

#include <algorithm>
#include <iterator>
#include <set>

#include "decompose/decompose_internal.hpp"

namespace msum::decompose_detail {

namespace {

std::size_t steiner_count(const PolygonWithHoles& polygon, const std::vector<RatRing>& pieces) {
  std::set<Point> input(polygon.outer().vertices().begin(), polygon.outer().vertices().end());
  for (const Polygon& hole : polygon.holes()) input.insert(hole.vertices().begin(), hole.vertices().end());
  std::set<RatPoint, RatPointLess> steiner;
  for (const RatRing& piece : pieces) {
    for (const RatPoint& p : piece) {
      if (!p.is_integer() || input.count(p.to_point()) == 0) steiner.insert(p);
    }
  }
  return steiner.size();
}

}  // namespace

std::size_t reflex_vertex_count(const PolygonWithHoles& polygon) {
  std::size_t r = reflex_count(polygon.outer().vertices());
  for (const Polygon& hole : polygon.holes()) r += reflex_count(hole.vertices());
  return r;
}

bool takes_convex_shortcut(const PolygonWithHoles& polygon) {
  return !polygon.has_holes() && reflex_count(polygon.outer().vertices()) == 0;
}

RatRing convex_shortcut_piece(const PolygonWithHoles& polygon) {
  return without_straight_vertices(to_rat_ring(polygon.outer().vertices()));
}

Decomposition convex_shortcut_decomposition(const PolygonWithHoles& polygon) {
  // The polygon is its own piece: nothing to check, and the graph is its ring (every vertex,
  // straight ones included, of degree 2).
  Decomposition result;
  result.pieces.push_back(convex_shortcut_piece(polygon));
  DecompositionMetrics& m = result.metrics;
  m.pieces = 1;
  m.max_piece_size = result.pieces[0].size();
  m.degree_squares = 4 * polygon.outer().size();
  m.max_degree = 2;
  return result;
}

Decomposition finish_decomposition(const PolygonWithHoles& polygon, std::vector<RatRing> pieces, std::size_t chords) {
  Decomposition result;
  result.pieces = std::move(pieces);
  check_pieces(polygon, result.pieces);
  DecompositionMetrics& m = result.metrics;
  m.reflex_vertices = reflex_vertex_count(polygon);
  m.chords = chords;
  m.pieces = result.pieces.size();
  m.steiner_points = steiner_count(polygon, result.pieces);
  add_graph_metrics(polygon, result.pieces, m);
  for (const RatRing& piece : result.pieces) m.max_piece_size = std::max(m.max_piece_size, piece.size());
  return result;
}

void add_component(Decomposition& total, Decomposition&& part) {
  total.pieces.insert(total.pieces.end(), std::make_move_iterator(part.pieces.begin()),
                      std::make_move_iterator(part.pieces.end()));
  DecompositionMetrics& t = total.metrics;
  const DecompositionMetrics& d = part.metrics;
  t.pieces += d.pieces;
  t.reflex_vertices += d.reflex_vertices;
  t.steiner_points += d.steiner_points;
  t.chords += d.chords;
  t.max_piece_size = std::max(t.max_piece_size, d.max_piece_size);
  t.degree_squares += d.degree_squares;
  t.max_degree = std::max(t.max_degree, d.max_degree);
  t.chord_length += d.chord_length;
}

}  // namespace msum::decompose_detail
