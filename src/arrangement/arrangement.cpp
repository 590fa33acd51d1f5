// SPDX-License-Identifier: Apache-2.0
// Arrangement topology: halfedges sorted around vertices, face cycles, coverage counts.
//
// After split_segments (exact vertices and weighted edges), each vertex's outgoing halfedges are
// sorted counter-clockwise; next(h) for h = u->v is the halfedge leaving v just clockwise of
// twin(h), which traces each face with the face on the left. Coverage: in each connected
// component, the outer face is found at the component's lexicographically smallest vertex p;
// its coverage is the weighted crossing count of a ray from p going west (towards x = -inf,
// perturbed upward by the half-open rule), over edges of other components. Coverage then
// spreads across edges: cover(left of twin h) = cover(left of h) - weight(h). This is the
// "mark each face covered" step of the paper's arrangement algorithm (Section 2).
#include <algorithm>
#include <numeric>
#include <unordered_map>

#include "arrangement/split_segments.hpp"
#include "msum/arrangement.hpp"
#include "msum/error.hpp"

namespace msum {

namespace {

constexpr std::int32_t kUnset = INT32_MIN;

}  // namespace

Arrangement::Arrangement(const std::vector<WeightedSegment>& segments) {
  std::vector<RatPoint> pool;
  std::vector<detail::IndexedSegment> indexed;
  pool.reserve(2 * segments.size());
  indexed.reserve(segments.size());
  for (const WeightedSegment& s : segments) {
    const auto k = static_cast<std::uint32_t>(pool.size());
    pool.push_back(s.source);
    pool.push_back(s.target);
    indexed.push_back({k, k + 1, s.weight});
  }
  build(detail::split_segments(std::move(pool), indexed));
}

Arrangement::Arrangement(const std::vector<const std::vector<RatPoint>*>& rings, bool keep_cancelled) {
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
      indexed.push_back({first + i, first + (i + 1) % n, 1});
    }
  }
  build(detail::split_segments(std::move(pool), indexed, keep_cancelled));
}

void Arrangement::build(detail::SplitResult&& split) {
  candidate_pairs_ = split.candidate_pairs;
  crossings_ = split.crossings;
  vertices_ = std::move(split.vertices);
  const std::size_t nv = vertices_.size();
  const std::size_t ne = split.edges.size();

  halfedges_.resize(2 * ne);
  std::vector<std::uint32_t> degree(nv + 1, 0);
  for (std::size_t e = 0; e < ne; ++e) {
    const detail::SplitEdge& se = split.edges[e];
    halfedges_[2 * e] = {se.u, static_cast<std::uint32_t>(2 * e + 1), 0, se.weight, kUnset};
    halfedges_[2 * e + 1] = {se.v, static_cast<std::uint32_t>(2 * e), 0, -se.weight, kUnset};
    ++degree[se.u];
    ++degree[se.v];
  }
  // Outgoing halfedges per vertex (CSR), sorted counter-clockwise by direction.
  for (std::size_t v = 0; v < nv; ++v) connected_vertices_ += degree[v] > 0;
  std::vector<std::uint32_t> first(nv + 1, 0);
  for (std::size_t v = 0; v < nv; ++v) first[v + 1] = first[v] + degree[v];
  std::vector<std::uint32_t> out(2 * ne);
  {
    std::vector<std::uint32_t> fill(first.begin(), first.end() - 1);
    for (std::uint32_t h = 0; h < 2 * ne; ++h) out[fill[halfedges_[h].origin]++] = h;
  }
  std::vector<std::uint32_t> position(2 * ne);
  for (std::size_t v = 0; v < nv; ++v) {
    auto begin = out.begin() + first[v], end = out.begin() + first[v + 1];
    const RatPoint& o = vertices_[v];
    std::sort(begin, end, [&](std::uint32_t h1, std::uint32_t h2) {
      return compare_angle(o, vertices_[target(h1)], vertices_[target(h2)]) == Sign::Negative;
    });
    for (std::uint32_t k = first[v]; k < first[v + 1]; ++k) position[out[k]] = k;
  }
  for (std::uint32_t h = 0; h < 2 * ne; ++h) {
    const std::uint32_t t = halfedges_[h].twin;
    const std::uint32_t v = halfedges_[t].origin;
    const std::uint32_t k = position[t];
    halfedges_[h].next = out[k == first[v] ? first[v + 1] - 1 : k - 1];
  }

  // Face cycles.
  std::vector<std::uint32_t> cycle_of(2 * ne, UINT32_MAX);
  std::vector<std::uint32_t> cycle_start;
  for (std::uint32_t h = 0; h < 2 * ne; ++h) {
    if (cycle_of[h] != UINT32_MAX) continue;
    const auto c = static_cast<std::uint32_t>(cycle_start.size());
    cycle_start.push_back(h);
    std::uint32_t g = h;
    do {
      cycle_of[g] = c;
      g = halfedges_[g].next;
    } while (g != h);
  }

  // Connected components in order of their smallest vertex; coverage of each outer face.
  std::vector<std::int32_t> cycle_cover(cycle_start.size(), kUnset);
  std::vector<char> seen(nv, 0);
  std::vector<std::uint32_t> stack;
  std::vector<std::uint32_t> queue;
  bool first_component = true;
  for (std::uint32_t p = 0; p < nv; ++p) {
    if (seen[p] || degree[p] == 0) continue;
    ++components_;
    // Visit the component (to mark it) before the ray cast, which skips nothing: edges of this
    // component never cross the ray west of p.
    stack.assign(1, p);
    seen[p] = 1;
    while (!stack.empty()) {
      std::uint32_t v = stack.back();
      stack.pop_back();
      for (std::uint32_t k = first[v]; k < first[v + 1]; ++k) {
        std::uint32_t w = target(out[k]);
        if (!seen[w]) {
          seen[w] = 1;
          stack.push_back(w);
        }
      }
    }
    std::int32_t outer_cover = 0;
    if (!first_component) {
      const RatPoint& pt = vertices_[p];
      for (std::size_t e = 0; e < ne; ++e) {
        const RatPoint& a = vertices_[halfedges_[2 * e].origin];
        const RatPoint& b = vertices_[halfedges_[2 * e + 1].origin];
        if (compare_x(a, pt) != Sign::Negative) continue;  // a is the left end: edge starts at or right of p
        Sign ya = compare_y(a, pt), yb = compare_y(b, pt);
        bool a_low = ya != Sign::Positive && yb == Sign::Positive;  // a.y <= p.y < b.y: upward
        bool b_low = yb != Sign::Positive && ya == Sign::Positive;  // downward
        if (!a_low && !b_low) continue;
        const RatPoint& lo = a_low ? a : b;
        const RatPoint& hi = a_low ? b : a;
        if (orientation(lo, hi, pt) != Sign::Negative) continue;  // crossing not west of p
        // Going east across an upward u->v edge leaves its left side: coverage drops by weight.
        outer_cover += a_low ? -halfedges_[2 * e].weight : halfedges_[2 * e].weight;
      }
    }
    first_component = false;
    // The outer face at p is left of the outgoing halfedge whose angle is the largest below pi.
    std::uint32_t h_outer = out[first[p + 1] - 1];
    for (std::uint32_t k = first[p]; k < first[p + 1]; ++k) {
      const RatPoint& t = vertices_[target(out[k])];
      Sign dy = compare_y(t, vertices_[p]);
      bool upper = dy == Sign::Positive || (dy == Sign::Zero && compare_x(t, vertices_[p]) == Sign::Positive);
      if (upper) h_outer = out[k];
    }
    std::uint32_t c0 = cycle_of[h_outer];
    MSUM_CHECK(cycle_cover[c0] == kUnset);
    cycle_cover[c0] = outer_cover;
    queue.assign(1, c0);
    while (!queue.empty()) {
      std::uint32_t c = queue.back();
      queue.pop_back();
      std::uint32_t h = cycle_start[c];
      do {
        const Halfedge& he = halfedges_[h];
        std::uint32_t ct = cycle_of[he.twin];
        std::int32_t cover = cycle_cover[c] - he.weight;
        if (cycle_cover[ct] == kUnset) {
          cycle_cover[ct] = cover;
          queue.push_back(ct);
        } else {
          MSUM_CHECK(cycle_cover[ct] == cover);
        }
        h = he.next;
      } while (h != cycle_start[c]);
    }
  }
  for (std::uint32_t h = 0; h < 2 * ne; ++h) {
    halfedges_[h].coverage = cycle_cover[cycle_of[h]];
    MSUM_CHECK(halfedges_[h].coverage != kUnset && halfedges_[h].coverage >= 0);
  }
  bounded_faces_ = cycle_start.size() - components_;
  first_ = std::move(first);
  out_ = std::move(out);
  position_ = std::move(position);
}

namespace {

// A face's boundary walk visits a vertex twice where the face touches itself (a hole touching
// the outer boundary, two holes touching). Cuts such a walk into simple rings: each loop between
// two visits of one vertex becomes a ring of its own.
void split_at_repeated_vertices(const std::vector<std::uint32_t>& walk,
                                std::vector<std::vector<std::uint32_t>>& rings) {
  std::vector<std::uint32_t> stack;
  std::unordered_map<std::uint32_t, std::size_t> at;
  for (std::uint32_t v : walk) {
    auto it = at.find(v);
    if (it == at.end()) {
      at.emplace(v, stack.size());
      stack.push_back(v);
      continue;
    }
    const std::size_t k = it->second;
    std::vector<std::uint32_t> loop(stack.begin() + static_cast<std::ptrdiff_t>(k), stack.end());
    for (std::size_t i = k + 1; i < stack.size(); ++i) at.erase(stack[i]);
    stack.resize(k + 1);
    rings.push_back(std::move(loop));
  }
  rings.push_back(std::move(stack));
}

}  // namespace

std::vector<std::vector<std::uint32_t>> Arrangement::boundary_cycles() const {
  auto is_boundary = [&](std::uint32_t h) {
    return halfedges_[h].coverage > 0 && halfedges_[halfedges_[h].twin].coverage == 0;
  };
  std::vector<std::vector<std::uint32_t>> cycles;
  std::vector<char> used(halfedges_.size(), 0);
  for (std::uint32_t h0 = 0; h0 < halfedges_.size(); ++h0) {
    if (used[h0] || !is_boundary(h0)) continue;
    std::vector<std::uint32_t> ring;
    std::uint32_t h = h0;
    do {
      used[h] = 1;
      ring.push_back(halfedges_[h].origin);
      // Rotate clockwise around the target from twin(h) to the first boundary halfedge.
      const std::uint32_t t = halfedges_[h].twin;
      const std::uint32_t v = halfedges_[t].origin;
      std::uint32_t k = position_[t];
      std::uint32_t g;
      do {
        k = k == first_[v] ? first_[v + 1] - 1 : k - 1;
        g = out_[k];
      } while (!is_boundary(g));
      h = g;
    } while (h != h0);
    split_at_repeated_vertices(ring, cycles);
  }
  return cycles;
}

}  // namespace msum
