// SPDX-License-Identifier: Apache-2.0
// min-length-convex (Appendix A.1) and the per-count curve (A.2) against an exhaustive oracle.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "unit/decompose/convex_oracle.hpp"
#include "decompose/length_dp.hpp"
#include "msum/decompose.hpp"
#include "support/generators.hpp"

namespace msum::decompose_detail {
namespace {

using test_oracle::exact_curve;
using test_oracle::ExactCurve;
using test_oracle::total_length;

VertexRing simple_ring(const std::vector<Ring>& rings) {
  Result<PolygonWithHoles> polygon = PolygonWithHoles::from_rings(rings);
  EXPECT_TRUE(polygon.ok());
  std::vector<VertexRing> vr = make_vertex_rings(polygon.value());
  EXPECT_EQ(vr.size(), 1u);
  return vr.front();
}

// The oracle's minimum length, and the fewest pieces among decompositions of that length.
struct Optimum {
  RootSum length;
  std::size_t pieces = 0;
};

Optimum oracle_min_length(const ExactCurve& curve) {
  Optimum best;
  for (std::size_t k = 1; k < curve.present.size(); ++k) {
    if (!curve.present[k]) continue;
    if (best.pieces == 0 || compare(curve.length[k], best.length) == Sign::Negative) best = {curve.length[k], k};
  }
  return best;
}

void expect_matches_oracle(const VertexRing& ring, const std::string& label) {
  SCOPED_TRACE(label);
  const ExactCurve curve = exact_curve(ring);
  ASSERT_GT(curve.decompositions, 0u);
  const Optimum best = oracle_min_length(curve);
  const DiagonalTable table(ring, true);
  LengthDpStats stats;
  const LengthPoint point = min_length_point(ring, table, &stats);
  EXPECT_EQ(compare(point.length, best.length), Sign::Zero) << point.length.to_string() << " vs " << best.length.to_string();
  EXPECT_EQ(compare(total_length(ring, point.diagonals), point.length), Sign::Zero);
  EXPECT_EQ(point.pieces, best.pieces);
  EXPECT_EQ(point.diagonals.size() + 1, point.pieces);
  // Pieces convex (check_pieces throws otherwise) and counted as the diagonals say.
  EXPECT_EQ(pieces_from_diagonals(ring, point.diagonals).size(), point.pieces);

  // The curve: for every a, the shortest decomposition into at most a pieces.
  const std::vector<LengthPoint> points = min_length_curve(ring, table, point.pieces);
  ASSERT_FALSE(points.empty());
  EXPECT_EQ(points.back().pieces, point.pieces);
  bool seen = false;
  RootSum at_most;
  std::size_t next = 0;
  for (std::size_t a = 1; a <= point.pieces; ++a) {
    if (curve.present[a] && (!seen || compare(curve.length[a], at_most) == Sign::Negative)) {
      // A new point of the oracle's curve.
      ASSERT_LT(next, points.size()) << "a = " << a;
      EXPECT_EQ(points[next].pieces, a);
      EXPECT_EQ(compare(points[next].length, curve.length[a]), Sign::Zero) << "a = " << a;
      EXPECT_EQ(compare(total_length(ring, points[next].diagonals), points[next].length), Sign::Zero);
      EXPECT_EQ(points[next].diagonals.size() + 1, a);
      at_most = curve.length[a];
      seen = true;
      ++next;
    }
  }
  EXPECT_EQ(next, points.size());

  // mixed_self: the decomposition minimising k (2 Delta + pi) (c of P + P decomposed alike).
  const RootSum perimeter = test_oracle::ring_perimeter(ring);
  bool have = false;
  RootSum best_cost;
  for (std::size_t k = 1; k < curve.present.size(); ++k) {
    if (!curve.present[k]) continue;
    const RootSum cost = static_cast<detail::Int128>(k) * (2 * curve.length[k] + perimeter);
    if (!have || compare(cost, best_cost) == Sign::Negative) best_cost = cost, have = true;
  }
  const std::vector<Diagonal> self = mixed_self(ring, table);
  const RootSum self_cost = static_cast<detail::Int128>(self.size() + 1) * (2 * total_length(ring, self) + perimeter);
  EXPECT_EQ(compare(self_cost, best_cost), Sign::Zero) << self_cost.to_string() << " vs " << best_cost.to_string();
}

TEST(MinLengthConvex, LShapeTakesOneShortDiagonal) {
  const VertexRing ring = simple_ring({{{0, 0}, {4, 0}, {4, 2}, {2, 2}, {2, 4}, {0, 4}}});
  const LengthPoint point = min_length_point(ring, DiagonalTable(ring, true));
  EXPECT_EQ(point.pieces, 2u);
  EXPECT_EQ(compare(point.length, RootSum::sqrt_of(8)), Sign::Zero);
  expect_matches_oracle(ring, "l shape");
}

// Two notches facing each other with their tips at (5, 3) and (5, 7): the vertical diagonal of
// length 4 eliminates both reflex vertices.
TEST(MinLengthConvex, FacingNotchesShareOneDiagonal) {
  const VertexRing ring = simple_ring({{{0, 0}, {4, 0}, {5, 3}, {6, 0}, {10, 0}, {10, 10}, {6, 10}, {5, 7}, {4, 10}, {0, 10}}});
  const LengthPoint point = min_length_point(ring, DiagonalTable(ring, true));
  EXPECT_EQ(point.pieces, 2u);
  EXPECT_EQ(compare(point.length, RootSum::sqrt_of(16)), Sign::Zero);
  expect_matches_oracle(ring, "facing notches");
}

// A comb with three teeth (12 vertices): compared with the oracle.
TEST(MinLengthConvex, SmallCombMatchesOracle) {
  const VertexRing ring = simple_ring({{{0, 0}, {11, 0}, {11, 9}, {8, 9}, {8, 2}, {7, 2}, {7, 5}, {4, 5}, {4, 2}, {3, 2}, {3, 7}, {0, 7}}});
  expect_matches_oracle(ring, "comb");
}

// The fewest pieces of any convex decomposition (the oracle's).
std::size_t fewest_pieces(const VertexRing& ring) {
  const ExactCurve curve = exact_curve(ring);
  for (std::size_t k = 1; k < curve.present.size(); ++k) {
    if (curve.present[k]) return k;
  }
  return 0;
}

// Knife-like (the paper's Fig. 12 without Steiner points): a blade 12 x 4 with a 90-degree notch
// in its left end, tip (2, 0). One diagonal to a far corner, length sqrt(104), eliminates the
// notch (2 pieces, the minimum); the two diagonals of length 2 to the straight vertices (2, 2)
// and (2, -2) split its 270 degrees into 45 + 180 + 45 and are shorter: 3 pieces.
TEST(MinLengthConvex, KnifeTakesMorePiecesThanMinConvex) {
  const VertexRing ring = simple_ring({{{0, -2}, {2, -2}, {12, -2}, {12, 2}, {2, 2}, {0, 2}, {2, 0}}});
  const LengthPoint point = min_length_point(ring, DiagonalTable(ring, true));
  EXPECT_EQ(fewest_pieces(ring), 2u);
  EXPECT_EQ(point.pieces, 3u);
  EXPECT_EQ(compare(point.length, RootSum::sqrt_of(16)), Sign::Zero);
  expect_matches_oracle(ring, "knife");
  // The same without collinear helpers: the reflex (-3, 0) takes the diagonals of length 2 and 5
  // to (-3, 2) and (-3, -5) (total 7) rather than the single one of length sqrt(50) to (4, -1).
  const VertexRing bent = simple_ring({{{-3, 2}, {-5, 2}, {-3, 0}, {-5, -2}, {-3, -5}, {0, -5}, {4, -1}}});
  const LengthPoint bent_point = min_length_point(bent, DiagonalTable(bent, true));
  EXPECT_EQ(fewest_pieces(bent), 2u);
  EXPECT_EQ(bent_point.pieces, 3u);
  EXPECT_EQ(compare(bent_point.length, RootSum::sqrt_of(49)), Sign::Zero);
  expect_matches_oracle(bent, "bent knife");
}

TEST(MinLengthConvex, SeededPolygonsMatchTheOracle) {
  using gen::Family;
  struct Spec {
    Family family;
    int size;
    int seeds;
  };
  const Spec specs[] = {
      {Family::RandomSimple, 5, 20},  {Family::RandomSimple, 6, 30}, {Family::RandomSimple, 7, 30},
      {Family::RandomSimple, 8, 40},  {Family::RandomSimple, 9, 40}, {Family::RandomSimple, 10, 40},
      {Family::RandomSimple, 11, 20}, {Family::RandomSimple, 12, 20}, {Family::Star, 3, 20},
      {Family::Star, 4, 20},          {Family::Star, 5, 20},          {Family::Star, 6, 10},
      {Family::Comb, 1, 10},          {Family::Comb, 2, 20},          {Family::Fork, 1, 10},
      {Family::Knife, 1, 10},         {Family::Knife, 2, 10},         {Family::Knife, 3, 10},
      {Family::CollinearComb, 1, 10}, {Family::CollinearComb, 2, 10},
  };
  int checked = 0;
  for (const Spec& spec : specs) {
    for (int seed = 0; seed < spec.seeds; ++seed) {
      const gen::Case c = gen::make_case(spec.family, spec.size, static_cast<std::uint64_t>(seed) + 1);
      if (gen::vertex_count(c.rings) > 12) continue;
      expect_matches_oracle(simple_ring(c.rings), c.describe());
      ++checked;
    }
  }
  EXPECT_GE(checked, 300);
}

// Polygons in which two candidates tie exactly at irrational lengths (their double intervals
// overlap, so the exact comparison decides), then the same scaled to near 2^30, and random
// polygons at that scale.
TEST(MinLengthConvex, LargeCoordinatesAndExactTies) {
  const std::vector<Ring> ties{{{2, 4}, {-1, 1}, {-1, -3}, {0, -3}, {1, -1}, {2, -2}},
                               {{4, 2}, {3, 2}, {-1, 2}, {-3, -3}, {1, -1}, {4, -1}}};
  for (const Ring& base : ties) {
    for (const Coord s : {Coord{1}, Coord{100000000}}) {
      Ring scaled;
      for (const Point& p : base) scaled.push_back({p.x * s + (s > 1 ? 500000000 : 0), p.y * s - (s > 1 ? 300000000 : 0)});
      const VertexRing ring = simple_ring({scaled});
      LengthDpStats stats;
      min_length_point(ring, DiagonalTable(ring, true), &stats);
      EXPECT_GT(stats.exact_comparisons, 0u);
      expect_matches_oracle(ring, "exact ties, scale " + std::to_string(s));
    }
  }
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const gen::Case c = gen::make_case(gen::Family::RandomSimple, 9, seed, gen::kLargeScale);
    expect_matches_oracle(simple_ring(c.rings), c.describe());
  }
}

// An independent O(n^5) programme in doubles over all diagonals (no valid-pair restriction, no
// pointer sweep, no rotation): for each i and each first vertex k, the cheapest chains
// i, k, ..., g, l with convex corners, closed at j when the corners at j and i are convex.
double independent_min_length(const VertexRing& ring) {
  const std::size_t n = ring.size();
  const DiagonalTable all(ring, false);
  const std::vector<Point>& p = ring.points;
  const double inf = std::numeric_limits<double>::infinity();
  auto side = [&](std::size_t a, std::size_t b) { return b == a + 1 || all(a, b); };
  auto length = [&](std::size_t a, std::size_t b) {
    return b == a + 1 ? 0.0 : std::hypot(static_cast<double>(p[a].x - p[b].x), static_cast<double>(p[a].y - p[b].y));
  };
  std::vector<double> f(n * n, inf);
  auto cost = [&](std::size_t a, std::size_t b) { return b == a + 1 ? 0.0 : length(a, b) + f[a * n + b]; };
  std::vector<double> chain(n * n * n);  // chain[(k * n + g) * n + l]: first vertex k, last side (g, l)
  for (std::size_t i = n - 1; i-- > 0;) {
    std::fill(chain.begin(), chain.end(), inf);
    for (std::size_t j = i + 1; j < n; ++j) {
      // (1) Chains from i whose last side is (l, j), for every first vertex k < j.
      for (std::size_t k = i + 1; k < j; ++k) {
        for (std::size_t l = k; l < j; ++l) {
          if (!side(l, j)) continue;
          double best = inf;
          for (std::size_t g = (l == k ? i : k); g < l; ++g) {
            const double c = chain[(k * n + g) * n + l];
            if (c < inf && convex_turn(p[g], p[l], p[j])) best = std::min(best, c);
          }
          if (best < inf) chain[(k * n + l) * n + j] = best + cost(l, j);
        }
      }
      // (2) f(i, j): close with the side (j, i) where the corners at j and at i are convex.
      if (all(i, j) || (i == 0 && j == n - 1)) {
        double best = inf;
        for (std::size_t k = i + 1; k < j; ++k) {
          if (!convex_turn(p[j], p[i], p[k])) continue;
          for (std::size_t l = k; l < j; ++l) {
            if (convex_turn(p[l], p[j], p[i])) best = std::min(best, chain[(k * n + l) * n + j]);
          }
        }
        f[i * n + j] = best;
      }
      // (3) The one-side chain i, j (first vertex j), now that f(i, j) is known.
      if (side(i, j)) chain[(j * n + i) * n + j] = cost(i, j);
    }
  }
  return f[n - 1];
}

// m points near a circle of radius 10^6, every fifth pushed inwards just enough to be reflex.
Ring shallow_star(int m, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  const double pi = std::acos(-1.0), delta = 2 * pi / m;
  Ring ring;
  for (int k = 0; k < m; ++k) {
    const double a = k * delta;
    const double push = 0.97 + 0.025 * static_cast<double>(rng() % 1000) / 1000;
    const double rho = k % 5 == 0 ? 1e6 * std::cos(delta) * push : 1e6;
    ring.push_back({static_cast<Coord>(std::llround(rho * std::cos(a))), static_cast<Coord>(std::llround(rho * std::sin(a)))});
  }
  return ring;
}

TEST(MinLengthConvex, MediumPolygonsMatchAnIndependentProgramme) {
  int checked = 0;
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    const gen::Family family = seed % 4 == 0 ? gen::Family::Star : (seed % 4 == 1 ? gen::Family::Knife : gen::Family::RandomSimple);
    const int size = family == gen::Family::Star ? 7 + static_cast<int>(seed % 8) : (family == gen::Family::Knife ? 4 + static_cast<int>(seed % 8) : 13 + static_cast<int>(seed % 18));
    const gen::Case c = gen::make_case(family, size, seed);
    SCOPED_TRACE(c.describe());
    const VertexRing ring = simple_ring(c.rings);
    const LengthPoint point = min_length_point(ring, DiagonalTable(ring, true));
    const double expected = independent_min_length(ring);
    EXPECT_NEAR(point.length.approx(), expected, 1e-9 * std::max(1.0, expected));
    ++checked;
  }
  EXPECT_EQ(checked, 40);
  // Nearly convex polygons (every fifth vertex pushed in slightly): most pairs with a reflex end
  // are diagonals, the dense case of the programme.
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    const Ring ring = shallow_star(20 + 8 * static_cast<int>(seed), seed);
    const VertexRing vr = simple_ring({ring});
    const LengthPoint point = min_length_point(vr, DiagonalTable(vr, true));
    const double expected = independent_min_length(vr);
    EXPECT_NEAR(point.length.approx(), expected, 1e-9 * std::max(1.0, expected)) << "shallow star " << seed;
  }
}

// The curve's first point has the fewest pieces of any decomposition: min-convex (Keil's
// programme, an independent implementation) must find that many.
TEST(MinLengthConvex, CurveStartsAtTheMinimumPieceCount) {
  std::vector<Ring> rings;
  for (std::uint64_t seed = 1; seed <= 8; ++seed) rings.push_back(shallow_star(30 + 6 * static_cast<int>(seed), seed));
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    rings.push_back(gen::make_case(gen::Family::RandomSimple, 20 + 5 * static_cast<int>(seed), seed).rings.front());
    rings.push_back(gen::make_case(gen::Family::Star, 10 + static_cast<int>(seed), seed).rings.front());
  }
  for (const Ring& ring : rings) {
    const VertexRing vr = simple_ring({ring});
    const DiagonalTable table(vr, true);
    const LengthPoint shortest = min_length_point(vr, table);
    const std::vector<LengthPoint> curve = min_length_curve(vr, table, shortest.pieces);
    EXPECT_EQ(curve.front().pieces, min_convex(vr, table).size() + 1) << vr.size() << " vertices";
  }
}

// Holes are bridged (footnote 4); the decomposition is valid (decompose checks every piece).
TEST(MinLengthConvex, HolesGiveValidDecompositions) {
  for (gen::Family family : {gen::Family::Holes, gen::Family::StarHoles, gen::Family::TouchingHoles}) {
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
      const gen::Case c = gen::make_case(family, 4, seed);
      SCOPED_TRACE(c.describe());
      Result<PolygonWithHoles> polygon = PolygonWithHoles::from_rings(c.rings);
      ASSERT_TRUE(polygon.ok());
      DecompositionOptions options;
      options.method = DecompositionMethod::MinLengthConvex;
      Result<Decomposition> d = decompose(polygon.value(), options);
      ASSERT_TRUE(d.ok()) << d.error().describe();
      mpq_class area = 0;
      for (const ConvexPiece& piece : d.value().pieces) area += twice_signed_area(piece);
      EXPECT_EQ(area, 2 * polygon.value().area());
      EXPECT_EQ(d.value().metrics.steiner_points, 0u);
    }
  }
}

}  // namespace
}  // namespace msum::decompose_detail
