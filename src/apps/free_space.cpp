// SPDX-License-Identifier: Apache-2.0
// The closed free space of a configuration space as a planar map, with its connected components.
//
// The map holds the forbidden polygons' boundaries (label 0, so each face knows whether a
// forbidden polygon covers it) and the tight segments (label 1, each once in each direction, so
// that label 1 winds nowhere). Free: the faces of winding 0, every edge (a boundary edge borders
// a free face; a tight edge is free by definition), every vertex, and the isolated tight points.
// Components by union-find over vertices, edges and free faces: an edge joins its two ends and
// the free faces beside it.
#include <algorithm>
#include <cmath>
#include <numeric>

#include "kernel/budget_tick.hpp"
#include "msum/apps.hpp"
#include "msum/kernel_metrics.hpp"

namespace msum {

namespace {

constexpr std::uint32_t kNone = PlanarMap::kNone;

std::vector<WeightedSegment> free_space_segments(const ConfigurationSpace& space) {
  std::vector<WeightedSegment> out;
  auto add_ring = [&](const RatRing& ring) {
    for (std::size_t i = 0; i < ring.size(); ++i) out.push_back({ring[i], ring[(i + 1) % ring.size()], 1, 0});
  };
  for (const RatPolygonWithHoles& p : space.forbidden) {
    add_ring(p.outer);
    for (const RatRing& h : p.holes) add_ring(h);
  }
  for (const auto& [a, b] : space.tight.segments) {
    out.push_back({a, b, 1, 1});
    out.push_back({b, a, 1, 1});
  }
  return out;
}

// A double interval that holds the exact coordinate (RatPoint's bound |fx - x| <= 2^-51 |x|,
// widened; an absolute term for coordinates below the normal range; unbounded when not finite).
void widen(double v, double& lo, double& hi) {
  if (!std::isfinite(v)) {
    lo = -INFINITY;
    hi = INFINITY;
    return;
  }
  const double slack = std::fabs(v) * 0x1p-49 + 1e-300;
  lo = std::min(lo, v - slack);
  hi = std::max(hi, v + slack);
}

struct UnionFind {
  std::vector<std::uint32_t> parent;
  explicit UnionFind(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0u); }
  std::uint32_t find(std::uint32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  }
  void unite(std::uint32_t a, std::uint32_t b) { parent[find(a)] = find(b); }
};

}  // namespace

FreeSpace::FreeSpace(const ConfigurationSpace& space) : tight_points_(space.tight.points) {
  const Stage building("building the free space");
  PlanarMapOptions options;
  options.labels = 2;
  map_ = PlanarMap(free_space_segments(space), options);
  std::sort(tight_points_.begin(), tight_points_.end(), RatPointLess{});

  // A map without segments (no obstacle) still has its unbounded face, free.
  const std::size_t v_count = map_.vertices().size(), e_count = map_.edge_count();
  const std::size_t f_count = std::max<std::size_t>(map_.faces().size(), 1);
  face_free_.assign(f_count, 1);
  for (std::uint32_t f = 0; f < map_.faces().size(); ++f) face_free_[f] = map_.winding(f, 0) <= 0;

  // Union-find over vertices [0, V), edges [V, V + E), faces [V + E, V + E + F).
  UnionFind uf(v_count + e_count + f_count);
  std::vector<char> used(v_count + e_count + f_count, 0);
  const auto& half = map_.halfedges();
  edge_boxes_.resize(e_count);
  for (std::uint32_t e = 0; e < e_count; ++e) {
    detail::budget_tick();
    const std::uint32_t node = static_cast<std::uint32_t>(v_count + e);
    const std::uint32_t u = half[2 * e].origin, w = half[2 * e + 1].origin;
    used[node] = used[u] = used[w] = 1;
    uf.unite(node, u);
    uf.unite(node, w);
    for (std::uint32_t h : {2 * e, 2 * e + 1}) {
      const std::uint32_t f = half[h].face;
      if (face_free_[f]) {
        used[v_count + e_count + f] = 1;
        uf.unite(node, static_cast<std::uint32_t>(v_count + e_count + f));
      }
    }
    Box& box = edge_boxes_[e];
    box = {INFINITY, INFINITY, -INFINITY, -INFINITY};
    for (std::uint32_t x : {u, w}) {
      widen(map_.vertices()[x].fx(), box.lo_x, box.hi_x);
      widen(map_.vertices()[x].fy(), box.lo_y, box.hi_y);
    }
  }
  build_grid();
  if (face_free_[0]) used[v_count + e_count] = 1;  // the unbounded face, even with no edges
  component_.assign(used.size(), kNone);
  std::vector<std::uint32_t> id_of_root(used.size(), kNone);
  for (std::uint32_t x = 0; x < used.size(); ++x) {
    if (!used[x]) continue;
    const std::uint32_t r = uf.find(x);
    if (id_of_root[r] == kNone) id_of_root[r] = components_++;
    component_[x] = id_of_root[r];
  }
}

void FreeSpace::build_grid() {
  if (edge_boxes_.empty()) return;
  double lo_x = INFINITY, lo_y = INFINITY, hi_x = -INFINITY, hi_y = -INFINITY;
  for (const Box& b : edge_boxes_) {
    lo_x = std::min(lo_x, b.lo_x);
    lo_y = std::min(lo_y, b.lo_y);
    hi_x = std::max(hi_x, b.hi_x);
    hi_y = std::max(hi_y, b.hi_y);
  }
  grid_n_ = static_cast<std::uint32_t>(std::clamp(std::sqrt(static_cast<double>(edge_boxes_.size())), 1.0, 1024.0));
  grid_x_ = lo_x;
  grid_y_ = lo_y;
  cell_w_ = std::max((hi_x - lo_x) / grid_n_, 1e-300);
  cell_h_ = std::max((hi_y - lo_y) / grid_n_, 1e-300);
  // Two passes: count, then place (compressed rows).
  auto cells_of = [&](const Box& b, auto&& visit) {
    const std::uint32_t c0 = column(b.lo_x), c1 = column(b.hi_x), r0 = row(b.lo_y), r1 = row(b.hi_y);
    for (std::uint32_t r = r0; r <= r1; ++r)
      for (std::uint32_t c = c0; c <= c1; ++c) visit(r * grid_n_ + c);
  };
  cell_start_.assign(static_cast<std::size_t>(grid_n_) * grid_n_ + 1, 0);
  for (const Box& b : edge_boxes_) cells_of(b, [&](std::uint32_t k) { ++cell_start_[k + 1]; });
  for (std::size_t k = 1; k < cell_start_.size(); ++k) cell_start_[k] += cell_start_[k - 1];
  cell_edges_.resize(cell_start_.back());
  std::vector<std::uint32_t> fill(cell_start_.begin(), cell_start_.end() - 1);
  for (std::uint32_t e = 0; e < edge_boxes_.size(); ++e) cells_of(edge_boxes_[e], [&](std::uint32_t k) { cell_edges_[fill[k]++] = e; });
}

std::uint32_t FreeSpace::column(double x) const {
  const double c = std::floor((x - grid_x_) / cell_w_);
  return static_cast<std::uint32_t>(std::clamp(c, 0.0, static_cast<double>(grid_n_ - 1)));
}

std::uint32_t FreeSpace::row(double y) const {
  const double r = std::floor((y - grid_y_) / cell_h_);
  return static_cast<std::uint32_t>(std::clamp(r, 0.0, static_cast<double>(grid_n_ - 1)));
}

std::vector<std::uint32_t> FreeSpace::edges_near(const RatPoint& a, const RatPoint& b) const {
  std::vector<std::uint32_t> out;
  if (grid_n_ == 0) return out;
  std::vector<char> listed(edge_boxes_.size(), 0);
  // Row by row, the columns the segment's doubles pass through, one column wider on each side
  // (the doubles are within 2^-51 relative of the exact points, far less than a cell; the edge
  // boxes are widened likewise): every edge whose box meets the exact segment is listed.
  const double ax = a.fx(), ay = a.fy(), bx = b.fx(), by = b.fy();
  const std::uint32_t r0 = row(std::min(ay, by)), r1 = row(std::max(ay, by));
  for (std::uint32_t r = r0; r <= r1; ++r) {
    double x_lo = std::min(ax, bx), x_hi = std::max(ax, bx);
    if (ay != by && r0 != r1) {
      const double y_lo = std::max(std::min(ay, by), grid_y_ + r * cell_h_);
      const double y_hi = std::min(std::max(ay, by), grid_y_ + (r + 1) * cell_h_);
      const double xa = ax + (bx - ax) * ((y_lo - ay) / (by - ay)), xb = ax + (bx - ax) * ((y_hi - ay) / (by - ay));
      x_lo = std::max(x_lo, std::min(xa, xb));
      x_hi = std::min(x_hi, std::max(xa, xb));
    }
    const std::uint32_t c0 = column(x_lo) == 0 ? 0 : column(x_lo) - 1;
    const std::uint32_t c1 = std::min(column(x_hi) + 1, grid_n_ - 1);
    for (std::uint32_t c = c0; c <= c1; ++c) {
      const std::uint32_t k = r * grid_n_ + c;
      for (std::uint32_t i = cell_start_[k]; i < cell_start_[k + 1]; ++i) {
        const std::uint32_t e = cell_edges_[i];
        if (!listed[e]) {
          listed[e] = 1;
          out.push_back(e);
        }
      }
    }
  }
  return out;
}

std::uint32_t FreeSpace::face_component(std::uint32_t face) const {
  return component_[map_.vertices().size() + map_.edge_count() + face];
}

std::optional<std::uint32_t> FreeSpace::component(const RatPoint& z) const {
  auto tight = std::lower_bound(tight_points_.begin(), tight_points_.end(), z, RatPointLess{});
  if (tight != tight_points_.end() && *tight == z) {
    return components_ + static_cast<std::uint32_t>(tight - tight_points_.begin());
  }
  const MapLocation where = map_.edge_count() == 0 ? MapLocation{} : map_.locate(z);
  std::uint32_t c = kNone;
  switch (where.kind) {
    case MapLocation::Kind::Vertex: c = component_[where.index]; break;
    case MapLocation::Kind::Edge: c = component_[map_.vertices().size() + where.index]; break;
    case MapLocation::Kind::Face: c = face_component(where.index); break;
  }
  if (c == kNone) return std::nullopt;
  return c;
}

bool FreeSpace::contains(const RatPoint& z) const { return component(z).has_value(); }

// Where [a, b] meets one map edge: a crossing inside the edge, a map vertex, or an end of a
// common part (the edge's own ends are vertices, so an overlap's ends are vertices or a and b).
struct FreeSpace::Cut {
  RatPoint point;
  std::uint32_t edge = 0;
  enum class Kind { Cross, Vertex, Overlap } kind = Kind::Cross;
  std::uint32_t vertex = 0;  // Kind::Vertex
};

// The face the open piece of [from, to] leaving cut point `at` enters, decided at `at` itself:
// across the one edge it crosses there, or between the edges around the vertex it passes
// (PlanarMap::outgoing, exact angles); kAlongEdge when the piece runs along an edge (in the closed
// free space) and kUnknown when `at` tells nothing (an overlap's end that is not a vertex).
std::uint32_t FreeSpace::face_leaving(const Cut* cuts, std::size_t count, const RatPoint& to) const {
  const auto& half = map_.halfedges();
  const RatPoint* v = map_.vertices().data();
  for (std::size_t k = 0; k < count; ++k) {
    const Cut& c = cuts[k];
    if (c.kind == Cut::Kind::Cross) {
      const std::uint32_t h = 2 * c.edge;
      const Sign side = orientation(v[half[h].origin], v[half[h ^ 1u].origin], to);
      return side == Sign::Positive ? half[h].face : half[h ^ 1u].face;
    }
    if (c.kind == Cut::Kind::Vertex) {
      const std::vector<std::uint32_t> around = map_.outgoing(c.vertex);
      const RatPoint& o = v[c.vertex];
      // The first outgoing halfedge at or after the piece's direction; the piece lies in the face
      // on the left of the one before it.
      std::size_t i = 0;
      while (i < around.size() && compare_angle(o, v[half[around[i] ^ 1u].origin], to) == Sign::Negative) ++i;
      if (i < around.size() && compare_angle(o, v[half[around[i] ^ 1u].origin], to) == Sign::Zero) return kAlongEdge;
      return half[around[(i + around.size() - 1) % around.size()]].face;
    }
  }
  return kUnknown;
}

bool FreeSpace::segment_free(const RatPoint& a, const RatPoint& b) const {
  return contains(a) && contains(b) && passage_free(a, b);
}

bool FreeSpace::passage_free(const RatPoint& a, const RatPoint& b) const {
  if (a == b) return true;
  // Cut [a, b] at every point where it meets an edge; between two cuts it crosses no edge, so one
  // face (or an edge it runs along) holds the whole open piece: the one it enters at either end,
  // read off the map there; only a piece with neither end on an edge is located.
  Box query = {INFINITY, INFINITY, -INFINITY, -INFINITY};
  for (const RatPoint* p : {&a, &b}) {
    widen(p->fx(), query.lo_x, query.hi_x);
    widen(p->fy(), query.lo_y, query.hi_y);
  }
  const auto& half = map_.halfedges();
  const RatPoint* v = map_.vertices().data();
  std::vector<Cut> cuts;
  auto add_point = [&](const RatPoint& p, std::uint32_t e) {
    const std::uint32_t o = half[2 * e].origin, t = half[2 * e + 1].origin;
    if (p == v[o] || p == v[t]) {
      cuts.push_back({p, e, Cut::Kind::Vertex, p == v[o] ? o : t});
    } else {
      cuts.push_back({p, e, Cut::Kind::Cross, 0});
    }
  };
  for (const std::uint32_t e : edges_near(a, b)) {
    const Box& box = edge_boxes_[e];
    if (box.hi_x < query.lo_x || box.lo_x > query.hi_x || box.hi_y < query.lo_y || box.lo_y > query.hi_y) continue;
    detail::budget_tick();
    const SegmentIntersection meet = intersect_segments(a, b, v[half[2 * e].origin], v[half[2 * e + 1].origin]);
    if (meet.kind == SegmentMeet::Disjoint) continue;
    if (meet.kind == SegmentMeet::Point) {
      add_point(meet.first, e);
      continue;
    }
    for (const RatPoint* p : {&meet.first, &meet.second}) {
      const std::uint32_t o = half[2 * e].origin, t = half[2 * e + 1].origin;
      if (*p == v[o] || *p == v[t]) {
        cuts.push_back({*p, e, Cut::Kind::Vertex, *p == v[o] ? o : t});
      } else {
        cuts.push_back({*p, e, Cut::Kind::Overlap, 0});
      }
    }
  }
  std::sort(cuts.begin(), cuts.end(), [](const Cut& x, const Cut& y) { return RatPointLess{}(x.point, y.point); });
  // The distinct points along [a, b] (sorted lexicographically, as a and b are), each with its cuts.
  struct Stop {
    RatPoint point;
    std::size_t first = 0, count = 0;  // into cuts
  };
  std::vector<Stop> stops;
  const bool forward = RatPointLess{}(a, b);
  const RatPoint& lo = forward ? a : b;
  const RatPoint& hi = forward ? b : a;
  if (cuts.empty() || !(cuts.front().point == lo)) stops.push_back({lo, 0, 0});
  for (std::size_t i = 0; i < cuts.size();) {
    std::size_t j = i;
    while (j < cuts.size() && cuts[j].point == cuts[i].point) ++j;
    stops.push_back({cuts[i].point, i, j - i});
    i = j;
  }
  if (!(stops.back().point == hi)) stops.push_back({hi, cuts.size(), 0});
  std::vector<RatPoint> unresolved;
  for (std::size_t i = 0; i + 1 < stops.size(); ++i) {
    std::uint32_t face = face_leaving(cuts.data() + stops[i].first, stops[i].count, hi);
    if (face == kUnknown) face = face_leaving(cuts.data() + stops[i + 1].first, stops[i + 1].count, lo);
    if (face == kUnknown) {
      // Both ends inside faces or at the ends of an edge's common part with [a, b]: along that
      // edge when both ends are on the same one, else located.
      bool along = false;
      for (std::size_t x = 0; x < stops[i].count && !along; ++x)
        for (std::size_t y = 0; y < stops[i + 1].count && !along; ++y)
          along = cuts[stops[i].first + x].edge == cuts[stops[i + 1].first + y].edge;
      if (!along) unresolved.push_back(midpoint(stops[i].point, stops[i + 1].point));
      continue;
    }
    if (face != kAlongEdge && !face_free_[face]) return false;
  }
  if (unresolved.empty()) return true;
  const std::vector<MapLocation> where =
      unresolved.size() == 1 ? std::vector<MapLocation>{map_.locate(unresolved[0])} : map_.locate(unresolved);
  for (const MapLocation& m : where) {
    if (m.kind == MapLocation::Kind::Face && !face_free_[m.index]) return false;
  }
  return true;
}

std::vector<RatPoint> FreeSpace::component_vertices(std::uint32_t c) const {
  std::vector<RatPoint> out;
  for (std::uint32_t v = 0; v < map_.vertices().size(); ++v) {
    if (component_[v] == c) out.push_back(map_.vertices()[v]);
  }
  if (c >= components_ && c - components_ < tight_points_.size()) out.push_back(tight_points_[c - components_]);
  return out;
}

std::vector<std::optional<std::pair<RatPoint, RatPoint>>> FreeSpace::component_corners(std::uint32_t c) const {
  std::vector<std::optional<std::pair<RatPoint, RatPoint>>> out;
  const auto& half = map_.halfedges();
  for (std::uint32_t v = 0; v < map_.vertices().size(); ++v) {
    if (component_[v] != c) continue;
    const std::vector<std::uint32_t> around = map_.outgoing(v);
    bool plain = around.size() == 2;
    for (std::uint32_t h : around) plain = plain && map_.forward(h / 2, 1) == 0 && map_.backward(h / 2, 1) == 0;
    if (plain) {
      out.emplace_back(std::pair{map_.vertices()[half[around[0] ^ 1u].origin], map_.vertices()[half[around[1] ^ 1u].origin]});
    } else {
      out.emplace_back(std::nullopt);
    }
  }
  if (c >= components_ && c - components_ < tight_points_.size()) out.emplace_back(std::nullopt);
  return out;
}

bool FreeSpace::component_unbounded(std::uint32_t c) const { return face_component(0) == c; }

template <class Keep>
RatPolygonSet FreeSpace::region_where(Keep keep) const {
  std::vector<char> in(map_.faces().size(), 0);
  bool any = false;
  for (std::uint32_t f = 1; f < map_.faces().size(); ++f) any |= (in[f] = face_free_[f] && keep(face_component(f))) != 0;
  if (!any) return {};
  return map_.region_polygons(in);
}

// Edges with no free face on either side (tight edges) in kept components, and the isolated tight
// points of kept components.
template <class Keep>
PointsAndSegments FreeSpace::degenerate_where(Keep keep) const {
  const std::size_t v_count = map_.vertices().size();
  std::vector<char> edge_in(map_.edge_count(), 0), vertex_in(v_count, 0);
  const auto& half = map_.halfedges();
  for (std::uint32_t e = 0; e < edge_in.size(); ++e) {
    edge_in[e] = keep(component_[v_count + e]) && !face_free_[half[2 * e].face] && !face_free_[half[2 * e + 1].face];
  }
  PointsAndSegments out = map_.points_and_segments(edge_in, vertex_in);
  for (std::uint32_t k = 0; k < tight_points_.size(); ++k) {
    if (keep(components_ + k)) out.points.push_back(tight_points_[k]);
  }
  std::sort(out.points.begin(), out.points.end(), RatPointLess{});
  return out;
}

RatPolygonSet FreeSpace::component_region(std::uint32_t c) const {
  return region_where([c](std::uint32_t k) { return k == c; });
}

PointsAndSegments FreeSpace::component_degenerate(std::uint32_t c) const {
  return degenerate_where([c](std::uint32_t k) { return k == c; });
}

RatPolygonSet FreeSpace::enclosed_region() const {
  const std::uint32_t outside = face_component(0);
  return region_where([outside](std::uint32_t k) { return k != outside; });
}

PointsAndSegments FreeSpace::enclosed_degenerate() const {
  const std::uint32_t outside = face_component(0);
  return degenerate_where([outside](std::uint32_t k) { return k != outside && k != kNone; });
}

namespace {

mpq_class dot(const RatPoint& a, const RatPoint& b) { return a.x() * b.x() + a.y() * b.y(); }
mpq_class cross2(const RatPoint& a, const RatPoint& b) { return a.x() * b.y() - a.y() * b.x(); }

// The point of [a, b] nearest z, exactly (the projection clamped to the segment).
RatPoint nearest_on_segment(const RatPoint& z, const RatPoint& a, const RatPoint& b) {
  const RatPoint ab = b - a, az = z - a;
  const mpq_class t = dot(az, ab), len2 = dot(ab, ab);
  if (sgn(t) <= 0) return a;
  if (t >= len2) return b;
  const mpq_class s = t / len2;
  return RatPoint(a.x() + s * ab.x(), a.y() + s * ab.y());
}

mpq_class distance2(const RatPoint& a, const RatPoint& b) {
  const RatPoint d = a - b;
  return dot(d, d);
}

}  // namespace

RatPoint FreeSpace::nearest(const RatPoint& z) const {
  if (contains(z)) return z;
  std::optional<RatPoint> best;
  mpq_class best2;
  auto offer = [&](RatPoint p) {
    mpq_class d2 = distance2(p, z);
    if (!best || d2 < best2 || (d2 == best2 && RatPointLess{}(p, *best))) {
      best = std::move(p);
      best2 = std::move(d2);
    }
  };
  const auto& half = map_.halfedges();
  for (std::uint32_t e = 0; e < map_.edge_count(); ++e) {
    detail::budget_tick();
    offer(nearest_on_segment(z, map_.vertices()[half[2 * e].origin], map_.vertices()[half[2 * e + 1].origin]));
  }
  for (const RatPoint& p : tight_points_) offer(p);
  MSUM_CHECK(best.has_value());  // z is not free, so some forbidden polygon, and its boundary, exists
  return *best;
}

std::optional<mpq_class> FreeSpace::first_free_along(const RatPoint& z, const RatPoint& d) const {
  if (contains(z)) return mpq_class(0);
  std::optional<mpq_class> best;
  auto offer = [&](mpq_class t) {
    if (sgn(t) < 0) return;
    if (!best || t < *best) best = std::move(t);
  };
  const mpq_class d2 = dot(d, d);
  const auto& half = map_.halfedges();
  for (std::uint32_t e = 0; e < map_.edge_count(); ++e) {
    detail::budget_tick();
    const RatPoint& a = map_.vertices()[half[2 * e].origin];
    const RatPoint& b = map_.vertices()[half[2 * e + 1].origin];
    const RatPoint ab = b - a, az = a - z;
    const mpq_class denom = cross2(d, ab);
    if (sgn(denom) != 0) {
      // z + t d = a + s (b - a): t = (az x ab) / (d x ab), s = (az x d) / (d x ab).
      const mpq_class s = cross2(az, d) / denom;
      if (sgn(s) >= 0 && s <= 1) offer(cross2(az, ab) / denom);
    } else if (sgn(cross2(az, d)) == 0) {  // along the ray's line: its nearer end
      const mpq_class ta = dot(az, d) / d2, tb = dot(b - z, d) / d2;
      offer(ta < tb ? ta : tb);
    }
  }
  for (const RatPoint& p : tight_points_) {
    const RatPoint zp = p - z;
    if (sgn(cross2(zp, d)) == 0) offer(dot(zp, d) / d2);
  }
  return best;
}

}  // namespace msum
