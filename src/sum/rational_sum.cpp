// SPDX-License-Identifier: Apache-2.0
// minkowski_sum on exact rational operands: onto the grid by an exact scale and translation when
// that fits, otherwise the exact rational path (slab pieces, convex sums, the same unions).
//
// Grid mapping: L = lcm of every denominator of both operands (the smallest integer scale making
// all coordinates integers); each operand is then translated by the integer centre of its box,
// a = -floor((min + max) / 2) per axis, and fits when every translated coordinate is within
// kMaxAbsCoord. The sum of the mapped operands is (P + Q) L + (a + b); results go back by
// subtracting a + b and dividing by L, exactly.
#include <chrono>

#include "decompose/rational_slab.hpp"
#include "msum/sum.hpp"
#include "sum/pipeline.hpp"

namespace msum {

namespace {

struct GridFit {
  mpz_class scale;
  Point offset_p, offset_q;  // subtracted on the grid
  PolygonSet p, q;
};

template <class Visit>
void for_each_point(const RatPolygonSet& set, Visit&& visit) {
  for (const RatPolygonWithHoles& poly : set) {
    for (const RatPoint& v : poly.outer) visit(v);
    for (const RatRing& h : poly.holes)
      for (const RatPoint& v : h) visit(v);
  }
}

// The integer centre of the box of `set` scaled by L, or nullopt when its extent does not fit.
std::optional<Point> centre_offset(const RatPolygonSet& set, const mpz_class& scale) {
  std::optional<mpz_class> lo[2], hi[2];
  const bool unit = scale == 1;  // integer operands: small points are read without a rational
  mpz_class g;
  for_each_point(set, [&](const RatPoint& v) {
    for (int a = 0; a < 2; ++a) {
      if (unit && v.is_small()) {
        g = static_cast<long>(a == 0 ? v.ix() : v.iy());
      } else {
        const mpq_class c = a == 0 ? v.x() : v.y();
        mpz_divexact(g.get_mpz_t(), scale.get_mpz_t(), c.get_den_mpz_t());
        g *= c.get_num();
      }
      if (!lo[a] || g < *lo[a]) lo[a] = g;
      if (!hi[a] || g > *hi[a]) hi[a] = g;
    }
  });
  if (!lo[0]) return Point{0, 0};
  Coord off[2];
  const mpz_class bound(static_cast<long>(kMaxAbsCoord));
  for (int a = 0; a < 2; ++a) {
    mpz_class mid;
    mpz_class sum = *lo[a] + *hi[a];
    mpz_fdiv_q_2exp(mid.get_mpz_t(), sum.get_mpz_t(), 1);
    if (*hi[a] - mid > bound || mid - *lo[a] > bound) return std::nullopt;
    if (!mid.fits_slong_p() || abs(mid) > mpz_class(Coord{1} << 62)) return std::nullopt;
    off[a] = mid.get_si();
  }
  return Point{off[0], off[1]};
}

Result<PolygonSet> to_grid(const RatPolygonSet& set, const mpz_class& scale, const Point& offset) {
  std::vector<PolygonWithHoles> polygons;
  // centre_offset checked that every translated coordinate fits: small points of integer
  // operands are read as machine integers directly.
  const bool unit = scale == 1;
  mpz_class x, y;
  auto grid_ring = [&](const RatRing& ring) {
    Ring out;
    out.reserve(ring.size());
    for (const RatPoint& v : ring) {
      if (unit && v.is_small()) {
        out.push_back({v.ix() - offset.x, v.iy() - offset.y});
        continue;
      }
      const mpq_class vx = v.x(), vy = v.y();
      mpz_divexact(x.get_mpz_t(), scale.get_mpz_t(), vx.get_den_mpz_t());
      mpz_divexact(y.get_mpz_t(), scale.get_mpz_t(), vy.get_den_mpz_t());
      x = x * vx.get_num() - offset.x;
      y = y * vy.get_num() - offset.y;
      out.push_back({x.get_si(), y.get_si()});
    }
    return out;
  };
  for (const RatPolygonWithHoles& poly : set) {
    std::vector<Ring> rings{grid_ring(poly.outer)};
    for (const RatRing& h : poly.holes) rings.push_back(grid_ring(h));
    Result<PolygonWithHoles> p = PolygonWithHoles::from_rings(std::move(rings));
    if (!p) return p.error();
    polygons.push_back(std::move(p).value());
  }
  return PolygonSet(std::move(polygons));
}

std::optional<GridFit> fit_grid(const RatPolygonSet& p, const RatPolygonSet& q) {
  GridFit fit;
  fit.scale = 1;
  for (const RatPolygonSet* set : {&p, &q}) {
    for_each_point(*set, [&](const RatPoint& v) {
      mpz_lcm(fit.scale.get_mpz_t(), fit.scale.get_mpz_t(), v.x().get_den_mpz_t());
      mpz_lcm(fit.scale.get_mpz_t(), fit.scale.get_mpz_t(), v.y().get_den_mpz_t());
    });
  }
  std::optional<Point> op = centre_offset(p, fit.scale), oq = centre_offset(q, fit.scale);
  if (!op || !oq) return std::nullopt;
  fit.offset_p = *op;
  fit.offset_q = *oq;
  return fit;
}

// Grid point v back to input units: (v + offset) / scale (integer points of integer operands
// without a rational in between).
RatPoint back(const RatPoint& v, const Point& offset, const mpz_class& scale) {
  if (scale == 1) {
    if (v.is_small()) return RatPoint(Point{v.ix() + offset.x, v.iy() + offset.y});
    return RatPoint(mpq_class(v.x() + offset.x), mpq_class(v.y() + offset.y));
  }
  return RatPoint(mpq_class((v.x() + offset.x) / scale), mpq_class((v.y() + offset.y) / scale));
}

RatRing back(RatRing ring, const Point& offset, const mpz_class& scale) {
  for (RatPoint& v : ring) v = back(v, offset, scale);
  return ring;
}

void map_back(SumResult& r, const GridFit& fit) {
  const Point both = fit.offset_p + fit.offset_q;
  for (RatPolygonWithHoles& poly : r.polygons) {
    poly.outer = back(std::move(poly.outer), both, fit.scale);
    for (RatRing& h : poly.holes) h = back(std::move(h), both, fit.scale);
  }
  for (RatPoint& v : r.tight.points) v = back(v, both, fit.scale);
  for (auto& [a, b] : r.tight.segments) {
    a = back(a, both, fit.scale);
    b = back(b, both, fit.scale);
  }
  for (ConvexPiece& piece : r.pieces_p) piece = back(std::move(piece), fit.offset_p, fit.scale);
  for (ConvexPiece& piece : r.pieces_q) piece = back(std::move(piece), fit.offset_q, fit.scale);
  for (auto& [a, b] : r.arrangement_edges) {
    a = back(a, both, fit.scale);
    b = back(b, both, fit.scale);
  }
}

std::vector<ConvexPiece> slab_pieces(const RatPolygonSet& set, const char* stage_name) {
  Stage stage(stage_name, "polygon");
  std::vector<ConvexPiece> pieces;
  for (const RatPolygonWithHoles& poly : set) {
    stage.at(static_cast<std::size_t>(&poly - set.data()) + 1, set.size());
    std::vector<ConvexPiece> more = decompose_detail::rational_slab(poly);
    pieces.insert(pieces.end(), std::make_move_iterator(more.begin()), std::make_move_iterator(more.end()));
  }
  return pieces;
}

Result<SumResult> rational_path(const RatPolygonSet& p, const RatPolygonSet& q, const SumOptions& options) {
  SumResult result;
  SumStats& stats = result.stats;
  stats.path = SumPath::Rational;
  stats.method_run = SumMethod::Decomposition;  // whatever was asked: slab pieces on this path
  stats.decomposition_p_run = stats.decomposition_q_run = DecompositionMethod::Slab;
  KernelCounters counters;
  const CounterScope counting(&counters);  // this call's predicates, on this thread
  const BudgetScope limits(options.budget);
  const Stage whole("computing P + Q (exact rational path)");

  auto t0 = std::chrono::steady_clock::now();
  std::vector<ConvexPiece> pp = slab_pieces(p, "decomposing P (rational slab)");
  std::vector<ConvexPiece> pq = slab_pieces(q, "decomposing Q (rational slab)");
  stats.ms_decompose = detail::ms_since(t0);
  stats.pieces_p = pp.size();
  stats.pieces_q = pq.size();

  const std::vector<ConvexPiece> sums = detail::all_convex_sums(pp, pq, &stats);  // j fastest, as the grid path

  detail::unite_sums(sums, options, result);
  if (options.tight_set) {
    result.has_tight_set = true;
    t0 = std::chrono::steady_clock::now();
    const Stage tight("computing the tight set");
    result.tight = tight_set_of_convex(sums);  // no hole was filled: the sums are the whole story
    stats.ms_tight = detail::ms_since(t0);
  }
  detail::finish_stats(result, counters);
  if (options.keep_details) {
    result.pieces_p = std::move(pp);
    result.pieces_q = std::move(pq);
  }
  return result;
}

}  // namespace

const char* to_string(SumPath path) { return path == SumPath::Grid ? "grid" : "rational"; }

Result<SumResult> minkowski_sum(const RatPolygonSet& p, const RatPolygonSet& q, const SumOptions& options) {
  if (!options.force_rational) {
    if (std::optional<GridFit> fit = fit_grid(p, q)) {
      Result<PolygonSet> gp = to_grid(p, fit->scale, fit->offset_p);
      if (!gp) {
        Error e = gp.error();
        e.file = "P";
        return e;
      }
      Result<PolygonSet> gq = to_grid(q, fit->scale, fit->offset_q);
      if (!gq) {
        Error e = gq.error();
        e.file = "Q";
        return e;
      }
      Result<SumResult> r = minkowski_sum(gp.value(), gq.value(), options);
      if (r) map_back(r.value(), *fit);
      return r;
    }
  }
  return rational_path(p, q, options);
}

}  // namespace msum
