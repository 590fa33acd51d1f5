// SPDX-License-Identifier: Apache-2.0
// Decomposition entry points: method names, dispatch, the convex shortcut, checks and metrics.
#include <array>
#include <chrono>
#include <set>
#include <string>

#include "decompose/decompose_internal.hpp"

namespace msum {

namespace {

using decompose_detail::MethodOutput;

constexpr std::array<std::pair<DecompositionMethod, std::string_view>, 3> kNames{{
    {DecompositionMethod::GreedyConvex, "greedy-convex"},
    {DecompositionMethod::Slab, "slab"},
    {DecompositionMethod::AngleBisector, "angle-bisector"},
}};

Error make_error(ErrorCode code, std::string message) {
  Error e;
  e.code = code;
  e.message = std::move(message);
  return e;
}

std::size_t count_reflex(const Ring& ring) {
  const std::size_t n = ring.size();
  std::size_t r = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (orientation(ring[(i + n - 1) % n], ring[i], ring[(i + 1) % n]) == Sign::Negative) ++r;
  }
  return r;
}

// Piece vertices that are not input vertices, counted once each.
std::size_t count_steiner(const PolygonWithHoles& polygon, const std::vector<ConvexPiece>& pieces) {
  std::set<Point> input(polygon.outer().vertices().begin(), polygon.outer().vertices().end());
  for (const Polygon& hole : polygon.holes()) input.insert(hole.vertices().begin(), hole.vertices().end());
  std::set<RatPoint, RatPointLess> steiner;
  for (const ConvexPiece& piece : pieces) {
    for (const RatPoint& p : piece) {
      if (!p.is_integer() || input.count(p.to_point()) == 0) steiner.insert(p);
    }
  }
  return steiner.size();
}

}  // namespace

std::string_view to_string(DecompositionMethod method) {
  for (const auto& [m, name] : kNames) {
    if (m == method) return name;
  }
  throw InternalError("unknown DecompositionMethod");
}

Result<DecompositionMethod> parse_decomposition_method(std::string_view name) {
  for (const auto& [m, n] : kNames) {
    if (n == name) return m;
  }
  return make_error(ErrorCode::Unsupported, "unknown decomposition method '" + std::string(name) +
                                           "' (known: greedy-convex, slab, angle-bisector)");
}

std::vector<DecompositionMethod> all_decomposition_methods() {
  std::vector<DecompositionMethod> all;
  for (const auto& entry : kNames) all.push_back(entry.first);
  return all;
}

Result<Decomposition> decompose(const PolygonWithHoles& polygon, const DecompositionOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  Decomposition result;
  DecompositionMetrics& metrics = result.metrics;
  metrics.reflex_vertices = count_reflex(polygon.outer().vertices());
  for (const Polygon& hole : polygon.holes()) metrics.reflex_vertices += count_reflex(hole.vertices());

  if (options.method == DecompositionMethod::GreedyConvex && polygon.has_holes()) {
    return make_error(ErrorCode::Unsupported, "greedy-convex takes polygons without holes; use slab or angle-bisector");
  }
  if (options.method == DecompositionMethod::Slab) {
    const Point& d = options.direction;
    if (d.x == 0 && d.y == 0) return make_error(ErrorCode::Unsupported, "the slab direction must be a non-zero vector");
    if (!in_exact_range(d.x) || !in_exact_range(d.y)) {
      return make_error(ErrorCode::OutOfRange, "the slab direction's coordinates must lie within +-(2^31 - 1)");
    }
  }

  if (!polygon.has_holes() && metrics.reflex_vertices == 0) {
    // Convex already: the polygon itself is the only piece.
    RatRing ring;
    for (const Point& p : polygon.outer().vertices()) ring.emplace_back(p);
    result.pieces.push_back(without_straight_vertices(ring));
  } else {
    MethodOutput out;
    switch (options.method) {
      case DecompositionMethod::GreedyConvex:
        out = decompose_detail::greedy_convex(polygon.outer().vertices());
        break;
      case DecompositionMethod::Slab:
        out = decompose_detail::slab(polygon, options.direction);
        break;
      case DecompositionMethod::AngleBisector:
        out = decompose_detail::angle_bisector(polygon);
        break;
    }
    result.pieces = std::move(out.pieces);
    metrics.chords = out.chords;
  }
  decompose_detail::check_pieces(polygon, result.pieces);

  metrics.pieces = result.pieces.size();
  metrics.steiner_points = count_steiner(polygon, result.pieces);
  for (const ConvexPiece& piece : result.pieces) metrics.max_piece_size = std::max(metrics.max_piece_size, piece.size());
  metrics.milliseconds =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return result;
}

Result<Decomposition> decompose(const PolygonSet& set, const DecompositionOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  Decomposition total;
  for (std::size_t i = 0; i < set.polygons().size(); ++i) {
    Result<Decomposition> part = decompose(set.polygons()[i], options);
    if (!part.ok()) {
      Error e = part.error();
      e.polygon = static_cast<int>(i);
      return e;
    }
    Decomposition& d = part.value();
    total.pieces.insert(total.pieces.end(), std::make_move_iterator(d.pieces.begin()),
                        std::make_move_iterator(d.pieces.end()));
    total.metrics.pieces += d.metrics.pieces;
    total.metrics.reflex_vertices += d.metrics.reflex_vertices;
    total.metrics.steiner_points += d.metrics.steiner_points;
    total.metrics.chords += d.metrics.chords;
    total.metrics.max_piece_size = std::max(total.metrics.max_piece_size, d.metrics.max_piece_size);
  }
  total.metrics.milliseconds =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return total;
}

}  // namespace msum
