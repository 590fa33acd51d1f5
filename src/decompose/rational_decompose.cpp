// SPDX-License-Identifier: Apache-2.0
// decompose_rational: the slab decomposition (paper Section 3.3) of polygons that no grid holds.
//
// rational_slab cuts along horizontal chords; a chord direction d = (dx, dy) is reduced to that
// case by the similarity M(x, y) = (dx x + dy y, dx y - dy x), which maps d to (|d|^2, 0), keeps
// orientation (det M = |d|^2 > 0) and maps convex pieces to convex pieces, so the slab pieces of
// M(P) mapped back by M^-1(u, v) = (dx u - dy v, dy u + dx v) / |d|^2 are the slab pieces of P
// in direction d. Every coordinate stays an exact rational.
#include <algorithm>
#include <chrono>
#include <string>

#include "decompose/decompose_internal.hpp"
#include "decompose/finish.hpp"
#include "decompose/rational_slab.hpp"
#include "msum/decompose.hpp"
#include "msum/error.hpp"
#include "msum/kernel_metrics.hpp"

namespace msum {

namespace {

struct Similarity {
  mpq_class dx, dy, norm;  // norm = dx^2 + dy^2
  explicit Similarity(const Point& d)
      : dx(mpz_class(std::to_string(d.x))), dy(mpz_class(std::to_string(d.y))), norm(dx * dx + dy * dy) {}
  RatPoint forward(const RatPoint& p) const {
    const mpq_class x = p.x(), y = p.y();
    return {dx * x + dy * y, dx * y - dy * x};
  }
  RatPoint backward(const RatPoint& p) const {
    const mpq_class u = p.x(), v = p.y();
    return {(dx * u - dy * v) / norm, (dy * u + dx * v) / norm};
  }
  RatRing forward(const RatRing& ring) const {
    RatRing out;
    out.reserve(ring.size());
    for (const RatPoint& p : ring) out.push_back(forward(p));
    return out;
  }
};

bool horizontal(const Point& d) { return d.y == 0 && d.x > 0; }

}  // namespace

Result<Decomposition> decompose_rational(const RatPolygonSet& set, const DecompositionOptions& options) {
  if (options.method != DecompositionMethod::Slab) {
    return decompose_detail::make_error(
        ErrorCode::OutOfRange, "the coordinates fit no integer grid, and the " + std::string(to_string(options.method)) +
                                   " decomposition runs on a grid only; --method slab decomposes them exactly on the "
                                   "rational path");
  }
  if (options.direction.x == 0 && options.direction.y == 0) {
    return decompose_detail::make_error(ErrorCode::Unsupported, "the slab direction must be a non-zero vector");
  }
  const auto t0 = std::chrono::steady_clock::now();
  const Similarity m(options.direction);
  const bool identity = horizontal(options.direction) && options.direction.x == 1;
  Decomposition out;
  DecompositionMetrics& metrics = out.metrics;
  double piece_perimeters = 0, boundary = 0;
  std::vector<RatPoint> input_vertices;
  for (const RatPolygonWithHoles& polygon : set) {
    RatPolygonWithHoles turned = polygon;
    if (!identity) {
      turned.outer = m.forward(polygon.outer);
      for (RatRing& h : turned.holes) h = m.forward(h);
    }
    std::vector<ConvexPiece> pieces = decompose_detail::rational_slab(turned);
    metrics.chords += pieces.size() + polygon.holes.size() - 1;  // Euler: pieces = chords - holes + 1
    metrics.reflex_vertices += decompose_detail::reflex_count(polygon.outer);
    boundary += decompose_detail::ring_perimeter(polygon.outer);
    input_vertices.insert(input_vertices.end(), polygon.outer.begin(), polygon.outer.end());
    for (const RatRing& h : polygon.holes) {
      metrics.reflex_vertices += decompose_detail::reflex_count(h);
      boundary += decompose_detail::ring_perimeter(h);
      input_vertices.insert(input_vertices.end(), h.begin(), h.end());
    }
    for (ConvexPiece& piece : pieces) {
      if (!identity) {
        for (RatPoint& p : piece) p = m.backward(p);
      }
      piece_perimeters += decompose_detail::ring_perimeter(piece);
      metrics.max_piece_size = std::max(metrics.max_piece_size, piece.size());
      out.pieces.push_back(std::move(piece));
    }
  }
  std::sort(input_vertices.begin(), input_vertices.end(), RatPointLess{});
  std::vector<RatPoint> steiner;
  for (const ConvexPiece& piece : out.pieces) {
    for (const RatPoint& p : piece) {
      if (!std::binary_search(input_vertices.begin(), input_vertices.end(), p, RatPointLess{})) steiner.push_back(p);
    }
  }
  std::sort(steiner.begin(), steiner.end(), RatPointLess{});
  metrics.steiner_points = static_cast<std::size_t>(
      std::unique(steiner.begin(), steiner.end(), [](const RatPoint& a, const RatPoint& b) { return compare_xy(a, b) == Sign::Zero; }) -
      steiner.begin());
  metrics.pieces = out.pieces.size();
  metrics.chord_length = std::max(0.0, (piece_perimeters - boundary) / 2);  // each chord bounds two pieces
  metrics.milliseconds = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace msum
