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

// The convolution's planar map and which of its faces are in P + Q.
struct ConvolutionMap {
  PlanarMap map;
  std::vector<char> in;
};

ConvolutionMap convolution_map(const PolygonSet& p, const PolygonSet& q, const std::vector<WeightedSegment>& segments,
                               bool full, bool keep_cancelled, SumStats& stats) {
  const Stage stage("building the arrangement of the convolution");
  PlanarMapOptions map_options;
  // Both sides of a cancelled edge are in the sum; the tight set needs them (tight segments are
  // where segments run both ways).
  map_options.drop_cancelled = !keep_cancelled;
  ConvolutionMap out{PlanarMap(segments, map_options), {}};
  if (full) {
    // The winding number of the convolution cycles is positive exactly on P + Q.
    MSUM_CHECK(out.map.windings_defined());
    out.in.assign(out.map.faces().size(), 0);
    for (std::uint32_t f = 1; f < out.in.size(); ++f) out.in[f] = out.map.winding(f, 0) > 0;
  } else {
    out.in = reduced_faces(out.map, p, q, stats);
  }
  return out;
}

// int P + Q is the union of the open sums of convex pieces of P and Q (any decomposition that
// takes holes; Hertel-Mehlhorn adds no Steiner points, so its pieces and their sums keep small
// integer vertices), so those sums decide the candidates that the map offers.
TightSet tight_of(const ConvolutionMap& cm, const PolygonSet& p, const PolygonSet& q,
                  const std::vector<ConvexPiece>* sums, bool full) {
  if (sums) return tight_set_of_map(cm.map, cm.in, *sums, /*both_ways_only=*/!full);
  auto pieces = [&] {
    DecompositionOptions hm;
    hm.method = DecompositionMethod::HertelMehlhorn;
    hm.metrics = false;
    return std::pair{decompose(p, hm).take().pieces, decompose(q, hm).take().pieces};
  };
  return tight_set_of_map(cm.map, cm.in, pieces, /*both_ways_only=*/!full);
}

}  // namespace

void sum_by_convolution(const PolygonSet& p, const PolygonSet& q, SumMethod method, const SumOptions& options,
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
  const ConvolutionMap cm = convolution_map(p, q, segments, full, options.tight_set, stats);
  segments = {};
  stats.arrangement_vertices = cm.map.vertex_count();
  stats.arrangement_edges = cm.map.edge_count();
  stats.arrangement_faces = cm.map.bounded_face_count();
  if (options.keep_details) {
    const std::vector<RatPoint>& v = cm.map.vertices();
    for (std::uint32_t h = 0; h < cm.map.halfedges().size(); h += 2) {
      result.arrangement_edges.emplace_back(v[cm.map.halfedges()[h].origin], v[cm.map.target(h)]);
    }
  }
  result.polygons = cm.map.region_polygons(cm.in);
  stats.ms_union = ms_since(t0);

  if (options.tight_set) {
    t0 = std::chrono::steady_clock::now();
    const Stage tight("computing the tight set");
    result.tight = tight_of(cm, p, q, nullptr, full);
    result.has_tight_set = true;
    stats.ms_tight = ms_since(t0);
  }
}

TightSet tight_set_by_convolution(const PolygonSet& p, const PolygonSet& q, const std::vector<ConvexPiece>* sums) {
  SumStats scratch;
  const std::vector<WeightedSegment> segments = convolution_segments(p, q, ConvolutionKind::Reduced);
  const ConvolutionMap cm = convolution_map(p, q, segments, /*full=*/false, /*keep_cancelled=*/true, scratch);
  return tight_of(cm, p, q, sums, /*full=*/false);
}

}  // namespace msum::detail
