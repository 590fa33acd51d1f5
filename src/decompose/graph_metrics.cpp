// SPDX-License-Identifier: Apache-2.0
// Metrics of the decomposition graph (vertex degrees, chord length) read off the pieces.
//
// The graph's vertices are the input vertices and the piece vertices; its edges are the input
// boundary edges and the piece edges, each split at every graph vertex strictly inside it, with
// duplicates merged. Pieces have their collinear vertices removed, so a piece edge may pass
// through vertices (a boundary vertex of 180 degrees, the end of a neighbour's chord): the split
// puts them back. Candidates for a split are the vertices lexicographically between the edge's
// ends (lexicographic order is monotone along a segment), each tested exactly. O(E log V) plus
// the candidates tested. The chord length is (sum of piece perimeters - boundary perimeter) / 2,
// in doubles: for display only, nothing is decided by it.
#include <algorithm>
#include <cmath>
#include <map>

#include "decompose/decompose_internal.hpp"

namespace msum::decompose_detail {

namespace {

double length(const RatPoint& a, const RatPoint& b) { return std::hypot(a.fx() - b.fx(), a.fy() - b.fy()); }

}  // namespace

double ring_perimeter(const RatRing& ring) {
  double total = 0;
  for (std::size_t i = 0; i < ring.size(); ++i) total += length(ring[i], ring[(i + 1) % ring.size()]);
  return total;
}

void add_graph_metrics(const PolygonWithHoles& polygon, const std::vector<RatRing>& pieces, DecompositionMetrics& metrics) {
  std::vector<RatRing> boundary;
  auto as_rat = [](const Ring& ring) {
    RatRing r;
    for (const Point& p : ring) r.emplace_back(p);
    return r;
  };
  boundary.push_back(as_rat(polygon.outer().vertices()));
  for (const Polygon& hole : polygon.holes()) boundary.push_back(as_rat(hole.vertices()));

  const std::vector<RatRing>* const both[] = {&boundary, &pieces};
  std::vector<RatPoint> vertices;
  for (const std::vector<RatRing>* rings : both) {
    for (const RatRing& ring : *rings) vertices.insert(vertices.end(), ring.begin(), ring.end());
  }
  std::sort(vertices.begin(), vertices.end(), RatPointLess());
  vertices.erase(std::unique(vertices.begin(), vertices.end()), vertices.end());
  auto id = [&](const RatPoint& p) {
    auto it = std::lower_bound(vertices.begin(), vertices.end(), p, RatPointLess());
    MSUM_CHECK(it != vertices.end() && *it == p);
    return static_cast<std::size_t>(it - vertices.begin());
  };

  std::vector<std::pair<std::size_t, std::size_t>> edges;
  for (const std::vector<RatRing>* rings : both) {
    for (const RatRing& ring : *rings) {
      for (std::size_t i = 0; i < ring.size(); ++i) {
        const RatPoint& a = ring[i];
        const RatPoint& b = ring[(i + 1) % ring.size()];
        std::size_t lo = id(a), hi = id(b);
        if (lo > hi) std::swap(lo, hi);
        std::size_t last = lo;
        for (std::size_t k = lo + 1; k < hi; ++k) {
          if (in_segment_interior(vertices[k], a, b)) {
            edges.emplace_back(last, k);
            last = k;
          }
        }
        edges.emplace_back(last, hi);
      }
    }
  }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  std::vector<std::size_t> degree(vertices.size(), 0);
  for (const auto& [a, b] : edges) {
    ++degree[a];
    ++degree[b];
  }
  metrics.degree_squares = 0;
  metrics.max_degree = 0;
  for (std::size_t d : degree) {
    metrics.degree_squares += d * d;
    metrics.max_degree = std::max(metrics.max_degree, d);
  }

  double pieces_perimeter = 0, boundary_perimeter = 0;
  for (const RatRing& piece : pieces) pieces_perimeter += ring_perimeter(piece);
  for (const RatRing& ring : boundary) boundary_perimeter += ring_perimeter(ring);
  metrics.chord_length = std::max(0.0, (pieces_perimeter - boundary_perimeter) / 2);
}

}  // namespace msum::decompose_detail
