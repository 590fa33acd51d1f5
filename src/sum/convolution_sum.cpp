// SPDX-License-Identifier: Apache-2.0
// P + Q by convolution: one arrangement of the convolution segments, its faces kept by winding
// number (full) or by orientation and an exact collision test (reduced; Behar & Lien 2011).
#include <chrono>
#include <optional>

#include "msum/arrangement.hpp"
#include "sum/convolution.hpp"
#include "sum/pipeline.hpp"

namespace msum::detail {
namespace {

// Reduced convolution: every segment has P + Q on its left (the convex vertex v and the part of
// Q beside its edge e sum to a neighbourhood of the segment's left side), so a face on the left
// of any segment is in the sum. A face on the right of every segment along its boundary may be
// a hole of the sum; no segment enters a hole (all lie in P + Q), so each hole is one such face,
// and the collision test at its interior point z (does P meet z - Q?) decides.
std::vector<char> reduced_faces(const PlanarMap& map, const PolygonSet& p, const PolygonSet& q, SumStats& stats) {
  const std::vector<PlanarMap::Halfedge>& hs = map.halfedges();
  std::vector<char> in(map.faces().size(), 0);
  for (std::uint32_t h = 0; h < hs.size(); ++h) {
    const std::uint32_t e = h / 2;
    const std::uint32_t along = h % 2 == 0 ? map.forward(e, 0) : map.backward(e, 0);
    if (along > 0) in[hs[h].face] = 1;
  }
  in[0] = 0;
  std::optional<CollisionTest> collide;  // built at the first candidate hole
  for (std::uint32_t f = 1; f < in.size(); ++f) {
    if (in[f]) continue;
    if (!collide) collide.emplace(p, q);
    ++stats.collision_tests;
    in[f] = collide->meets(map.interior_point(f)) ? 1 : 0;
  }
  return in;
}

}  // namespace

void sum_by_convolution(const PolygonSet& p, const PolygonSet& q, SumMethod method, bool keep_details,
                        SumResult& result, std::vector<WeightedSegment>* given) {
  SumStats& stats = result.stats;
  const bool full = method == SumMethod::FullConvolution;
  auto t0 = std::chrono::steady_clock::now();
  std::vector<WeightedSegment> segments;
  if (given) {
    segments = std::move(*given);
  } else {
    const Stage stage(full ? "generating the full convolution" : "generating the reduced convolution");
    segments = convolution_segments(p, q, full ? ConvolutionKind::Full : ConvolutionKind::Reduced);
  }
  stats.input_segments = segments.size();
  stats.ms_convex_sums = ms_since(t0);

  t0 = std::chrono::steady_clock::now();
  const Stage stage("building the arrangement of the convolution");
  PlanarMapOptions map_options;
  map_options.drop_cancelled = true;  // both sides of a cancelled edge are in the sum
  const PlanarMap map(segments, map_options);
  segments = {};
  stats.arrangement_vertices = map.vertex_count();
  stats.arrangement_edges = map.edge_count();
  stats.arrangement_faces = map.bounded_face_count();
  if (keep_details) {
    const std::vector<RatPoint>& v = map.vertices();
    for (std::uint32_t h = 0; h < map.halfedges().size(); h += 2) {
      result.arrangement_edges.emplace_back(v[map.halfedges()[h].origin], v[map.target(h)]);
    }
  }
  std::vector<char> in;
  if (full) {
    // The winding number of the convolution cycles is positive exactly on P + Q.
    MSUM_CHECK(map.windings_defined());
    in.assign(map.faces().size(), 0);
    for (std::uint32_t f = 1; f < in.size(); ++f) in[f] = map.winding(f, 0) > 0;
  } else {
    in = reduced_faces(map, p, q, stats);
  }
  result.polygons = map.region_polygons(in);
  stats.ms_union = ms_since(t0);
}

}  // namespace msum::detail
