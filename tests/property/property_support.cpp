// SPDX-License-Identifier: Apache-2.0
// Shared helpers of the property tests (see property_support.hpp).
#include "property/property_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <exception>
#include <sstream>

namespace msum::prop {

namespace {

int min_size(gen::Family family) {
  switch (family) {
    case gen::Family::Star: return 2;
    case gen::Family::RandomSimple: return 3;
    default: return 1;
  }
}

// A draw in [0, n) from the raw words (the bias of the modulus does not matter here).
std::uint64_t draw(std::mt19937_64& rng, std::uint64_t n) { return rng() % n; }

}  // namespace

Operand operand(gen::Family family, int target_vertices, std::uint64_t seed, Coord scale) {
  int size = min_size(family);
  gen::Case c = gen::make_case(family, size, seed, scale);
  while (static_cast<int>(gen::vertex_count(c.rings)) < target_vertices) {
    c = gen::make_case(family, ++size, seed, scale);
  }
  return Operand{c, gen::to_polygon_set(c.rings), c.rings.size() > 1, ""};
}

Operand operand_from_rings(const Operand& like, std::vector<Ring> rings) {
  Operand o{like.c, gen::to_polygon_set(rings), rings.size() > 1, ""};
  o.c.rings = std::move(rings);
  return o;
}

Operand with_shifted_copy(const Operand& o, Point shift) {
  std::vector<PolygonWithHoles> polygons = o.set.polygons();
  std::vector<Ring> moved = o.c.rings;
  for (Ring& r : moved)
    for (Point& v : r) v = v + shift;
  polygons.push_back(PolygonWithHoles::from_rings(moved).take());
  Operand out = o;
  out.set = PolygonSet(std::move(polygons));
  out.note += " + copy shifted by (" + std::to_string(shift.x) + ", " + std::to_string(shift.y) + ")";
  return out;
}

std::string CasePair::describe() const {
  return "P = " + p.c.describe() + p.note + " | Q = " + q.c.describe() + q.note;
}

std::vector<CasePair> multi_polygon_pairs(int p_vertices, int q_vertices, const std::vector<std::uint64_t>& seeds) {
  std::vector<CasePair> pairs = family_pairs(p_vertices, q_vertices, seeds);
  const Coord s = gen::kDefaultScale;
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    const Point shift = k % 2 == 0 ? Point{3 * s, s / 3} : Point{s / 3 + 1, -s / 5};
    pairs[k].p = with_shifted_copy(pairs[k].p, shift);
  }
  return pairs;
}

std::vector<CasePair> family_pairs(int p_vertices, int q_vertices, const std::vector<std::uint64_t>& seeds,
                                   Coord scale) {
  const std::vector<gen::Family> families = gen::all_families();
  const std::size_t nf = families.size();
  std::vector<CasePair> pairs;
  // Q's scale relative to P's: a small Q keeps P's holes and pockets open (holes in the sum),
  // an equal one fills them, a tiny one makes thin features.
  const Coord divisors[] = {16, 1, 64};
  for (std::size_t i = 0; i < nf; ++i) {
    for (std::size_t j = 0; j < seeds.size(); ++j) {
      const gen::Family partner = families[(i + 1 + j) % nf];
      pairs.push_back({operand(families[i], p_vertices, seeds[j], scale),
                       operand(partner, q_vertices, seeds[j] + 100, scale / divisors[(i + j) % 3])});
    }
    pairs.push_back({operand(families[i], p_vertices, seeds.front() + 7, scale),
                     operand(families[i], q_vertices, seeds.front() + 200, scale / 16)});
  }
  return pairs;
}

std::string describe(const DecompositionOptions& d) {
  std::string s(to_string(d.method));
  if (d.method == DecompositionMethod::Slab) {
    s += "(" + std::to_string(d.direction.x) + "," + std::to_string(d.direction.y) + ")";
  }
  return s;
}

std::string describe(UnionMethod u) {
  switch (u) {
    case UnionMethod::Arrangement: return "arrangement";
    case UnionMethod::Incremental: return "incremental";
    case UnionMethod::DivideConquer: return "divide-conquer";
  }
  return "?";
}

std::vector<UnionMethod> all_union_methods() {
  return {UnionMethod::DivideConquer, UnionMethod::Arrangement, UnionMethod::Incremental};
}

std::vector<std::pair<DecompositionOptions, DecompositionOptions>> decomposition_pairs(bool p_holes, bool q_holes) {
  const DecompositionOptions greedy{DecompositionMethod::GreedyConvex, {0, 1}};
  const DecompositionOptions slab{DecompositionMethod::Slab, {0, 1}};
  const DecompositionOptions slab12{DecompositionMethod::Slab, {1, 2}};
  const DecompositionOptions bisector{DecompositionMethod::AngleBisector, {0, 1}};
  std::vector<std::pair<DecompositionOptions, DecompositionOptions>> out;
  if (!p_holes && !q_holes) out.push_back({greedy, greedy});
  out.push_back({slab, slab});
  out.push_back({slab12, slab12});
  out.push_back({bisector, bisector});
  out.push_back({bisector, slab12});
  if (!q_holes) {
    out.push_back({slab, greedy});
  } else if (!p_holes) {
    out.push_back({greedy, slab});
  } else {
    out.push_back({slab12, slab});
  }
  return out;
}

std::vector<Config> configs(bool p_holes, bool q_holes, bool full) {
  std::vector<Config> out;
  const UnionMethod default_union = SumOptions{}.union_method;
  const auto pairs = decomposition_pairs(p_holes, q_holes);
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    for (UnionMethod u : all_union_methods()) {
      // Without `full`: every decomposition with the default union, every union with the first.
      if (!full && u != default_union && k != 0) continue;
      SumOptions o;
      o.method = SumMethod::Decomposition;
      o.decomposition_p = pairs[k].first;
      o.decomposition_q = pairs[k].second;
      o.union_method = u;
      out.push_back({"p=" + describe(o.decomposition_p) + " q=" + describe(o.decomposition_q) +
                         " union=" + describe(u),
                     o});
    }
  }
  for (SumMethod m : {SumMethod::ReducedConvolution, SumMethod::FullConvolution, SumMethod::Auto}) {
    SumOptions o;
    o.method = m;
    out.push_back({"method=" + std::string(to_string(m)), o});
  }
  return out;
}

std::optional<std::vector<RatPolygonWithHoles>> run_sum(const PolygonSet& p, const PolygonSet& q,
                                                        const SumOptions& options, const std::string& what) {
  try {
    Result<SumResult> r = minkowski_sum(p, q, options);
    if (!r) {
      ADD_FAILURE() << what << ": minkowski_sum returned an error: " << r.error().describe();
      return std::nullopt;
    }
    return std::move(r.value().polygons);
  } catch (const std::exception& e) {
    ADD_FAILURE() << what << ": minkowski_sum threw: " << e.what();
    return std::nullopt;
  }
}

void expect_same(const std::vector<RatPolygonWithHoles>& a, const std::vector<RatPolygonWithHoles>& b,
                 const std::string& name_a, const std::string& name_b) {
  if (a == b) return;
  const oracle::RegionDiff diff = oracle::compare_regions(oracle::region_of(a), oracle::region_of(b));
  if (diff.equal()) {
    ADD_FAILURE() << name_a << " and " << name_b << " describe the same set but print differently ("
                  << a.size() << " vs " << b.size() << " polygons): a canonical-form defect";
  } else {
    ADD_FAILURE() << name_a << " and " << name_b << " differ: " << diff.describe(name_a, name_b);
  }
}

std::vector<Ring> move_rings(const std::vector<Ring>& rings, Motion m, Point t) {
  std::vector<Ring> out = rings;
  for (Ring& r : out) {
    for (Point& v : r) {
      switch (m) {
        case Motion::Translate: v = v + t; break;
        case Motion::Rotate90: v = {-v.y, v.x}; break;
        case Motion::Mirror: v = {-v.x, v.y}; break;
      }
    }
  }
  return out;
}

std::vector<RatPolygonWithHoles> move_result(std::vector<RatPolygonWithHoles> polygons, Motion m, Point t) {
  const RatPoint shift(t);
  auto move = [&](RatRing& ring) {
    for (RatPoint& v : ring) {
      switch (m) {
        case Motion::Translate: v = v + shift; break;
        case Motion::Rotate90: v = RatPoint(-v.y(), v.x()); break;
        case Motion::Mirror: v = RatPoint(-v.x(), v.y()); break;
      }
    }
  };
  for (RatPolygonWithHoles& poly : polygons) {
    move(poly.outer);
    for (RatRing& h : poly.holes) move(h);
  }
  canonicalize(polygons);
  return polygons;
}

RatRing convex_hull(std::vector<RatPoint> points) {
  std::sort(points.begin(), points.end(), RatPointLess{});
  points.erase(std::unique(points.begin(), points.end()), points.end());
  if (points.size() < 3) return points;
  // Lower chain left to right, then upper chain right to left; pop on any non-left turn.
  std::vector<RatPoint> lower, upper;
  for (const RatPoint& p : points) {
    while (lower.size() >= 2 && orientation(lower[lower.size() - 2], lower.back(), p) != Sign::Positive) {
      lower.pop_back();
    }
    lower.push_back(p);
  }
  for (auto it = points.rbegin(); it != points.rend(); ++it) {
    while (upper.size() >= 2 && orientation(upper[upper.size() - 2], upper.back(), *it) != Sign::Positive) {
      upper.pop_back();
    }
    upper.push_back(*it);
  }
  RatRing hull(lower.begin(), lower.end() - 1);
  hull.insert(hull.end(), upper.begin(), upper.end() - 1);
  return hull;  // starts at points.front(), the lexicographically smallest
}

Ring random_convex_ring(std::mt19937_64& rng, int n, Coord range, bool with_collinear) {
  for (;;) {
    std::vector<RatPoint> pts;
    for (int i = 0; i < n; ++i) {
      const Coord x = static_cast<Coord>(draw(rng, 2 * static_cast<std::uint64_t>(range) + 1)) - range;
      const Coord y = static_cast<Coord>(draw(rng, 2 * static_cast<std::uint64_t>(range) + 1)) - range;
      pts.push_back(Point{x, y});
    }
    const RatRing hull = convex_hull(pts);
    if (hull.size() < 3) continue;
    Ring ring;
    for (const RatPoint& v : hull) ring.push_back(v.to_point());
    if (with_collinear) {
      for (std::size_t i = 0; i < ring.size(); ++i) {
        const Point a = ring[i], b = ring[(i + 1) % ring.size()];
        if ((a.x + b.x) % 2 == 0 && (a.y + b.y) % 2 == 0) {
          ring.insert(ring.begin() + static_cast<std::ptrdiff_t>(i) + 1, Point{(a.x + b.x) / 2, (a.y + b.y) / 2});
          break;
        }
      }
    }
    return ring;
  }
}

oracle::QPoint to_q(const RatPoint& p) { return {p.x(), p.y()}; }

std::vector<oracle::QPoint> probe_points(const std::vector<RatPolygonWithHoles>& result, int count,
                                         std::uint64_t seed) {
  std::vector<const RatRing*> rings;
  for (const RatPolygonWithHoles& poly : result) {
    rings.push_back(&poly.outer);
    for (const RatRing& h : poly.holes) rings.push_back(&h);
  }
  std::vector<oracle::QPoint> out;
  if (rings.empty()) return out;
  std::mt19937_64 rng(seed);
  auto random_edge = [&](oracle::QPoint& a, oracle::QPoint& b) {
    const RatRing& r = *rings[draw(rng, rings.size())];
    const std::size_t i = draw(rng, r.size());
    a = to_q(r[i]);
    b = to_q(r[(i + 1) % r.size()]);
  };
  mpq_class xmin = to_q(rings[0]->front()).x, xmax = xmin;
  mpq_class ymin = to_q(rings[0]->front()).y, ymax = ymin;
  for (const RatRing* r : rings) {
    for (const RatPoint& v : *r) {
      const oracle::QPoint q = to_q(v);
      xmin = std::min(xmin, q.x), xmax = std::max(xmax, q.x);
      ymin = std::min(ymin, q.y), ymax = std::max(ymax, q.y);
    }
  }
  const int vertices = std::max(1, count / 6);
  const int midpoints = std::max(1, count / 6);
  const int off = std::max(1, count / 6);  // each gives two points
  const int random = std::max(1, count - vertices - midpoints - 2 * off);
  for (int k = 0; k < vertices; ++k) {
    oracle::QPoint a, b;
    random_edge(a, b);
    out.push_back(a);
  }
  for (int k = 0; k < midpoints; ++k) {
    oracle::QPoint a, b;
    random_edge(a, b);
    out.push_back({(a.x + b.x) / 2, (a.y + b.y) / 2});
  }
  for (int k = 0; k < off; ++k) {
    oracle::QPoint a, b;
    random_edge(a, b);
    const oracle::QPoint mid{(a.x + b.x) / 2, (a.y + b.y) / 2};
    // The normal (-dy, dx) is as long as the edge: step 2^-(8..20) of the edge length either way.
    mpq_class f(1, mpz_class(1) << static_cast<unsigned>(8 + draw(rng, 13)));
    const mpq_class nx = -(b.y - a.y) * f, ny = (b.x - a.x) * f;
    out.push_back({mid.x + nx, mid.y + ny});
    out.push_back({mid.x - nx, mid.y - ny});
  }
  const mpq_class w = xmax - xmin, h = ymax - ymin;
  for (int k = 0; k < random; ++k) {
    // Positions in [-1/16, 17/16] of the box, on a grid of 1/1021 (an odd denominator).
    const mpq_class u(static_cast<long>(draw(rng, 1149)) - 64, 1021);
    const mpq_class v(static_cast<long>(draw(rng, 1149)) - 64, 1021);
    out.push_back({xmin + w * u, ymin + h * v});
  }
  return out;
}

RatPolygonSet rat_set(const PolygonSet& set) {
  RatPolygonSet out;
  for (const PolygonWithHoles& p : set.polygons()) out.push_back(to_rat(p));
  return out;
}

}  // namespace msum::prop
