// SPDX-License-Identifier: Apache-2.0
// Faces of a polygon cut by chords: a small exact planar subdivision private to decompose.
//
// The arrangement module is not a dependency of decompose (DESIGN.md, module order), and this
// case is much simpler than a general arrangement: chords never cross each other or the
// boundary, they only end on it or on earlier chords. Steps:
// (1) number the distinct segment endpoints in lexicographic order;
// (2) split every segment at the endpoints lying strictly inside it (a chord end on a boundary
//     edge, a T-junction where a later chord ends on an earlier one); candidates are the points
//     lexicographically between the segment's ends, each tested with in_segment_interior;
// (3) merge identical pieces (a slab chord shot from both of its ends); a boundary piece gives
//     one traceable halfedge (region on its left), a chord piece two;
// (4) sort the halfedges leaving each vertex by angle (kernel compare_angle);
// (5) trace cycles: after arriving at v along u->v, leave along the edge that comes just
//     clockwise of v->u; every cycle of traceable halfedges is a face with the region on its left.
// Complexity: O(V S) in the worst case for step (2) (usually far less), O(E log E) for the rest.
#include <algorithm>
#include <cstdint>
#include <map>
#include <utility>

#include "decompose/decompose_internal.hpp"

namespace msum::decompose_detail {

namespace {

struct Edge {
  std::uint32_t u, v;
  bool chord;
};

class Subdivision {
 public:
  void add_points(const std::vector<Segment>& segments) {
    for (const Segment& s : segments) {
      points_.push_back(s.a);
      points_.push_back(s.b);
    }
  }

  void number_points() {
    std::sort(points_.begin(), points_.end(), RatPointLess());
    points_.erase(std::unique(points_.begin(), points_.end()), points_.end());
  }

  std::uint32_t id(const RatPoint& p) const {
    auto it = std::lower_bound(points_.begin(), points_.end(), p, RatPointLess());
    MSUM_CHECK(it != points_.end() && *it == p);
    return static_cast<std::uint32_t>(it - points_.begin());
  }

  // Adds the pieces of segment a->b split at the points inside it.
  void add_segment(const Segment& s, bool chord) {
    std::uint32_t ia = id(s.a), ib = id(s.b);
    MSUM_CHECK(ia != ib);
    const bool forward = ia < ib;  // ids follow lexicographic order, which is monotone along s
    const std::uint32_t lo = forward ? ia : ib, hi = forward ? ib : ia;
    std::vector<std::uint32_t> chain{ia};
    std::vector<std::uint32_t> inside;
    for (std::uint32_t k = lo + 1; k < hi; ++k) {
      if (in_segment_interior(points_[k], s.a, s.b)) inside.push_back(k);
    }
    if (!forward) std::reverse(inside.begin(), inside.end());
    chain.insert(chain.end(), inside.begin(), inside.end());
    chain.push_back(ib);
    for (std::size_t i = 0; i + 1 < chain.size(); ++i) add_piece(chain[i], chain[i + 1], chord);
  }

  std::vector<RatRing> faces() {
    const std::size_t nh = 2 * edges_.size();
    // Halfedge h = 2e runs u->v, h = 2e+1 runs v->u.
    auto origin = [&](std::size_t h) { return h % 2 == 0 ? edges_[h / 2].u : edges_[h / 2].v; };
    auto target = [&](std::size_t h) { return h % 2 == 0 ? edges_[h / 2].v : edges_[h / 2].u; };
    auto traceable = [&](std::size_t h) { return edges_[h / 2].chord || h % 2 == 0; };

    std::vector<std::vector<std::uint32_t>> star(points_.size());
    for (std::size_t h = 0; h < nh; ++h) star[origin(h)].push_back(static_cast<std::uint32_t>(h));
    std::vector<std::uint32_t> position(nh);
    for (std::size_t v = 0; v < star.size(); ++v) {
      const RatPoint& o = points_[v];
      std::sort(star[v].begin(), star[v].end(), [&](std::uint32_t a, std::uint32_t b) {
        return compare_angle(o, points_[target(a)], points_[target(b)]) == Sign::Negative;
      });
      for (std::size_t k = 0; k < star[v].size(); ++k) position[star[v][k]] = static_cast<std::uint32_t>(k);
    }

    std::vector<bool> visited(nh, false);
    std::vector<RatRing> result;
    for (std::size_t start = 0; start < nh; ++start) {
      if (!traceable(start) || visited[start]) continue;
      RatRing ring;
      std::size_t h = start;
      do {
        MSUM_CHECK(traceable(h) && !visited[h]);
        visited[h] = true;
        ring.push_back(points_[origin(h)]);
        const std::vector<std::uint32_t>& around = star[target(h)];
        const std::size_t twin = h ^ 1;
        h = around[(position[twin] + around.size() - 1) % around.size()];
      } while (h != start);
      result.push_back(without_straight_vertices(ring));
    }
    return result;
  }

 private:
  void add_piece(std::uint32_t u, std::uint32_t v, bool chord) {
    const auto key = std::minmax(u, v);
    auto [it, fresh] = index_.try_emplace({key.first, key.second}, edges_.size());
    if (!fresh) {
      // Only a chord shot from both of its ends repeats; a chord never runs along the boundary.
      MSUM_CHECK(chord && edges_[it->second].chord);
      return;
    }
    edges_.push_back({u, v, chord});
  }

  std::vector<RatPoint> points_;
  std::vector<Edge> edges_;
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::size_t> index_;
};

}  // namespace

std::vector<RatRing> trace_faces(const std::vector<Segment>& boundary, const std::vector<Segment>& chords) {
  Subdivision sub;
  sub.add_points(boundary);
  sub.add_points(chords);
  sub.number_points();
  for (const Segment& s : boundary) sub.add_segment(s, false);
  for (const Segment& s : chords) sub.add_segment(s, true);
  return sub.faces();
}

}  // namespace msum::decompose_detail
