// SPDX-License-Identifier: Apache-2.0
// The union of two regions from their boundaries, by classifying edges instead of building faces.
//
// This is the merge step of the divide-and-conquer union (paper Section 2, Remark 1) without a
// planar map. A region is given by its boundary rings (interior on the left, rings meeting only
// at common vertices). The union's boundary consists of the edges of each boundary that lie
// outside the other region, plus the edges the two share running the same way; shared edges
// running opposite ways separate two covered sides and go.
//
//  1. Cut: an edge of A whose box meets the box of no edge of B touches B nowhere, so it lies
//     wholly inside B or wholly outside. Only the others (found by a sweep over the boxes of
//     the edges near the other region's box) are cut at their mutual crossings (split_segments,
//     pairs of A and B only), so a merge costs about the part where the boundaries meet, not
//     its size.
//  2. Classify every cut edge of one boundary alone against the other region:
//     - at a vertex on the other boundary, by the wedge test: the edge runs inside B exactly when
//       the first edge of B clockwise from it around that vertex leaves the vertex (B's interior
//       lies counter-clockwise of its outgoing edges); directions come from the supporting lines,
//       so the tests stay on input-sized integers;
//     - elsewhere the edge and its neighbours along A share one status up to the next vertex on B
//       (a union-find over the vertices off B); a group takes it from a vertex outside B's box,
//       from a wedge test at one of its ends on B, or else from one exact ray-parity test against
//       all of B's edges.
//     A run of uncut edges has the status of the vertex where it starts; a ring with no cut edge
//     is outside when no edge meets B's box, else by one parity test.
//  3. Chain the kept edges and the kept runs into closed rings, joining collinear pieces across
//     vertices that no other kept edge touches.
// Every test is an exact predicate. Cost: sorting the w boxes near the other region and scanning
// their pairs that overlap in x (at most 64 w + 1024 steps, then every one of them is cut), the
// split of the c edges cut (split_segments: box scan or sweep), linear work, and one O(|B|)
// parity test per group that touches B nowhere.
#include <algorithm>
#include <cmath>
#include <optional>

#include "arrangement/split_segments.hpp"
#include "msum/arrangement.hpp"
#include "msum/error.hpp"

namespace msum {

namespace {

constexpr std::uint32_t kNone = UINT32_MAX;

struct Bounds {
  double xlo = INFINITY, xhi = -INFINITY, ylo = INFINITY, yhi = -INFINITY;
  bool filterable = true;  // every point's approximation is within 2^-51 relative
};

// The points' box, widened past the approximation error (relative 2^-40, as exact_box.cpp).
Bounds bounds_of(const SupportedRings& rings) {
  Bounds b;
  for (const SupportedVertex& v : rings.vertices) {
    b.filterable = b.filterable && v.point.filterable();
    b.xlo = std::min(b.xlo, v.point.fx());
    b.xhi = std::max(b.xhi, v.point.fx());
    b.ylo = std::min(b.ylo, v.point.fy());
    b.yhi = std::max(b.yhi, v.point.fy());
  }
  const double mx = (std::fabs(b.xlo) + std::fabs(b.xhi)) * 0x1p-40 + 0x1p-1000;
  const double my = (std::fabs(b.ylo) + std::fabs(b.yhi)) * 0x1p-40 + 0x1p-1000;
  b.xlo -= mx;
  b.xhi += mx;
  b.ylo -= my;
  b.yhi += my;
  return b;
}

// A bound below / above a coordinate past its approximation error (2^-51 relative; 2^-49 leaves room).
double down(double v) { return v - std::fabs(v) * 0x1p-49 - 0x1p-1000; }
double up(double v) { return v + std::fabs(v) * 0x1p-49 + 0x1p-1000; }

// Could segment pq meet the box? (Its own box, widened by its approximation error.)
bool may_meet(const RatPoint& p, const RatPoint& q, const Bounds& b) {
  const double e = 0x1p-49;
  const double xlo = std::min(p.fx(), q.fx()), xhi = std::max(p.fx(), q.fx());
  const double ylo = std::min(p.fy(), q.fy()), yhi = std::max(p.fy(), q.fy());
  return !(xhi + std::fabs(xhi) * e < b.xlo || xlo - std::fabs(xlo) * e > b.xhi || yhi + std::fabs(yhi) * e < b.ylo ||
           ylo - std::fabs(ylo) * e > b.yhi);
}

// Is p certainly outside the box (so outside the region the box encloses)?
bool outside(const RatPoint& p, const Bounds& b) {
  return p.fx() < b.xlo || p.fx() > b.xhi || p.fy() < b.ylo || p.fy() > b.yhi;
}

std::uint32_t next_in_ring(const SupportedRings& rings, std::uint32_t r, std::uint32_t k) {
  return k + 1 < rings.starts[r + 1] ? k + 1 : rings.starts[r];
}

// Exact: is q (on no edge of the rings) inside the region they bound? Parity of the edges that
// cross the ray from q to the west, half-open in y.
bool inside_region(const RatPoint& q, const SupportedRings& rings, const std::vector<const RatPoint*>& lines) {
  bool in = false;
  // Points are filterable here (checked by the caller): an edge whose ends are both certainly
  // above q, below it or east of it is decided on doubles.
  const double ylo = down(q.fy()), yhi = up(q.fy()), xhi = up(q.fx());
  for (std::uint32_t r = 0; r + 1 < rings.starts.size(); ++r) {
    for (std::uint32_t k = rings.starts[r]; k < rings.starts[r + 1]; ++k) {
      const SupportedVertex& s = rings.vertices[k];
      const RatPoint& t = rings.vertices[next_in_ring(rings, r, k)].point;
      const double sy = down(s.point.fy()), ty = down(t.fy());
      if (sy > yhi && ty > yhi) continue;
      if (up(s.point.fy()) < ylo && up(t.fy()) < ylo) continue;
      if (down(s.point.fx()) > xhi && down(t.fx()) > xhi) continue;
      const bool above_s = compare_y(s.point, q) == Sign::Positive, above_t = compare_y(t, q) == Sign::Positive;
      if (above_s == above_t) continue;
      if (s.point.fx() > q.fx() && t.fx() > q.fx() && compare_x(s.point, q) == Sign::Positive &&
          compare_x(t, q) == Sign::Positive) {
        continue;  // east of q
      }
      // The edge runs s -> t along its line: q is east of an upward edge when on its right.
      const Sign side = orientation(*lines[s.line0], *lines[s.line1], q);
      MSUM_CHECK(side != Sign::Zero);
      if ((side == Sign::Negative) == above_t) in = !in;
    }
  }
  return in;
}

struct UnionFind {
  std::vector<std::uint32_t> parent;
  void reset(std::size_t n) {
    parent.resize(n);
    for (std::uint32_t i = 0; i < n; ++i) parent[i] = i;
  }
  std::uint32_t find(std::uint32_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  }
  void unite(std::uint32_t a, std::uint32_t b) { parent[find(a)] = find(b); }
};

// A direction from a vertex along one of its edges: the vector d1 - d0.
struct Ray {
  const RatPoint *d0, *d1;
};

// One merge; reused from merge to merge through a RegionUnionWorkspace, so that its arrays keep
// their storage.
class RegionUnion {
 public:
  std::optional<SupportedRings> run(const SupportedRings& a, const SupportedRings& b,
                                    const std::vector<const RatPoint*>& lines, CutSize* cut) {
    parts_[0] = &a;
    parts_[1] = &b;
    lines_ = &lines;
    segments_.clear();
    elements_.clear();
    untouched_[0].clear();
    untouched_[1].clear();
    bounds_[0] = bounds_of(*parts_[0]);
    bounds_[1] = bounds_of(*parts_[1]);
    if (!bounds_[0].filterable || !bounds_[1].filterable) return std::nullopt;  // boxes unreliable
    cut_near_edges();
    if (cut) *cut = {split_.vertices.size(), split_.edges.size()};
    index_vertices();
    for (std::uint32_t side = 0; side < 2; ++side) classify(side);
    collect_kept_edges();
    collect_runs();
    SupportedRings out = chain();
    split_ = {};  // its points are in `out` now; not kept for the next merge
    return out;
  }

 private:
  const SupportedRings* parts_[2] = {nullptr, nullptr};
  const std::vector<const RatPoint*>* lines_ = nullptr;
  Bounds bounds_[2];
  std::vector<std::uint32_t> pool_index_[2];  // per ring vertex: its pool point, or kNone
  std::vector<char> cut_[2];                  // per ring vertex: its outgoing edge is cut
  std::vector<detail::IndexedSegment> segments_;
  detail::SplitResult split_;
  std::vector<std::uint32_t> incident_first_, incident_;  // edges at each vertex (CSR)
  std::vector<char> on_[2];                               // vertex lies on boundary `side`
  std::vector<char> inside_;                              // single-side edge lies inside the other region
  std::vector<std::int8_t> vertex_inside_[2];  // vertex of `side` off the other boundary: inside it?

  // An element of the output: a kept cut edge, or a kept run of uncut ring edges.
  struct Element {
    std::uint32_t from, to;  // vertices of the split
    std::uint32_t side = 0, first = kNone, end = kNone;  // run: ring vertices first .. end (cyclic)
    std::uint32_t ring = 0;
    std::uint32_t line0 = 0, line1 = 0;  // kept edge: its line, in its direction
  };
  std::vector<Element> elements_;
  std::vector<std::uint32_t> untouched_[2];  // rings with no cut edge outside the other region, copied
  struct EdgeBox {
    double xlo, xhi, ylo, yhi;
    std::uint32_t side, k;
  };
  static constexpr std::size_t kFewBoxes = 16;  // below this on one side, pairs are tested directly
  std::vector<EdgeBox> boxes_;
  UnionFind groups_;
  std::vector<std::int8_t> status_;
  std::vector<std::uint32_t> out_first_, out_list_, fill_, cursor_, ring_;
  std::vector<char> used_;

  std::uint32_t direction(std::uint32_t e, std::uint32_t side) const {
    const std::uint32_t* c = &split_.counts[(e * 2 + side) * 2];
    MSUM_CHECK(c[0] + c[1] <= 1);  // a boundary has no overlapping edges
    return c[0] ? 1 : c[1] ? 2 : 0;  // 0: not on this side; 1: u -> v; 2: v -> u
  }

  // Marks the edges to cut: those whose box meets the box of an edge of the other side (a
  // sweep over the edges that meet the other region's box), then cuts them.
  void cut_near_edges() {
    std::vector<EdgeBox>& boxes = boxes_;
    boxes.clear();
    for (std::uint32_t side = 0; side < 2; ++side) {
      const SupportedRings& rings = *parts_[side];
      const Bounds& other = bounds_[1 - side];
      cut_[side].assign(rings.vertices.size(), 0);
      for (std::uint32_t r = 0; r + 1 < rings.starts.size(); ++r) {
        for (std::uint32_t k = rings.starts[r]; k < rings.starts[r + 1]; ++k) {
          const RatPoint &p = rings.vertices[k].point, &q = rings.vertices[next_in_ring(rings, r, k)].point;
          if (!may_meet(p, q, other)) continue;
          boxes.push_back({down(std::min(p.fx(), q.fx())), up(std::max(p.fx(), q.fx())), down(std::min(p.fy(), q.fy())),
                           up(std::max(p.fy(), q.fy())), side, k});
        }
      }
    }
    const auto first_of_b = static_cast<std::size_t>(
        std::find_if(boxes.begin(), boxes.end(), [](const EdgeBox& e) { return e.side == 1; }) - boxes.begin());
    const std::size_t small = std::min(first_of_b, boxes.size() - first_of_b);
    if (small <= kFewBoxes) {
      // One side has few edges here (a sum inserted into a group): test them against every box
      // of the other side, without sorting.
      for (std::size_t i = 0; i < first_of_b; ++i) {
        for (std::size_t j = first_of_b; j < boxes.size(); ++j) {
          const EdgeBox &e = boxes[i], &f = boxes[j];
          if (f.xlo > e.xhi || f.xhi < e.xlo || f.ylo > e.yhi || f.yhi < e.ylo) continue;
          cut_[0][e.k] = 1;
          cut_[1][f.k] = 1;
        }
      }
      cut_edges();
      return;
    }
    std::sort(boxes.begin(), boxes.end(), [](const EdgeBox& a, const EdgeBox& b) { return a.xlo < b.xlo; });
    // The scan costs one step per pair of boxes overlapping in x: quadratic for many long edges.
    // Past 64 steps per box it stops and cuts every edge near the other region's box instead
    // (the split then picks its own pair search: split_segments.cpp, use_sweep).
    const std::size_t budget = 64 * boxes.size() + 1024;
    std::size_t steps = 0;
    for (std::size_t i = 0; i < boxes.size() && steps <= budget; ++i) {
      const EdgeBox& e = boxes[i];
      for (std::size_t j = i + 1; j < boxes.size() && boxes[j].xlo <= e.xhi; ++j) {
        ++steps;
        const EdgeBox& f = boxes[j];
        if (f.side == e.side || f.ylo > e.yhi || f.yhi < e.ylo) continue;
        cut_[e.side][e.k] = 1;
        cut_[f.side][f.k] = 1;
      }
    }
    if (steps > budget) {
      for (const EdgeBox& e : boxes) cut_[e.side][e.k] = 1;
    }
    cut_edges();
  }

  // Cuts the marked edges at their crossings (split_segments).
  void cut_edges() {
    std::vector<RatPoint> pool;
    for (std::uint32_t side = 0; side < 2; ++side) {
      const SupportedRings& rings = *parts_[side];
      pool_index_[side].assign(rings.vertices.size(), kNone);
      for (std::uint32_t r = 0; r + 1 < rings.starts.size(); ++r) {
        for (std::uint32_t k = rings.starts[r]; k < rings.starts[r + 1]; ++k) {
          if (!cut_[side][k]) continue;
          const std::uint32_t n = next_in_ring(rings, r, k);
          for (std::uint32_t v : {k, n}) {
            if (pool_index_[side][v] != kNone) continue;
            pool_index_[side][v] = static_cast<std::uint32_t>(pool.size());
            pool.push_back(rings.vertices[v].point);
          }
          const SupportedVertex& s = rings.vertices[k];
          segments_.push_back({pool_index_[side][k], pool_index_[side][n], 1, side, s.line0, s.line1, side});
        }
      }
    }
    split_ = detail::split_segments(std::move(pool), segments_, PlanarMapOptions{2, false}, lines_, true);
  }

  void index_vertices() {
    const std::size_t nv = split_.vertices.size();
    incident_first_.assign(nv + 1, 0);
    for (const detail::SplitEdge& e : split_.edges) {
      ++incident_first_[e.u + 1];
      ++incident_first_[e.v + 1];
    }
    for (std::size_t v = 0; v < nv; ++v) incident_first_[v + 1] += incident_first_[v];
    incident_.resize(incident_first_[nv]);
    fill_.assign(incident_first_.begin(), incident_first_.end() - 1);
    for (std::uint32_t e = 0; e < split_.edges.size(); ++e) {
      incident_[fill_[split_.edges[e].u]++] = e;
      incident_[fill_[split_.edges[e].v]++] = e;
    }
    for (std::uint32_t side = 0; side < 2; ++side) {
      on_[side].assign(nv, 0);
      for (std::uint32_t e = 0; e < split_.edges.size(); ++e) {
        if (direction(e, side) == 0) continue;
        on_[side][split_.edges[e].u] = 1;
        on_[side][split_.edges[e].v] = 1;
      }
    }
    inside_.assign(split_.edges.size(), 0);
  }

  // The ray from vertex w along edge e, from the edge's supporting line.
  Ray ray(std::uint32_t w, std::uint32_t e) const {
    const detail::SplitEdge& edge = split_.edges[e];
    const detail::IndexedSegment& s = segments_[edge.support];
    const bool line_forward = direction(e, s.label) == 1;  // the line runs u -> v
    const RatPoint *l0 = (*lines_)[s.line0], *l1 = (*lines_)[s.line1];
    return (w == edge.u) == line_forward ? Ray{l0, l1} : Ray{l1, l0};
  }

  // Wedge test at w (a vertex on boundary `other`): does edge e leave w into the other region?
  bool enters(std::uint32_t w, std::uint32_t e, std::uint32_t other) const {
    const Ray r = ray(w, e);
    std::uint32_t below = kNone, highest = kNone;  // by angle from (1, 0): the largest under r's, the largest
    Ray below_ray{}, highest_ray{};
    for (std::uint32_t i = incident_first_[w]; i < incident_first_[w + 1]; ++i) {
      const std::uint32_t f = incident_[i];
      if (direction(f, other) == 0) continue;
      const Ray g = ray(w, f);
      if (highest == kNone || compare_direction(*g.d0, *g.d1, *highest_ray.d0, *highest_ray.d1) == Sign::Positive) {
        highest = f;
        highest_ray = g;
      }
      if (compare_direction(*g.d0, *g.d1, *r.d0, *r.d1) == Sign::Negative &&
          (below == kNone || compare_direction(*g.d0, *g.d1, *below_ray.d0, *below_ray.d1) == Sign::Positive)) {
        below = f;
        below_ray = g;
      }
    }
    MSUM_CHECK(highest != kNone);
    const std::uint32_t f = below != kNone ? below : highest;  // the first one clockwise from r
    const bool leaves = (direction(f, other) == 1) == (split_.edges[f].u == w);
    return leaves;
  }

  // inside_[e] for the edges of `side` alone: do they lie inside the other region?
  void classify(std::uint32_t side) {
    const std::uint32_t other = 1 - side;
    const std::vector<char>& on_other = on_[other];
    const std::size_t nv = split_.vertices.size();
    UnionFind& groups = groups_;
    groups.reset(nv);
    auto alone = [&](std::uint32_t e) { return direction(e, side) != 0 && direction(e, other) == 0; };
    for (std::uint32_t e = 0; e < split_.edges.size(); ++e) {
      const detail::SplitEdge& edge = split_.edges[e];
      if (alone(e) && !on_other[edge.u] && !on_other[edge.v]) groups.unite(edge.u, edge.v);
    }
    std::vector<std::int8_t>& status = status_;  // per group root: -1 unknown, 0 outside, 1 inside
    status.assign(nv, -1);
    for (std::uint32_t v = 0; v < nv; ++v) {
      if (on_[side][v] && !on_other[v] && outside(split_.vertices[v], bounds_[other])) status[groups.find(v)] = 0;
    }
    for (std::uint32_t e = 0; e < split_.edges.size(); ++e) {
      if (!alone(e)) continue;
      const detail::SplitEdge& edge = split_.edges[e];
      if (on_other[edge.u] == on_other[edge.v]) continue;
      const std::uint32_t w = on_other[edge.u] ? edge.u : edge.v, o = w == edge.u ? edge.v : edge.u;
      std::int8_t& s = status[groups.find(o)];
      if (s < 0) s = enters(w, e, other) ? 1 : 0;
    }
    for (std::uint32_t e = 0; e < split_.edges.size(); ++e) {
      if (!alone(e)) continue;
      const detail::SplitEdge& edge = split_.edges[e];
      if (on_other[edge.u] && on_other[edge.v]) {
        inside_[e] = enters(edge.u, e, other);
        continue;
      }
      const std::uint32_t o = on_other[edge.u] ? edge.v : edge.u;
      std::int8_t& s = status[groups.find(o)];
      if (s < 0) s = inside_region(split_.vertices[o], *parts_[other], *lines_) ? 1 : 0;
      inside_[e] = s == 1;
    }
    vertex_inside_[side].assign(nv, -1);
    for (std::uint32_t v = 0; v < nv; ++v) {
      if (on_[side][v] && !on_other[v]) vertex_inside_[side][v] = status[groups.find(v)];
    }
  }

  void collect_kept_edges() {
    for (std::uint32_t e = 0; e < split_.edges.size(); ++e) {
      const std::uint32_t d0 = direction(e, 0), d1 = direction(e, 1);
      std::uint32_t d = 0;
      if (d0 && d1) {
        d = d0 == d1 ? d0 : 0;  // shared: once when both run the same way, else both sides covered
      } else {
        d = inside_[e] ? 0 : d0 | d1;
      }
      if (d == 0) continue;
      const detail::SplitEdge& edge = split_.edges[e];
      const detail::IndexedSegment& s = segments_[edge.support];  // runs the kept way
      Element el{d == 1 ? edge.u : edge.v, d == 1 ? edge.v : edge.u};
      el.line0 = s.line0;
      el.line1 = s.line1;
      elements_.push_back(el);
    }
  }

  // Runs of uncut edges between cut edges, kept when outside the other region: a run touches
  // the other boundary nowhere (its boxes meet none of the other's edges), so it lies on one
  // side, that of the vertex where it starts (off the other boundary for the same reason).
  // Rings with no cut edge are kept when outside: certainly so when no edge meets the other
  // region's box, else by one exact parity test.
  void collect_runs() {
    for (std::uint32_t side = 0; side < 2; ++side) {
      const SupportedRings& rings = *parts_[side];
      const std::vector<char>& cut = cut_[side];
      for (std::uint32_t r = 0; r + 1 < rings.starts.size(); ++r) {
        const std::uint32_t first = rings.starts[r], end = rings.starts[r + 1];
        if (std::none_of(cut.begin() + first, cut.begin() + end, [](char c) { return c != 0; })) {
          if (!ring_inside_other(side, r)) untouched_[side].push_back(r);
          continue;
        }
        for (std::uint32_t k = first; k < end; ++k) {
          const std::uint32_t prev = k == first ? end - 1 : k - 1;
          if (cut[k] || !cut[prev]) continue;  // a run starts after a cut edge
          const std::uint32_t from = split_.pool_vertex[pool_index_[side][k]];
          const std::int8_t inside = vertex_inside_[side][from];
          MSUM_CHECK(inside >= 0);
          if (inside) continue;
          std::uint32_t j = k;
          while (!cut[j]) j = next_in_ring(rings, r, j);
          Element el{from, split_.pool_vertex[pool_index_[side][j]]};
          el.side = side;
          el.first = k;
          el.end = j;
          el.ring = r;
          elements_.push_back(el);
        }
      }
    }
  }

  // A ring of `side` none of whose edges is cut lies inside the other region or outside it.
  bool ring_inside_other(std::uint32_t side, std::uint32_t r) const {
    const SupportedRings& rings = *parts_[side];
    const Bounds& other = bounds_[1 - side];
    bool meets_box = false;
    for (std::uint32_t k = rings.starts[r]; k < rings.starts[r + 1] && !meets_box; ++k) {
      meets_box = may_meet(rings.vertices[k].point, rings.vertices[next_in_ring(rings, r, k)].point, other);
    }
    return meets_box && inside_region(rings.vertices[rings.starts[r]].point, *parts_[1 - side], *lines_);
  }

  // At least as many vertices as the result has: one per kept edge, the runs' and the untouched rings'.
  std::size_t output_bound() const {
    std::size_t n = 0;
    for (const Element& el : elements_) {
      if (el.first == kNone) {
        ++n;
      } else {
        const SupportedRings& rings = *parts_[el.side];
        n += el.end > el.first ? el.end - el.first : el.end + rings.starts[el.ring + 1] - rings.starts[el.ring] - el.first;
      }
    }
    for (std::uint32_t side = 0; side < 2; ++side) {
      for (std::uint32_t r : untouched_[side]) n += parts_[side]->starts[r + 1] - parts_[side]->starts[r];
    }
    return n;
  }

  // Are kept edges `in` then `out` collinear across their common vertex?
  bool straight(const Element& in, const Element& out) const {
    if (in.first != kNone || out.first != kNone) return false;
    if (in.line0 == out.line0 && in.line1 == out.line1) return true;  // pieces of one edge
    return cross_sign(*(*lines_)[in.line0], *(*lines_)[in.line1], *(*lines_)[out.line0], *(*lines_)[out.line1]) == Sign::Zero;
  }

  SupportedRings chain() {
    SupportedRings out;
    out.vertices.reserve(output_bound());  // no doubling: the largest merges set the peak memory
    const std::size_t nv = split_.vertices.size();
    std::vector<std::uint32_t>&out_first = out_first_, &out_list = out_list_, &cursor = cursor_, &ring = ring_;
    out_first.assign(nv + 1, 0);
    out_list.resize(elements_.size());
    for (const Element& el : elements_) ++out_first[el.from + 1];
    for (std::size_t v = 0; v < nv; ++v) out_first[v + 1] += out_first[v];
    fill_.assign(out_first.begin(), out_first.end() - 1);
    for (std::uint32_t i = 0; i < elements_.size(); ++i) out_list[fill_[elements_[i].from]++] = i;
    cursor.assign(out_first.begin(), out_first.end() - 1);  // next unused element
    std::vector<char>& used = used_;
    used.assign(elements_.size(), 0);
    for (std::uint32_t start = 0; start < elements_.size(); ++start) {
      if (used[start]) continue;
      ring.clear();
      std::uint32_t cur = start;
      for (;;) {
        used[cur] = 1;
        ring.push_back(cur);
        const std::uint32_t w = elements_[cur].to;
        while (cursor[w] < out_first[w + 1] && used[out_list[cursor[w]]]) ++cursor[w];
        if (cursor[w] == out_first[w + 1]) break;
        cur = out_list[cursor[w]];
      }
      MSUM_CHECK(elements_[ring.back()].to == elements_[start].from);  // kept edges balance at every vertex
      emit_ring(ring, out_first, out);
    }
    for (std::uint32_t side = 0; side < 2; ++side) {
      const SupportedRings& rings = *parts_[side];
      for (std::uint32_t r : untouched_[side]) {
        out.vertices.insert(out.vertices.end(), rings.vertices.begin() + rings.starts[r],
                            rings.vertices.begin() + rings.starts[r + 1]);
        out.starts.push_back(static_cast<std::uint32_t>(out.vertices.size()));
        out.groups.push_back(0);
      }
    }
    return out;
  }

  void emit_ring(const std::vector<std::uint32_t>& ring, const std::vector<std::uint32_t>& out_first,
                 SupportedRings& out) const {
    const std::size_t n = ring.size();
    // Is the start vertex of ring[k] a straight joint (one kept edge leaves it, collinear)?
    auto joint = [&](std::size_t k) {
      const Element& el = elements_[ring[k]];
      return out_first[el.from + 1] - out_first[el.from] == 1 && straight(elements_[ring[(k + n - 1) % n]], el);
    };
    std::size_t start = 0;
    while (start < n && joint(start)) ++start;
    MSUM_CHECK(start < n);
    const std::size_t before = out.vertices.size();
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t k = (start + i) % n;
      const Element& el = elements_[ring[k]];
      if (el.first != kNone) {
        const SupportedRings& rings = *parts_[el.side];
        std::uint32_t j = el.first;
        do {
          out.vertices.push_back(rings.vertices[j]);
          j = next_in_ring(rings, el.ring, j);
        } while (j != el.end);
      } else if (!joint(k)) {
        out.vertices.push_back({split_.vertices[el.from], el.line0, el.line1});
      }
    }
    MSUM_CHECK(out.vertices.size() - before >= 3);
    out.starts.push_back(static_cast<std::uint32_t>(out.vertices.size()));
    out.groups.push_back(0);
  }
};

}  // namespace

struct RegionUnionWorkspace::Impl {
  RegionUnion merge;
};
RegionUnionWorkspace::RegionUnionWorkspace() : impl_(std::make_unique<Impl>()) {}
RegionUnionWorkspace::~RegionUnionWorkspace() = default;

std::optional<SupportedRings> unite_regions(const SupportedRings& a, const SupportedRings& b,
                                            const std::vector<const RatPoint*>& line_points, CutSize* cut,
                                            RegionUnionWorkspace* workspace) {
  if (workspace) return workspace->impl().merge.run(a, b, line_points, cut);
  RegionUnion merge;
  return merge.run(a, b, line_points, cut);
}

}  // namespace msum
