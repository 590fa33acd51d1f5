// SPDX-License-Identifier: Apache-2.0
// Boolean operations on exact polygon sets as face filters of a two-label planar map.
//
// A's rings carry label 0 and B's label 1, outer rings counter-clockwise (+1 inside) and holes
// clockwise, so a face lies in A exactly when label 0's winding there is positive. The result's
// faces are those where op(in A, in B) holds; its polygons are that region's boundary
// (PlanarMap::region_polygons). Lower-dimensional parts: an edge or vertex belongs to the closed
// set A when a face beside it does; where op holds for the closed sets at an edge or vertex that
// has no result face beside it, it is a degenerate part of the result (only intersections have
// them: see boolean.hpp).
#include <chrono>
#include <optional>
#include <string>

#include "arrangement/split_segments.hpp"
#include "kernel/name_table.hpp"
#include "msum/arrangement.hpp"
#include "msum/boolean.hpp"
#include "msum/error.hpp"

namespace msum {

namespace {
constexpr detail::NameTable<BooleanOp, 4> kBooleanOps{{{
    {BooleanOp::Union, "union"},
    {BooleanOp::Intersection, "intersection"},
    {BooleanOp::Difference, "difference"},
    {BooleanOp::SymmetricDifference, "xor"},
}}};
}  // namespace

std::string_view to_string(BooleanOp op) { return kBooleanOps.name(op); }
std::optional<BooleanOp> parse_boolean_op(std::string_view name) { return kBooleanOps.parse(name); }

namespace {

// Per face of the two-label map: in A, in B, in the result.
constexpr std::uint8_t kA = 1, kB = 2, kIn = 4;

bool apply(BooleanOp op, bool a, bool b) {
  switch (op) {
    case BooleanOp::Union: return a || b;
    case BooleanOp::Intersection: return a && b;
    case BooleanOp::Difference: return a && !b;
    case BooleanOp::SymmetricDifference: return a != b;
  }
  return false;
}

// Rings as pool points and indexed segments: consecutive edges share a pool index, so the map
// recognises them as adjacent without testing them, and each ring is a group of its own (the
// edges of a simple ring meet only where consecutive ones share a vertex), so no two edges of
// one ring are ever tested against each other.
struct RingInput {
  std::vector<RatPoint> pool;
  std::vector<detail::IndexedSegment> segments;
  std::uint32_t rings = 0;  // rings added so far: each ring's group

  void add_ring(const RatRing& ring, bool outer, std::uint32_t label) {
    if (ring.size() < 3) return;
    const int w = is_counter_clockwise(ring) == outer ? 1 : -1;
    const auto first = static_cast<std::uint32_t>(pool.size());
    const auto n = static_cast<std::uint32_t>(ring.size());
    ++rings;
    for (std::uint32_t i = 0; i < n; ++i) {
      pool.push_back(ring[i]);
      segments.push_back({first + i, first + (i + 1) % n, w, label, detail::kSameLine, detail::kSameLine, rings});
    }
  }

  void add_set(const RatPolygonSet& set, std::uint32_t label) {
    std::size_t n = 0;
    for (const RatPolygonWithHoles& p : set) {
      n += p.outer.size();
      for (const RatRing& h : p.holes) n += h.size();
    }
    pool.reserve(pool.size() + n);
    segments.reserve(segments.size() + n);
    for (const RatPolygonWithHoles& p : set) {
      add_ring(p.outer, true, label);
      for (const RatRing& h : p.holes) add_ring(h, false, label);
    }
  }
};

// The points and segments of op applied to the closed sets that bound no face of the result:
// an edge or vertex is in the closed A (B) when a face beside it is, so op holds there for the
// closed sets while no result face touches it. `face` holds per face the bits kA, kB, kIn.
PointsAndSegments degenerate_parts(const PlanarMap& map, const std::vector<std::uint8_t>& face, BooleanOp op) {
  const auto& he = map.halfedges();
  std::vector<std::uint8_t> vertex(map.vertices().size(), 0);
  for (const auto& h : he) vertex[h.origin] |= face[h.face];
  std::vector<char> edge_in(map.edge_count(), 0), vertex_in(map.vertices().size(), 0);
  for (std::uint32_t e = 0; e < map.edge_count(); ++e) {
    const std::uint8_t both = face[he[2 * e].face] | face[he[2 * e + 1].face];
    edge_in[e] = !(both & kIn) && apply(op, both & kA, both & kB);
  }
  for (std::uint32_t v = 0; v < vertex_in.size(); ++v) {
    vertex_in[v] = !(vertex[v] & kIn) && apply(op, vertex[v] & kA, vertex[v] & kB);
  }
  return map.points_and_segments(edge_in, vertex_in);
}

}  // namespace

BooleanResult boolean_operation(const RatPolygonSet& a, const RatPolygonSet& b, BooleanOp op,
                                const BooleanOptions& call) {
  const auto t0 = std::chrono::steady_clock::now();
  const BudgetScope limits(call.budget);
  const std::string name = "computing A " + std::string(to_string(op)) + " B";
  const Stage whole(name);
  RingInput input;
  input.add_set(a, 0);
  input.add_set(b, 1);
  const std::size_t input_segments = input.segments.size();
  const PlanarMapOptions options{2, /*drop_cancelled=*/true};
  std::optional<Stage> stage;
  stage.emplace("building the planar map");
  const PlanarMap map(detail::split_segments(std::move(input.pool), input.segments, options), options);
  stage.reset();
  stage.emplace("extracting the result");

  // Per face: bit 0 in A, bit 1 in B, bit 2 in the result; a vertex or edge gets the bits of the
  // faces around it (the closed sets A and B hold it when a face beside it is in them).
  const std::size_t nf = map.faces().size();
  std::vector<std::uint8_t> face(nf);
  std::vector<char> in(nf);
  for (std::uint32_t f = 0; f < nf; ++f) {
    const bool a = map.winding(f, 0) > 0, b = map.winding(f, 1) > 0;
    in[f] = apply(op, a, b);
    face[f] = static_cast<std::uint8_t>((a ? kA : 0) | (b ? kB : 0) | (in[f] ? kIn : 0));
  }
  BooleanResult result;
  result.polygons = map.region_polygons(in);

  // Only an intersection can have lower-dimensional parts (boolean.hpp): A and B are regular
  // closed sets, so a point of A u B, of A \ B (a point of A outside the closed B has interior
  // points of A outside B nearby) or of A xor B lies in the closure of the result's interior.
  if (op == BooleanOp::Intersection) result.degenerate = degenerate_parts(map, face, op);

  BooleanStats& s = result.stats;
  s.input_segments = input_segments;
  s.arrangement_vertices = map.vertex_count();
  s.arrangement_edges = map.edge_count();
  s.arrangement_faces = map.bounded_face_count();
  for (const RatPolygonWithHoles& p : result.polygons) {
    s.output_vertices += p.outer.size();
    for (const RatRing& h : p.holes) s.output_vertices += h.size();
    s.holes += p.holes.size();
  }
  s.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

RatPolygonSet complement_in_box(const RatPolygonSet& a, const RatPoint& lo, const RatPoint& hi) {
  MSUM_CHECK(compare_x(lo, hi) == Sign::Negative && compare_y(lo, hi) == Sign::Negative);
  const RatPolygonWithHoles box{{lo, RatPoint(hi.x(), lo.y()), hi, RatPoint(lo.x(), hi.y())}, {}};
  return boolean_operation({box}, a, BooleanOp::Difference).polygons;
}

}  // namespace msum
