// SPDX-License-Identifier: Apache-2.0
// Planar map topology: halfedges around vertices, face cycles, faces with holes, windings.
//
// After split_segments (exact vertices, edges with per-label multiplicities), each vertex's
// outgoing halfedges are sorted counter-clockwise; next(h) for h = u->v is the halfedge leaving
// v just clockwise of twin(h), which traces each face cycle with the face on the left. In each
// connected component, the cycle through the outer side of its lexicographically smallest
// vertex p is the component's outer cycle; every other cycle is the outer boundary of one
// bounded face. The face that contains a component is found by shooting a ray from p to the
// west (perturbed upward: locate.cpp); the first edge hit tells the face. Components are taken
// in order of p, so the component owning the edge hit, being further west, is placed already.
// Windings start at 0 in the unbounded face and spread across edges: crossing halfedge h from
// its right to its left adds forward - backward of each label. This is the "mark each face
// covered" step of the paper's arrangement algorithm (Section 2), for any number of operands.
#include <algorithm>
#include <numeric>

#include "arrangement/planar_map_internal.hpp"
#include "arrangement/split_segments.hpp"
#include "msum/arrangement.hpp"
#include "msum/error.hpp"

namespace msum {

namespace {

constexpr std::int32_t kUnset = INT32_MIN;

}  // namespace

PlanarMap::PlanarMap(const std::vector<WeightedSegment>& segments, Options options) {
  std::vector<RatPoint> pool;
  std::vector<detail::IndexedSegment> indexed;
  pool.reserve(2 * segments.size());
  indexed.reserve(segments.size());
  for (const WeightedSegment& s : segments) {
    const auto k = static_cast<std::uint32_t>(pool.size());
    pool.push_back(s.source);
    pool.push_back(s.target);
    indexed.push_back({k, k + 1, s.weight, s.label});
  }
  labels_ = options.labels;
  build(detail::split_segments(std::move(pool), indexed, options));
}

PlanarMap::PlanarMap(const std::vector<const std::vector<RatPoint>*>& rings, bool keep_cancelled) {
  std::vector<RatPoint> pool;
  std::vector<detail::IndexedSegment> indexed;
  std::size_t total = 0;
  for (const auto* r : rings) total += r->size();
  pool.reserve(total);
  indexed.reserve(total);
  for (const auto* r : rings) {
    const auto first = static_cast<std::uint32_t>(pool.size());
    const auto n = static_cast<std::uint32_t>(r->size());
    for (std::uint32_t i = 0; i < n; ++i) {
      pool.push_back((*r)[i]);
      indexed.push_back({first + i, first + (i + 1) % n, 1, 0});
    }
  }
  build(detail::split_segments(std::move(pool), indexed, PlanarMapOptions{1, !keep_cancelled}));
}

PlanarMap::PlanarMap(const SupportedRings& rings, const std::vector<RatPoint>& line_points, Options options) {
  MSUM_CHECK(!rings.starts.empty() && rings.starts.back() == rings.vertices.size());
  MSUM_CHECK(rings.groups.size() + 1 == rings.starts.size());
  std::vector<const RatPoint*> lines(line_points.size());
  for (std::size_t i = 0; i < lines.size(); ++i) lines[i] = &line_points[i];
  std::vector<RatPoint> pool;
  std::vector<detail::IndexedSegment> indexed;
  pool.reserve(rings.vertices.size());
  indexed.reserve(rings.vertices.size());
  for (std::size_t r = 0; r + 1 < rings.starts.size(); ++r) {
    const std::uint32_t first = rings.starts[r], end = rings.starts[r + 1];
    for (std::uint32_t k = first; k < end; ++k) {
      const SupportedVertex& s = rings.vertices[k];
      pool.push_back(s.point);
      indexed.push_back({k, k + 1 < end ? k + 1 : first, 1, 0, s.line0, s.line1, rings.groups[r]});
    }
  }
  labels_ = options.labels;
  build(detail::split_segments(std::move(pool), indexed, options, &lines));
}

PlanarMap::PlanarMap(const std::vector<const SupportedRings*>& parts, const std::vector<const RatPoint*>& line_points,
                     Options options) {
  std::size_t total = 0;
  for (const SupportedRings* rings : parts) {
    MSUM_CHECK(!rings->starts.empty() && rings->starts.back() == rings->vertices.size());
    total += rings->vertices.size();
  }
  std::vector<RatPoint> pool;
  std::vector<detail::IndexedSegment> indexed;
  pool.reserve(total);
  indexed.reserve(total);
  for (std::uint32_t g = 0; g < parts.size(); ++g) {
    const SupportedRings& rings = *parts[g];
    const auto offset = static_cast<std::uint32_t>(pool.size());
    for (std::size_t r = 0; r + 1 < rings.starts.size(); ++r) {
      const std::uint32_t first = offset + rings.starts[r], end = offset + rings.starts[r + 1];
      for (std::uint32_t k = first; k < end; ++k) {
        const SupportedVertex& s = rings.vertices[k - offset];
        pool.push_back(s.point);
        indexed.push_back({k, k + 1 < end ? k + 1 : first, 1, 0, s.line0, s.line1, g});
      }
    }
  }
  labels_ = options.labels;
  build(detail::split_segments(std::move(pool), indexed, options, &line_points));
}

PlanarMap::PlanarMap(detail::SplitResult&& split, Options options) {
  MSUM_CHECK(split.labels == options.labels);
  labels_ = options.labels;
  build(std::move(split));
}

PlanarMap PlanarMap::overlay(const PlanarMap& a, const PlanarMap& b, bool drop_cancelled) {
  std::vector<RatPoint> pool(a.vertices_);
  pool.insert(pool.end(), b.vertices_.begin(), b.vertices_.end());
  const auto offset = static_cast<std::uint32_t>(a.vertices_.size());
  std::vector<detail::IndexedSegment> indexed;
  auto add = [&](const PlanarMap& m, std::uint32_t vertex_offset, std::uint32_t label_offset) {
    for (std::uint32_t e = 0; e < m.edge_count(); ++e) {
      const std::uint32_t u = m.halfedges_[2 * e].origin + vertex_offset;
      const std::uint32_t v = m.halfedges_[2 * e + 1].origin + vertex_offset;
      for (std::uint32_t l = 0; l < m.labels_; ++l) {
        if (const std::uint32_t f = m.forward(e, l)) indexed.push_back({u, v, static_cast<std::int32_t>(f), l + label_offset});
        if (const std::uint32_t r = m.backward(e, l)) indexed.push_back({v, u, static_cast<std::int32_t>(r), l + label_offset});
      }
    }
  };
  add(a, 0, 0);
  add(b, offset, a.labels_);
  const std::uint32_t labels = a.labels_ + b.labels_;
  const Options options{labels, drop_cancelled};
  return PlanarMap(detail::split_segments(std::move(pool), indexed, options), options);
}

std::vector<std::uint32_t> PlanarMap::outgoing(std::uint32_t v) const {
  // From the smallest angle, clockwise (next(twin(g)) follows g clockwise around its origin)
  // visits the largest angle next: reversing all but the first gives counter-clockwise order.
  std::vector<std::uint32_t> out;
  const std::uint32_t s = vertex_out_[v];
  if (s == kNone) return out;
  std::uint32_t g = s;
  do {
    out.push_back(g);
    g = halfedges_[twin(g)].next;
  } while (g != s);
  std::reverse(out.begin() + 1, out.end());
  return out;
}

void PlanarMap::build(detail::SplitResult&& split) {
  candidate_pairs_ = split.candidate_pairs;
  crossings_ = split.crossings;
  vertices_ = std::move(split.vertices);
  counts_ = std::move(split.counts);
  const std::size_t nv = vertices_.size();
  const std::size_t ne = split.edges.size();
  const auto nh = static_cast<std::uint32_t>(2 * ne);
  const std::uint32_t labels = labels_;

  halfedges_.resize(nh);
  supports_.resize(ne);
  // Outgoing halfedges per vertex (CSR: out[first[v] .. first[v + 1])), sorted counter-clockwise
  // by direction. Temporary: afterwards next and twin give the rotation around a vertex.
  std::vector<std::uint32_t> first(nv + 1, 0);
  for (std::size_t e = 0; e < ne; ++e) {
    const detail::SplitEdge& se = split.edges[e];
    const auto d0 = static_cast<std::int32_t>(counts_[e * labels * 2]) - static_cast<std::int32_t>(counts_[e * labels * 2 + 1]);
    halfedges_[2 * e] = {se.u, 0, kNone, d0, kUnset};
    halfedges_[2 * e + 1] = {se.v, 0, kNone, -d0, kUnset};
    supports_[e] = se.support;
    ++first[se.u + 1];
    ++first[se.v + 1];
  }
  std::vector<detail::SplitEdge>().swap(split.edges);
  connected_vertices_ = 0;
  for (std::size_t v = 0; v < nv; ++v) {
    connected_vertices_ += first[v + 1] > 0;
    first[v + 1] += first[v];
  }
  std::vector<std::uint32_t> out(nh);
  for (std::uint32_t h = 0; h < nh; ++h) out[first[halfedges_[h].origin]++] = h;  // first[v] ends at first[v + 1]
  for (std::size_t v = nv; v > 0; --v) first[v] = first[v - 1];
  first[0] = 0;
  vertex_out_.assign(nv, kNone);
  for (std::size_t v = 0; v < nv; ++v) {
    const std::uint32_t b = first[v], end = first[v + 1];
    if (b == end) continue;
    const RatPoint& o = vertices_[v];
    if (end - b == 2) {
      if (compare_angle(o, vertices_[target(out[b + 1])], vertices_[target(out[b])]) == Sign::Negative) {
        std::swap(out[b], out[b + 1]);
      }
    } else if (end - b > 2) {
      std::sort(out.begin() + b, out.begin() + end, [&](std::uint32_t h1, std::uint32_t h2) {
        return compare_angle(o, vertices_[target(h1)], vertices_[target(h2)]) == Sign::Negative;
      });
    }
    vertex_out_[v] = out[b];
    // next of the halfedge arriving along twin(out[k]) leaves v just clockwise of out[k].
    for (std::uint32_t k = b; k < end; ++k) halfedges_[twin(out[k])].next = out[k == b ? end - 1 : k - 1];
  }
  std::vector<std::uint32_t>().swap(out);
  std::vector<std::uint32_t>().swap(first);

  // Face cycles: each halfedge's face field holds its cycle's index until faces are numbered.
  std::vector<std::uint32_t> cycle_start;
  for (std::uint32_t h = 0; h < nh; ++h) {
    if (halfedges_[h].face != kNone) continue;
    const auto c = static_cast<std::uint32_t>(cycle_start.size());
    cycle_start.push_back(h);
    std::uint32_t g = h;
    do {
      halfedges_[g].face = c;
      g = halfedges_[g].next;
    } while (g != h);
  }
  const auto cycle_of = [&](std::uint32_t h) { return halfedges_[h].face; };

  // Components in order of their smallest vertex, and the outer cycle of each.
  std::vector<std::uint32_t> component_vertex;  // smallest vertex of each component
  std::vector<std::uint32_t> component_outer;   // a halfedge of its outer cycle
  std::vector<char> is_outer_cycle(cycle_start.size(), 0);
  {
    std::vector<char> seen(nv, 0);
    std::vector<std::uint32_t> stack;
    for (std::uint32_t p = 0; p < nv; ++p) {
      if (seen[p] || vertex_out_[p] == kNone) continue;
      stack.assign(1, p);
      seen[p] = 1;
      while (!stack.empty()) {
        const std::uint32_t v = stack.back();
        stack.pop_back();
        const std::uint32_t s = vertex_out_[v];
        std::uint32_t g = s;
        do {
          const std::uint32_t w = target(g);
          if (!seen[w]) {
            seen[w] = 1;
            stack.push_back(w);
          }
          g = halfedges_[twin(g)].next;
        } while (g != s);
      }
      // All edges at p point east (or north): the outer side lies between the halfedge of largest
      // angle below pi and the next one counter-clockwise; the cycle on its left is the outer one.
      // Upper halfedges (angle in [0, pi)) have the smallest angles here. Clockwise from the
      // largest angle, the first upper one met is the largest upper; with none, the largest of all.
      const std::uint32_t s = vertex_out_[p];
      auto upper = [&](std::uint32_t h) {
        const RatPoint& t = vertices_[target(h)];
        const Sign dy = compare_y(t, vertices_[p]);
        return dy == Sign::Positive || (dy == Sign::Zero && compare_x(t, vertices_[p]) == Sign::Positive);
      };
      std::uint32_t h_outer = kNone;
      std::uint32_t g = halfedges_[twin(s)].next;  // the largest angle
      for (;;) {
        if (upper(g)) {
          h_outer = g;
          break;
        }
        if (g == s) break;
        g = halfedges_[twin(g)].next;
      }
      if (h_outer == kNone) h_outer = halfedges_[twin(s)].next;
      MSUM_CHECK(!is_outer_cycle[cycle_of(h_outer)]);
      is_outer_cycle[cycle_of(h_outer)] = 1;
      component_vertex.push_back(p);
      component_outer.push_back(h_outer);
    }
  }
  components_ = component_vertex.size();
  // The face containing each component: ray shooting from its smallest vertex (batched), before
  // the cycle indices in the face fields give way to faces.
  std::vector<std::uint32_t> hit_cycle(components_, kNone);
  if (components_ > 1) {
    std::vector<RatPoint> origins;
    origins.reserve(components_ - 1);
    for (std::size_t c = 1; c < components_; ++c) origins.push_back(vertices_[component_vertex[c]]);
    const std::vector<std::uint32_t> hits = detail::shoot_west(*this, origins);
    for (std::size_t c = 1; c < components_; ++c) hit_cycle[c] = hits[c - 1] == kNone ? kNone : cycle_of(hits[c - 1]);
  }

  // Bounded faces, one per non-outer cycle, in cycle order.
  faces_.clear();
  faces_.reserve(cycle_start.size() - components_ + 1);
  faces_.push_back(Face{});
  std::vector<std::uint32_t> face_of_cycle(cycle_start.size(), kNone);
  for (std::uint32_t c = 0; c < cycle_start.size(); ++c) {
    if (is_outer_cycle[c]) continue;
    face_of_cycle[c] = static_cast<std::uint32_t>(faces_.size());
    faces_.push_back(Face{cycle_start[c], 0, 0});
  }
  std::vector<std::uint32_t> containing(components_, 0);
  if (components_ > 1) {
    std::vector<std::uint32_t> component_of_cycle(cycle_start.size(), kNone);
    for (std::uint32_t c = 0; c < components_; ++c) component_of_cycle[cycle_of(component_outer[c])] = c;
    for (std::size_t c = 1; c < components_; ++c) {
      const std::uint32_t cycle = hit_cycle[c];
      if (cycle == kNone) continue;  // nothing to the west: the unbounded face
      if (!is_outer_cycle[cycle]) {
        containing[c] = face_of_cycle[cycle];
      } else {
        // The outer cycle of a component further west (placed already): the same face.
        const std::uint32_t west = component_of_cycle[cycle];
        MSUM_CHECK(west < c);
        containing[c] = containing[west];
      }
    }
  }
  for (std::uint32_t h = 0; h < nh; ++h) halfedges_[h].face = face_of_cycle[cycle_of(h)];
  std::vector<std::uint32_t>().swap(face_of_cycle);
  std::vector<std::uint32_t>().swap(cycle_start);
  for (std::size_t c = 0; c < components_; ++c) {
    std::uint32_t g = component_outer[c];
    const std::uint32_t f = containing[c];
    do {
      halfedges_[g].face = f;
      g = halfedges_[g].next;
    } while (g != component_outer[c]);
  }
  // Holes, grouped by face.
  {
    std::vector<std::uint32_t> order(components_);
    std::iota(order.begin(), order.end(), 0u);
    std::stable_sort(order.begin(), order.end(), [&](std::uint32_t x, std::uint32_t y) { return containing[x] < containing[y]; });
    hole_halfedges_.clear();
    hole_halfedges_.reserve(components_);
    for (std::uint32_t c : order) {
      Face& f = faces_[containing[c]];
      if (f.hole_count == 0) f.first_hole = static_cast<std::uint32_t>(hole_halfedges_.size());
      ++f.hole_count;
      hole_halfedges_.push_back(component_outer[c]);
    }
  }

  // Windings of every label, from the unbounded face across edges. A face's halfedges are its
  // outer cycle and its holes' cycles, walked by next.
  windings_.assign(faces_.size() * labels, kUnset);
  for (std::uint32_t l = 0; l < labels; ++l) windings_[l] = 0;
  std::vector<std::uint32_t> queue{0};
  std::vector<char> reached(faces_.size(), 0);
  reached[0] = 1;
  auto cross_cycle = [&](std::uint32_t f, std::uint32_t start) {
    std::uint32_t h = start;
    do {
      const std::uint32_t e = h / 2;
      const bool forward_half = (h & 1u) == 0;
      const std::uint32_t g = halfedges_[twin(h)].face;
      for (std::uint32_t l = 0; l < labels; ++l) {
        // Crossing h from left (f) to right (g) subtracts h's net multiplicity.
        const std::int32_t d = static_cast<std::int32_t>(forward(e, l)) - static_cast<std::int32_t>(backward(e, l));
        const std::int32_t w = windings_[f * labels + l] - (forward_half ? d : -d);
        std::int32_t& wg = windings_[g * labels + l];
        if (wg == kUnset) {
          wg = w;
        } else if (wg != w) {
          windings_defined_ = false;  // some label's segments do not form cycles
        }
      }
      if (!reached[g]) {
        reached[g] = 1;
        queue.push_back(g);
      }
      h = halfedges_[h].next;
    } while (h != start);
  };
  while (!queue.empty()) {
    const std::uint32_t f = queue.back();
    queue.pop_back();
    const Face& face = faces_[f];
    if (face.outer != kNone) cross_cycle(f, face.outer);
    for (std::uint32_t k = 0; k < face.hole_count; ++k) cross_cycle(f, hole_halfedges_[face.first_hole + k]);
  }
  for (std::size_t f = 0; f < faces_.size(); ++f) MSUM_CHECK(reached[f]);
  if (!windings_defined_) std::fill(windings_.begin(), windings_.end(), 0);
  for (std::uint32_t h = 0; h < nh; ++h) halfedges_[h].coverage = windings_[halfedges_[h].face * labels];
}

}  // namespace msum
