// SPDX-License-Identifier: Apache-2.0
// P + q for an operand q without interior: a point (a translate of P) or a segment (P's convex
// pieces swept along it and united, paper Section 2 with a two-vertex Q).
//
// The segment's tight set: int(P) + q is not the union of the open sums int(P_i + q), because a
// segment has no interior of its own: z - q may lie along a chord between two pieces (inside P)
// while meeting neither piece's interior. So each candidate of the sums' arrangement that lies in
// no open sum is decided by an exact test of the segment z - q against int(P).
#include <algorithm>
#include <chrono>
#include <optional>

#include "decompose/rational_slab.hpp"
#include "msum/decompose.hpp"
#include "msum/boolean.hpp"
#include "msum/budget.hpp"
#include "msum/error.hpp"
#include "msum/kernel_metrics.hpp"
#include "msum/sum.hpp"
#include "sum/pipeline.hpp"

namespace msum {

namespace {

// Is z in the interior of U (members that meet at most at points, as a Boolean union's)?
bool inside(const RatPolygonSet& u, const RatPoint& z) {
  for (const RatPolygonWithHoles& p : u) {
    if (locate(p.outer, z) != Location::Inside) continue;
    if (std::all_of(p.holes.begin(), p.holes.end(), [&](const RatRing& h) { return locate(h, z) == Location::Outside; })) {
      return true;
    }
  }
  return false;
}

// Does the closed segment [a, b] meet int(U)? It is cut wherever it meets U's boundary; between
// two consecutive cuts it lies wholly inside U, outside or along the boundary, so the midpoint of
// each piece decides (and the ends for themselves). All exact; O(|U|) per piece.
bool meets_interior(const RatPolygonSet& u, const RatPoint& a, const RatPoint& b) {
  std::vector<RatPoint> cuts{a, b};
  auto ring = [&](const RatRing& r) {
    for (std::size_t i = 0; i < r.size(); ++i) {
      const SegmentIntersection x = intersect_segments(a, b, r[i], r[(i + 1) % r.size()]);
      if (x.kind == SegmentMeet::Disjoint) continue;
      cuts.push_back(x.first);
      if (x.kind == SegmentMeet::Overlap) cuts.push_back(x.second);
    }
  };
  for (const RatPolygonWithHoles& p : u) {
    ring(p.outer);
    for (const RatRing& h : p.holes) ring(h);
  }
  // Collinear points sort along the segment in lexicographic order.
  std::sort(cuts.begin(), cuts.end(), RatPointLess{});
  cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());
  if (inside(u, cuts.front()) || inside(u, cuts.back())) return true;
  for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
    if (inside(u, midpoint(cuts[k], cuts[k + 1]))) return true;
  }
  return false;
}

// The exact affine map v -> v * scale - shift onto an integer grid where every vertex of `u` and
// the segment's direction b - a are within kMaxAbsCoord; nullopt when none does. Sums are
// invariant under it: (P * L - c) + [0, (b - a) L] = (P + [a, b] - a) L - c.
struct SegmentGrid {
  mpz_class scale = 1;
  mpq_class shift[2];  // subtracted after scaling: the centre of the scaled box
};

std::optional<SegmentGrid> fit_segment_grid(const RatPolygonSet& u, const RatPoint& d) {
  if (u.empty()) return std::nullopt;
  SegmentGrid g;
  std::vector<RatPoint> points{d};
  for (const RatPolygonWithHoles& poly : u) {
    points.insert(points.end(), poly.outer.begin(), poly.outer.end());
    for (const RatRing& h : poly.holes) points.insert(points.end(), h.begin(), h.end());
  }
  for (const RatPoint& v : points) {
    mpz_lcm(g.scale.get_mpz_t(), g.scale.get_mpz_t(), v.x().get_den_mpz_t());
    mpz_lcm(g.scale.get_mpz_t(), g.scale.get_mpz_t(), v.y().get_den_mpz_t());
  }
  const mpz_class bound(static_cast<long>(kMaxAbsCoord));
  for (int axis = 0; axis < 2; ++axis) {
    auto coordinate = [&](const RatPoint& v) { return mpq_class((axis == 0 ? v.x() : v.y()) * g.scale); };
    mpq_class lo = coordinate(points[1]), hi = lo;
    for (std::size_t k = 1; k < points.size(); ++k) {
      const mpq_class c = coordinate(points[k]);
      lo = std::min(lo, c);
      hi = std::max(hi, c);
    }
    mpz_class mid;
    mpz_class sum = mpz_class(lo + hi);
    mpz_fdiv_q_2exp(mid.get_mpz_t(), sum.get_mpz_t(), 1);
    g.shift[axis] = mid;
    if (hi - mid > bound || mid - lo > bound || abs(coordinate(d)) > bound) return std::nullopt;
  }
  return g;
}

RatPoint onto(const RatPoint& v, const SegmentGrid& g) {
  return RatPoint(mpq_class(v.x() * g.scale - g.shift[0]), mpq_class(v.y() * g.scale - g.shift[1]));
}

// Grid point w back to input units, plus the segment's start a.
RatPoint back(const RatPoint& w, const SegmentGrid& g, const RatPoint& a) {
  return RatPoint(mpq_class((w.x() + g.shift[0]) / g.scale + a.x()), mpq_class((w.y() + g.shift[1]) / g.scale + a.y()));
}

// U's pieces for the sweep: Hertel-Mehlhorn on the grid when one holds U and the segment (no
// Steiner points: small integer vertices), else horizontal slab pieces in input units. The
// segment and U come back in the pieces' coordinates; `grid` says which.
struct Pieces {
  std::vector<ConvexPiece> pieces;
  RatPolygonSet u;
  ConvexPiece segment;
  std::optional<SegmentGrid> grid;
};

Pieces pieces_for_sweep(RatPolygonSet u, const PointOrSegment& q, bool force_rational) {
  Pieces out;
  if (!force_rational) {
    const RatPoint d = q.b - q.a;
    if (std::optional<SegmentGrid> g = fit_segment_grid(u, d)) {
      std::vector<PolygonWithHoles> grid_polygons;
      RatPolygonSet grid_u;
      bool ok = true;
      for (const RatPolygonWithHoles& poly : u) {
        std::vector<Ring> rings;
        RatPolygonWithHoles exact;
        auto ring = [&](const RatRing& r, RatRing& exact_ring) {
          Ring grid_ring;
          for (const RatPoint& v : r) {
            exact_ring.push_back(onto(v, *g));
            grid_ring.push_back(exact_ring.back().to_point());
          }
          rings.push_back(std::move(grid_ring));
        };
        ring(poly.outer, exact.outer);
        for (const RatRing& h : poly.holes) ring(h, exact.holes.emplace_back());
        Result<PolygonWithHoles> polygon = PolygonWithHoles::from_rings(std::move(rings));
        if (!polygon) {
          ok = false;  // not expected (a valid set stays valid), but the slab path takes any
          break;
        }
        grid_polygons.push_back(std::move(polygon).value());
        grid_u.push_back(std::move(exact));
      }
      if (ok) {
        DecompositionOptions hm;
        hm.method = DecompositionMethod::HertelMehlhorn;
        hm.metrics = false;
        Result<Decomposition> pieces = decompose(PolygonSet(std::move(grid_polygons)), hm);
        if (pieces) {
          out.pieces = std::move(pieces.value().pieces);
          out.u = std::move(grid_u);
          const RatPoint origin(Point{0, 0});
          out.segment = {origin, RatPoint(mpq_class(d.x() * g->scale), mpq_class(d.y() * g->scale))};
          out.grid = g;
          return out;
        }
      }
    }
  }
  for (const RatPolygonWithHoles& poly : u) {
    std::vector<ConvexPiece> more = decompose_detail::rational_slab(poly);
    out.pieces.insert(out.pieces.end(), std::make_move_iterator(more.begin()), std::make_move_iterator(more.end()));
  }
  out.u = std::move(u);
  out.segment = {q.a, q.b};
  return out;
}

}  // namespace

Result<SumResult> minkowski_sum(const RatPolygonSet& p, const PointOrSegment& q, const SumOptions& options) {
  SumResult result;
  SumStats& stats = result.stats;
  stats.path = SumPath::Rational;
  stats.method_run = SumMethod::Decomposition;
  stats.decomposition_p_run = DecompositionMethod::Slab;
  KernelCounters counters;
  const CounterScope counting(&counters);
  const BudgetScope limits(options.budget);
  const Stage whole(q.is_point() ? "computing P + a point" : "computing P + a segment");

  // Members may overlap or share edges: the union's members meet at most at points, so its
  // interior is the union of theirs (the tight test needs that).
  auto t0 = std::chrono::steady_clock::now();
  const RatPolygonSet u = boolean_operation(p, {}, BooleanOp::Union).polygons;
  if (q.is_point()) {
    result.polygons = translated(u, q.a);  // translation keeps the canonical form
    stats.ms_union = detail::ms_since(t0);
    result.has_tight_set = options.tight_set;  // int(P + a) = int(P) + a: nothing is tight
    detail::finish_stats(result, counters);
    return result;
  }
  Pieces cut = pieces_for_sweep(u, q, options.force_rational);
  if (cut.grid) {
    stats.path = SumPath::Grid;
    stats.decomposition_p_run = DecompositionMethod::HertelMehlhorn;
  }
  stats.ms_decompose = detail::ms_since(t0);
  stats.pieces_p = cut.pieces.size();
  stats.pieces_q = 1;

  t0 = std::chrono::steady_clock::now();
  std::vector<ConvexPiece> sums;
  sums.reserve(cut.pieces.size());
  for (const ConvexPiece& piece : cut.pieces) sums.push_back(convex_sum(piece, cut.segment));
  stats.convex_sums = sums.size();
  stats.ms_convex_sums = detail::ms_since(t0);

  detail::unite_sums(sums, options, result);
  if (options.tight_set) {
    result.has_tight_set = true;
    t0 = std::chrono::steady_clock::now();
    const Stage tight("computing the tight set");
    // z - [a, b] is the segment [z - b, z - a].
    const RatPoint &a = cut.segment[0], &b = cut.segment[1];
    result.tight = detail::tight_set_of_convex(sums, [&](const RatPoint& z) { return meets_interior(cut.u, z - b, z - a); });
    stats.ms_tight = detail::ms_since(t0);
  }
  if (cut.grid) {  // back to input units: exact, and the canonical form survives the affine map
    auto to_input = [&](const RatPoint& w) { return back(w, *cut.grid, q.a); };
    for (RatPolygonWithHoles& poly : result.polygons) {
      for (RatPoint& v : poly.outer) v = to_input(v);
      for (RatRing& h : poly.holes)
        for (RatPoint& v : h) v = to_input(v);
    }
    for (RatPoint& v : result.tight.points) v = to_input(v);
    for (auto& [x, y] : result.tight.segments) {
      x = to_input(x);
      y = to_input(y);
    }
    for (ConvexPiece& piece : cut.pieces)
      for (RatPoint& v : piece) v = back(v, *cut.grid, RatPoint(Point{0, 0}));
    cut.segment = {q.a, q.b};
  }
  detail::finish_stats(result, counters);
  if (options.keep_details) {
    result.pieces_p = std::move(cut.pieces);
    result.pieces_q = {cut.segment};
  }
  return result;
}

}  // namespace msum
