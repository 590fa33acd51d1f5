// SPDX-License-Identifier: Apache-2.0
// Boundary cycles of a region of faces: the edges with the region on one side only, as rings.
#include "msum/arrangement.hpp"

namespace msum {

namespace {

// A face's boundary walk visits a vertex twice where the region touches itself (a hole touching
// the outer boundary, two holes touching). Cuts such a walk into simple rings: each loop between
// two visits of one vertex becomes a ring of its own. `at` maps each vertex to its position in
// the stack (kNone when absent); it comes and goes back all kNone, so one array serves every walk.
void split_at_repeated_vertices(const std::vector<std::uint32_t>& walk, std::vector<std::vector<std::uint32_t>>& rings,
                                const std::vector<PlanarMap::Halfedge>& halfedges, std::vector<std::uint32_t>& at) {
  std::vector<std::uint32_t> stack;  // halfedges
  stack.reserve(walk.size());
  for (std::uint32_t h : walk) {
    const std::uint32_t v = halfedges[h].origin;
    if (at[v] == PlanarMap::kNone) {
      at[v] = static_cast<std::uint32_t>(stack.size());
      stack.push_back(h);
      continue;
    }
    const std::size_t k = at[v];
    // The loop is stack[k ..] (from v back to v); h leaves v again and takes its place.
    std::vector<std::uint32_t> loop(stack.begin() + static_cast<std::ptrdiff_t>(k), stack.end());
    for (std::size_t i = k + 1; i < stack.size(); ++i) at[halfedges[stack[i]].origin] = PlanarMap::kNone;
    stack.resize(k);
    stack.push_back(h);
    rings.push_back(std::move(loop));
  }
  for (std::uint32_t h : stack) at[halfedges[h].origin] = PlanarMap::kNone;
  rings.push_back(std::move(stack));
}

}  // namespace

std::vector<std::vector<std::uint32_t>> PlanarMap::boundary_cycles() const {
  std::vector<char> in(faces_.size());
  for (std::size_t f = 0; f < faces_.size(); ++f) in[f] = winding(static_cast<std::uint32_t>(f), 0) > 0;
  return boundary_cycles(in);
}

std::vector<std::vector<std::uint32_t>> PlanarMap::boundary_cycles(const std::vector<char>& in) const {
  std::vector<std::vector<std::uint32_t>> cycles = boundary_halfedge_cycles(in);
  for (auto& c : cycles)
    for (std::uint32_t& h : c) h = halfedges_[h].origin;
  return cycles;
}

std::vector<std::vector<std::uint32_t>> PlanarMap::boundary_halfedge_cycles(const std::vector<char>& in) const {
  auto is_boundary = [&](std::uint32_t h) {
    return in[halfedges_[h].face] && !in[halfedges_[twin(h)].face];
  };
  std::vector<std::vector<std::uint32_t>> cycles;
  std::vector<char> used(halfedges_.size(), 0);
  std::vector<std::uint32_t> at(vertices_.size(), kNone);
  std::vector<std::uint32_t> ring;
  for (std::uint32_t h0 = 0; h0 < halfedges_.size(); ++h0) {
    if (used[h0] || !is_boundary(h0)) continue;
    ring.clear();
    std::uint32_t h = h0;
    do {
      used[h] = 1;
      ring.push_back(h);
      // Rotate clockwise around the target from twin(h) to the first boundary halfedge: next(h)
      // is the first one clockwise, and next(twin(g)) follows g.
      std::uint32_t g = halfedges_[h].next;
      while (!is_boundary(g)) g = halfedges_[twin(g)].next;
      h = g;
    } while (h != h0);
    split_at_repeated_vertices(ring, cycles, halfedges_, at);
  }
  return cycles;
}

}  // namespace msum
