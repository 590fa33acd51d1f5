// SPDX-License-Identifier: Apache-2.0
// Polygon::from_ring: validation of one ring into typed errors, then counter-clockwise orientation.
//
// Checks, in order: empty, coordinate range, fewer than three distinct vertices, zero-length
// edge, repeated vertex, all vertices collinear, self-intersection. The last one sweeps the
// edges sorted by min x (ring_geometry_internal.hpp) and decides each candidate pair exactly
// with grid orientations, so a ring of thousands of vertices takes milliseconds. The checks are
// templates over the point type: validate_rat_ring runs the same ones on exact rational rings
// (the slow path, polygon.hpp), with kernel predicates and conservative double boxes.
#include <algorithm>
#include <numeric>
#include <optional>

#include "polygon/ring_geometry_internal.hpp"

namespace msum {

namespace {

using detail::edge_text;
using detail::point_text;

constexpr std::size_t kNoVertex = static_cast<std::size_t>(-1);

Error ring_error(ErrorCode code, std::string message, std::size_t vertex) {
  Error e;
  e.code = code;
  e.message = std::move(message);
  e.vertex = vertex == kNoVertex ? -1 : static_cast<int>(vertex);
  return e;
}

std::optional<Error> check_range(const Ring& ring) {
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const Point& p = ring[i];
    if (!in_exact_range(p.x) || !in_exact_range(p.y)) {
      return ring_error(ErrorCode::OutOfRange,
                        "coordinate of " + point_text(p) + " outside the exact range [-" +
                            std::to_string(kMaxAbsCoord) + ", " + std::to_string(kMaxAbsCoord) + "]",
                        i);
    }
  }
  return std::nullopt;
}

template <class P>
std::optional<Error> check_duplicates(const std::vector<P>& ring) {
  const std::size_t n = ring.size();
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t i, std::size_t j) { return detail::point_less(ring[i], ring[j]); });
  std::size_t distinct = n == 0 ? 0 : 1;
  for (std::size_t k = 1; k < n; ++k) distinct += !(ring[order[k]] == ring[order[k - 1]]);
  if (distinct < 3) {
    return ring_error(ErrorCode::TooFewVertices,
                      "ring has " + std::to_string(distinct) + (distinct == 1 ? " distinct vertex" : " distinct vertices") +
                          "; a polygon needs at least 3",
                      kNoVertex);
  }
  for (std::size_t i = 0; i < n; ++i) {
    std::size_t j = (i + 1) % n;
    if (ring[i] == ring[j]) {
      std::size_t lo = std::min(i, j), hi = std::max(i, j);
      return ring_error(ErrorCode::ZeroLengthEdge,
                        "zero-length edge " + edge_text(i, n) + ": vertices " + std::to_string(lo) + " and " +
                            std::to_string(hi) + " are both " + point_text(ring[i]),
                        hi);
    }
  }
  // The first repetition met when walking the ring: the smallest index equal to an earlier one.
  std::size_t best_first = n, best_second = n;
  for (std::size_t k = 1; k < n; ++k) {
    if (ring[order[k]] == ring[order[k - 1]] && order[k] < best_second) {
      std::size_t g = k;  // the first index of this group is the earliest occurrence
      while (g > 0 && ring[order[g - 1]] == ring[order[k]]) --g;
      best_first = order[g];
      best_second = order[k];
    }
  }
  if (best_second < n) {
    std::string message = "vertex " + std::to_string(best_second) + " repeats vertex " + std::to_string(best_first) +
                          " " + point_text(ring[best_second]);
    // Two apart (cyclically): the vertex between them is the tip of a zero-width spike.
    std::size_t tip = n;
    if (best_second - best_first == 2) tip = best_first + 1;
    if (best_first + n - best_second == 2) tip = (best_second + 1) % n;
    if (tip < n) {
      message += ": vertex " + std::to_string(tip) + " " + point_text(ring[tip]) +
                 " is the tip of a zero-width spike (the ring goes out to it and straight back)";
    }
    return ring_error(ErrorCode::RepeatedVertex, message, best_second);
  }
  return std::nullopt;
}

template <class P>
std::optional<Error> check_collinear(const std::vector<P>& ring) {
  for (std::size_t i = 2; i < ring.size(); ++i) {
    if (orientation(ring[0], ring[1], ring[i]) != Sign::Zero) return std::nullopt;
  }
  return ring_error(ErrorCode::ZeroArea, "all " + std::to_string(ring.size()) + " vertices are collinear: zero area",
                    kNoVertex);
}

template <class P>
std::optional<Error> check_simple(const std::vector<P>& ring) {
  const std::size_t n = ring.size();
  std::vector<decltype(detail::make_sweep_edge(0, 0, ring[0], ring[0]))> edges;
  edges.reserve(n);
  for (std::size_t i = 0; i < n; ++i) edges.push_back(detail::make_sweep_edge(0, i, ring[i], ring[(i + 1) % n]));
  std::optional<Error> found;
  detail::sweep_edge_pairs(edges, [&](const auto& e, const auto& f) {
    std::size_t i = std::min(e.index, f.index), j = std::max(e.index, f.index);
    bool adjacent = j == i + 1 || (i == 0 && j == n - 1);
    const auto m = detail::meet(e.a, e.b, f.a, f.b);
    if (m.kind == detail::Meet::Disjoint) return true;
    if (adjacent && m.kind != detail::Meet::Overlap) return true;  // they share their common vertex
    std::string ei = edge_text(i, n), ej = edge_text(j, n);
    switch (m.kind) {
      case detail::Meet::Cross:
        found = ring_error(ErrorCode::SelfIntersection, "edge " + ei + " crosses edge " + ej, i);
        break;
      case detail::Meet::Overlap:
        found = ring_error(ErrorCode::SelfIntersection,
                           adjacent ? "edge " + ej + " folds back onto edge " + ei + " (they overlap)"
                                    : "edge " + ei + " overlaps edge " + ej,
                           adjacent ? (i == 0 && j == n - 1 ? 0 : j) : i);
        break;
      default: {
        // A vertex of one edge lies on the other edge (T-junction): name that vertex.
        std::size_t v = ring[i] == m.at ? i : ring[(i + 1) % n] == m.at ? (i + 1) % n : ring[j] == m.at ? j : (j + 1) % n;
        std::size_t on = (v == i || v == (i + 1) % n) ? j : i;
        std::size_t other = on == j ? i : j;
        found = ring_error(ErrorCode::SelfIntersection,
                           "edge " + edge_text(other, n) + " touches edge " + edge_text(on, n) + ": vertex " +
                               std::to_string(v) + " " + point_text(m.at) + " lies on edge " + edge_text(on, n),
                           v);
        break;
      }
    }
    return false;
  });
  return found;
}

// The checks after the range check, common to grid and rational rings.
template <class P>
std::optional<Error> check_ring(const std::vector<P>& ring) {
  if (auto e = check_duplicates(ring)) return e;
  if (auto e = check_collinear(ring)) return e;
  return check_simple(ring);
}

Error empty_ring_error() {
  return ring_error(ErrorCode::EmptyRing, "ring has no vertices (an unbounded polygon is not supported)", kNoVertex);
}

}  // namespace

namespace detail {

Result<RatRing> validate_rat_ring(RatRing ring) {
  if (ring.empty()) return empty_ring_error();
  if (auto e = check_ring(ring)) return *e;
  if (!msum::is_counter_clockwise(ring)) {
    std::reverse(ring.begin(), ring.end());
    std::rotate(ring.begin(), ring.end() - 1, ring.end());  // keep vertex 0 first
  }
  return ring;
}

}  // namespace detail

Result<Polygon> Polygon::from_ring(Ring ring) {
  if (ring.empty()) return empty_ring_error();
  if (auto e = check_range(ring)) return *e;
  if (auto e = check_duplicates(ring)) return *e;
  if (auto e = check_collinear(ring)) return *e;
  if (auto e = check_simple(ring)) return *e;
  if (!msum::is_counter_clockwise(ring)) {  // simple now: one predicate at the smallest vertex decides
    std::reverse(ring.begin(), ring.end());
    std::rotate(ring.begin(), ring.end() - 1, ring.end());  // keep vertex 0 first
  }
  return Polygon(std::move(ring));
}

}  // namespace msum
