// SPDX-License-Identifier: Apache-2.0
// Decomposition entry points: method names, dispatch, the convex shortcut, checks and metrics.
#include <array>
#include <chrono>
#include <set>
#include <string>

#include "decompose/decompose_internal.hpp"
#include "decompose/finish.hpp"
#include "decompose/monotone.hpp"

namespace msum {

namespace {

using decompose_detail::MethodOutput;

struct MethodInfo {
  DecompositionMethod method;
  std::string_view name;
  bool vertex_only;
};

constexpr std::array<MethodInfo, 18> kMethods{{
    {DecompositionMethod::NaiveTriangulation, "naive-triangulation", true},
    {DecompositionMethod::MinMaxDegreeTriangulation, "min-max-degree-triangulation", true},
    {DecompositionMethod::MinDegreeSquaresTriangulation, "min-degree-squares-triangulation", true},
    {DecompositionMethod::GreedyConvex, "greedy-convex", true},
    {DecompositionMethod::HertelMehlhorn, "hertel-mehlhorn", true},
    {DecompositionMethod::MinConvex, "min-convex", true},
    {DecompositionMethod::MinDegreeSquaresConvex, "min-degree-squares-convex", true},
    {DecompositionMethod::MinLengthConvex, "min-length-convex", true},
    {DecompositionMethod::Slab, "slab", false},
    {DecompositionMethod::AngleBisector, "angle-bisector", false},
    {DecompositionMethod::Kd, "kd", false},
    {DecompositionMethod::MinLengthAngleBisector, "min-length-angle-bisector", false},
    {DecompositionMethod::AngleBisectorKd, "angle-bisector-kd", false},
    {DecompositionMethod::ImprovedAngleBisector, "improved-angle-bisector", false},
    {DecompositionMethod::ReflexAngleBisector, "reflex-angle-bisector", false},
    {DecompositionMethod::SmallSideAngleBisector, "small-side-angle-bisector", false},
    {DecompositionMethod::Mixed, "mixed", true},
    {DecompositionMethod::None, "none", true},
}};

const MethodInfo& info(DecompositionMethod method) {
  for (const MethodInfo& m : kMethods) {
    if (m.method == method) return m;
  }
  throw InternalError("unknown DecompositionMethod");
}

std::string known_names() {
  std::string names;
  for (const MethodInfo& m : kMethods) {
    if (!names.empty()) names += ", ";
    names += m.name;
  }
  return names;
}

using decompose_detail::make_error;

}  // namespace

std::string_view to_string(DecompositionMethod method) { return info(method).name; }

bool is_vertex_only(DecompositionMethod method) { return info(method).vertex_only; }

Result<DecompositionMethod> parse_decomposition_method(std::string_view name) {
  for (const MethodInfo& m : kMethods) {
    if (m.name == name) return m.method;
  }
  return make_error(ErrorCode::Unsupported,
                    "unknown decomposition method '" + std::string(name) + "' (known: " + known_names() + ")");
}

std::vector<DecompositionMethod> all_decomposition_methods() {
  std::vector<DecompositionMethod> all;
  for (const MethodInfo& m : kMethods) {
    if (m.method != DecompositionMethod::None) all.push_back(m.method);
  }
  return all;
}

namespace decompose_detail {

MethodOutput run_method(const PolygonWithHoles& polygon, const DecompositionOptions& options) {
  using M = DecompositionMethod;
  switch (options.method) {
    case M::Slab: return slab(polygon, options.direction);
    case M::AngleBisector: return angle_bisector(polygon);
    case M::Kd: return kd(polygon);
    case M::MinLengthAngleBisector: return min_length_angle_bisector(polygon);
    case M::AngleBisectorKd: return angle_bisector_kd(polygon);
    case M::ImprovedAngleBisector: return improved_angle_bisector(polygon);
    case M::ReflexAngleBisector: return reflex_angle_bisector(polygon);
    case M::SmallSideAngleBisector: return small_side_angle_bisector(polygon);
    default: break;
  }
  // Vertex-only: bridge the holes, find the diagonals, cut each ring.
  // Only the triangulations (and Hertel-Mehlhorn's) need diagonals between two convex corners.
  const bool reflex_only = options.method == M::GreedyConvex || options.method == M::MinConvex ||
                           options.method == M::MinDegreeSquaresConvex || options.method == M::MinLengthConvex ||
                           options.method == M::Mixed;
  MethodOutput out;
  auto emit = [&out](const VertexRing& ring, const std::vector<Diagonal>& diagonals) {
    std::vector<RatRing> pieces = pieces_from_diagonals(ring, diagonals);
    out.pieces.insert(out.pieces.end(), std::make_move_iterator(pieces.begin()), std::make_move_iterator(pieces.end()));
    out.chords += diagonals.size() + ring.bridges;
  };
  const bool by_ears = options.method == M::NaiveTriangulation || options.method == M::HertelMehlhorn;
  // Any triangulation will do for these two: the O(n log n) sweep, holes without bridges, unless
  // rings touch.
  if (by_ears) {
    if (std::optional<MethodOutput> swept = swept_decomposition(polygon, options.method == M::HertelMehlhorn)) return *swept;
  }
  for (const VertexRing& ring : make_vertex_rings(polygon)) {
    // Touching rings: ears on the bridged ring, without the O(n^3) table.
    if (std::optional<std::vector<Diagonal>> ears = by_ears ? ear_triangulation(ring) : std::nullopt) {
      emit(ring, options.method == M::HertelMehlhorn ? hertel_mehlhorn_of(ring, *ears) : *ears);
      continue;
    }
    const DiagonalTable table(ring, reflex_only);
    std::vector<Diagonal> diagonals;
    switch (options.method) {
      case M::NaiveTriangulation: diagonals = naive_triangulation(ring, table); break;
      case M::MinMaxDegreeTriangulation: diagonals = min_max_degree_triangulation(ring, table); break;
      case M::MinDegreeSquaresTriangulation: diagonals = min_degree_squares_triangulation(ring, table); break;
      case M::GreedyConvex: diagonals = greedy_convex(ring, table); break;
      case M::HertelMehlhorn: diagonals = hertel_mehlhorn(ring, table); break;
      case M::MinConvex: diagonals = min_convex(ring, table); break;
      case M::MinDegreeSquaresConvex: diagonals = min_degree_squares_convex(ring, table); break;
      case M::MinLengthConvex: diagonals = min_length_convex(ring, table); break;
      case M::Mixed: diagonals = mixed_self(ring, table); break;  // alone: for a sum with itself
      default: throw InternalError("run_method: unhandled method");
    }
    emit(ring, diagonals);
  }
  return out;
}

}  // namespace decompose_detail

namespace {

std::string counted(std::size_t n, const char* one, const char* many) { return std::to_string(n) + " " + (n == 1 ? one : many); }

}  // namespace

Result<Decomposition> decompose(const PolygonWithHoles& polygon, const DecompositionOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const BudgetScope limits(options.budget);
  const bool convex = decompose_detail::takes_convex_shortcut(polygon);
  if (options.method == DecompositionMethod::None && !convex) {
    return make_error(ErrorCode::Unsupported,
                      "decomposition 'none' takes only convex polygons; this one has " +
                          counted(decompose_detail::reflex_vertex_count(polygon), "reflex vertex", "reflex vertices") +
                          " and " + counted(polygon.holes().size(), "hole", "holes"));
  }
  if (options.method == DecompositionMethod::Slab) {
    const Point& d = options.direction;
    if (d.x == 0 && d.y == 0) return make_error(ErrorCode::Unsupported, "the slab direction must be a non-zero vector");
    if (!in_exact_range(d.x) || !in_exact_range(d.y)) {
      return make_error(ErrorCode::OutOfRange, "the slab direction's coordinates must lie within +-(2^31 - 1)");
    }
  }
  Decomposition result;
  if (convex) {
    result = decompose_detail::convex_shortcut_decomposition(polygon);  // the polygon itself
  } else if (!options.metrics) {
    MethodOutput out = decompose_detail::run_method(polygon, options);
    result.pieces = std::move(out.pieces);
    result.metrics.pieces = result.pieces.size();
    result.metrics.chords = out.chords;
  } else {
    MethodOutput out = decompose_detail::run_method(polygon, options);
    result = decompose_detail::finish_decomposition(polygon, std::move(out.pieces), out.chords);
  }
  result.metrics.milliseconds =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return result;
}

Result<Decomposition> decompose(const PolygonSet& set, const DecompositionOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const BudgetScope limits(options.budget);
  const std::string name = std::string(to_string(options.method)) + " decomposition";
  Stage stage(name, "polygon");
  Decomposition total;
  for (std::size_t i = 0; i < set.polygons().size(); ++i) {
    stage.at(i + 1, set.polygons().size());
    Result<Decomposition> part = decompose(set.polygons()[i], options);
    if (!part.ok()) {
      Error e = part.error();
      e.polygon = static_cast<int>(i);
      return e;
    }
    decompose_detail::add_component(total, std::move(part.value()));
  }
  total.metrics.milliseconds =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return total;
}

}  // namespace msum
