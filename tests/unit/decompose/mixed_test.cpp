// SPDX-License-Identifier: Apache-2.0
// The mixed decompositions (Section 5.2, Appendix A.2-A.3) against exhaustive oracles.
//
// c(D_PQ) = k_Q S_P + k_P S_Q with S the summed perimeter of the pieces (pi + 2 Delta) is
// recomputed exactly from the returned pieces and compared with the minimum over all pairs of
// convex decompositions, which the oracle finds from every decomposition of each polygon (for
// fixed piece counts c grows with S, so the shortest decomposition per count suffices).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "decompose/finish.hpp"
#include "msum/kernel_metrics.hpp"
#include "msum/decompose.hpp"
#include "support/generators.hpp"
#include "unit/decompose/convex_oracle.hpp"

namespace msum::decompose_detail {
namespace {

using test_oracle::exact_curve;
using test_oracle::ExactCurve;

PolygonSet set_of(const std::vector<std::vector<Ring>>& components) {
  std::vector<PolygonWithHoles> polygons;
  for (const std::vector<Ring>& rings : components) {
    Result<PolygonWithHoles> p = PolygonWithHoles::from_rings(rings);
    EXPECT_TRUE(p.ok()) << p.error().describe();
    polygons.push_back(p.value());
  }
  return PolygonSet(std::move(polygons));
}

// Summed perimeter of pieces with integer vertices.
RootSum perimeter_of(const std::vector<ConvexPiece>& pieces) {
  RootSum s;
  for (const ConvexPiece& piece : pieces) {
    for (std::size_t k = 0; k < piece.size(); ++k) s += RootSum::length(piece[k].to_point(), piece[(k + 1) % piece.size()].to_point());
  }
  return s;
}

RootSum mixed_cost(const Decomposition& p, const Decomposition& q) {
  return static_cast<detail::Int128>(q.pieces.size()) * perimeter_of(p.pieces) + static_cast<detail::Int128>(p.pieces.size()) * perimeter_of(q.pieces);
}

// Per piece count k, the least summed piece perimeter S(k) of a polygon set (several simple
// components): the components' exact curves combined over every split of k.
struct SetCurve {
  std::vector<bool> present;
  std::vector<RootSum> perimeter;
};

SetCurve set_curve(const PolygonSet& set) {
  SetCurve acc{{true}, {RootSum()}};
  for (const PolygonWithHoles& polygon : set.polygons()) {
    EXPECT_FALSE(polygon.has_holes());
    const VertexRing ring = make_vertex_rings(polygon).front();
    const ExactCurve curve = exact_curve(ring);
    const RootSum pi = test_oracle::ring_perimeter(ring);
    SetCurve next{std::vector<bool>(acc.present.size() + curve.present.size(), false),
                  std::vector<RootSum>(acc.present.size() + curve.present.size())};
    for (std::size_t a = 0; a < acc.present.size(); ++a) {
      for (std::size_t k = 1; k < curve.present.size(); ++k) {
        if (!acc.present[a] || !curve.present[k]) continue;
        const RootSum s = acc.perimeter[a] + pi + 2 * curve.length[k];
        if (!next.present[a + k] || compare(s, next.perimeter[a + k]) == Sign::Negative) {
          next.present[a + k] = true;
          next.perimeter[a + k] = s;
        }
      }
    }
    acc = std::move(next);
  }
  return acc;
}

RootSum oracle_mixed(const PolygonSet& p, const PolygonSet& q) {
  const SetCurve cp = set_curve(p), cq = set_curve(q);
  bool have = false;
  RootSum best;
  for (std::size_t a = 1; a < cp.present.size(); ++a) {
    for (std::size_t b = 1; b < cq.present.size(); ++b) {
      if (!cp.present[a] || !cq.present[b]) continue;
      const RootSum c = static_cast<detail::Int128>(b) * cp.perimeter[a] + static_cast<detail::Int128>(a) * cq.perimeter[b];
      if (!have || compare(c, best) == Sign::Negative) best = c, have = true;
    }
  }
  return best;
}

// The properties decompose() guarantees, for a mixed result on `set`.
void expect_valid(const PolygonSet& set, const Decomposition& d) {
  mpq_class area = 0, pieces_area = 0;
  for (const PolygonWithHoles& polygon : set.polygons()) area += 2 * polygon.area();
  for (const ConvexPiece& piece : d.pieces) {
    pieces_area += twice_signed_area(piece);
    for (std::size_t k = 0; k < piece.size(); ++k) {
      EXPECT_NE(orientation(piece[k], piece[(k + 1) % piece.size()], piece[(k + 2) % piece.size()]), Sign::Negative);
    }
  }
  EXPECT_EQ(area, pieces_area);
  EXPECT_EQ(d.metrics.pieces, d.pieces.size());
  EXPECT_EQ(d.metrics.steiner_points, 0u);
  std::size_t reflex = 0, holes = 0;
  for (const PolygonWithHoles& polygon : set.polygons()) {
    DecompositionOptions o;
    o.method = DecompositionMethod::GreedyConvex;
    reflex += decompose(polygon, o).value().metrics.reflex_vertices;
    holes += polygon.holes().size();
  }
  EXPECT_EQ(d.metrics.reflex_vertices, reflex);
  if (holes == 0) {
    EXPECT_EQ(d.pieces.size(), d.metrics.chords + set.polygons().size());
  }
}

void expect_mixed_matches_oracle(const PolygonSet& p, const PolygonSet& q, const std::string& label) {
  SCOPED_TRACE(label);
  Result<MixedDecomposition> r = decompose_mixed(p, q);
  ASSERT_TRUE(r.ok());
  expect_valid(p, r.value().p);
  expect_valid(q, r.value().q);
  const RootSum c = mixed_cost(r.value().p, r.value().q);
  const RootSum best = oracle_mixed(p, q);
  EXPECT_EQ(compare(c, best), Sign::Zero) << c.to_string() << " vs " << best.to_string();
  EXPECT_NEAR(r.value().cost, c.approx(), 1e-9 * c.approx());
}

const Ring kKnife{{0, -2}, {2, -2}, {12, -2}, {12, 2}, {2, 2}, {0, 2}, {2, 0}};

// The knife (see min_length_test): 2 pieces with a diagonal of sqrt(104), or 3 with two of
// length 2. Against a convex Q (k_Q = 1) the short one wins when pi_Q < 2 (sqrt(104) - 4),
// about 12.4: what suits P depends on Q (Section 5.2).
TEST(MixedDecomposition, ChoiceForPDependsOnQ) {
  const PolygonSet p = set_of({{kKnife}});
  const PolygonSet small_q = set_of({{{{0, 0}, {3, 0}, {0, 3}}}});
  const PolygonSet large_q = set_of({{{{0, 0}, {10, 0}, {10, 10}, {0, 10}}}});
  Result<MixedDecomposition> with_small = decompose_mixed(p, small_q);
  Result<MixedDecomposition> with_large = decompose_mixed(p, large_q);
  ASSERT_TRUE(with_small.ok() && with_large.ok());
  EXPECT_EQ(with_small.value().p.pieces.size(), 3u);
  EXPECT_EQ(with_large.value().p.pieces.size(), 2u);
  EXPECT_EQ(with_small.value().q.pieces.size(), 1u);
  expect_mixed_matches_oracle(p, small_q, "knife + small triangle");
  expect_mixed_matches_oracle(p, large_q, "knife + square");
  // Alone (P + P decomposed alike): c = 2 k S; 2 (28 + 2 sqrt 8 + 2 sqrt 104) < 3 (36 + 2 sqrt 8).
  DecompositionOptions options;
  options.method = DecompositionMethod::Mixed;
  Result<Decomposition> self = decompose(p.polygons().front(), options);
  ASSERT_TRUE(self.ok());
  EXPECT_EQ(self.value().pieces.size(), 2u);
}

TEST(MixedDecomposition, SeededPairsMatchTheOracle) {
  int checked = 0;
  for (std::uint64_t seed = 1; seed <= 60; ++seed) {
    const int np = 5 + static_cast<int>(seed % 5), nq = 4 + static_cast<int>((seed * 7) % 6);
    const gen::Family fp = seed % 3 == 0 ? gen::Family::Star : gen::Family::RandomSimple;
    const gen::Case cp = gen::make_case(fp, fp == gen::Family::Star ? 3 + static_cast<int>(seed % 3) : np, seed);
    const gen::Case cq = gen::make_case(gen::Family::RandomSimple, nq, seed + 1000, 700 + 97 * static_cast<Coord>(seed % 9));
    if (gen::vertex_count(cp.rings) > 10 || gen::vertex_count(cq.rings) > 10) continue;
    expect_mixed_matches_oracle(set_of({cp.rings}), set_of({cq.rings}), cp.describe() + " + " + cq.describe());
    ++checked;
  }
  EXPECT_GE(checked, 50);
}

// Several components: their curves are combined over piece counts (min-plus convolution).
TEST(MixedDecomposition, PolygonSetsCombineTheirComponents) {
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    const gen::Case a = gen::make_case(gen::Family::RandomSimple, 6 + static_cast<int>(seed % 3), seed);
    gen::Case b = gen::make_case(gen::Family::Star, 3 + static_cast<int>(seed % 2), seed + 50, 3000);
    for (Ring& ring : b.rings) {
      for (Point& pt : ring) pt.x += 20000;  // far from a
    }
    const std::vector<Ring> convex{{{-30000, 0}, {-29000, 0}, {-29500, 700}}};
    const gen::Case q = gen::make_case(gen::Family::RandomSimple, 7, seed + 99, 400 * static_cast<Coord>(seed));
    expect_mixed_matches_oracle(set_of({a.rings, b.rings, convex}), set_of({q.rings}), "three components, seed " + std::to_string(seed));
  }
}

// Q's decomposition fixed: P minimises k_Q S_P + k_P S_Q alone. S_Q is summed from the given
// pieces, which may have rational Steiner points (slab, angle-bisector).
TEST(MixedDecomposition, AgainstAFixedDecompositionOfQ) {
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const gen::Case cp = gen::make_case(gen::Family::RandomSimple, 6 + static_cast<int>(seed % 4), seed);
    const gen::Case cq = gen::make_case(seed % 2 == 0 ? gen::Family::Comb : gen::Family::Star, 3, seed + 7, 500 + 300 * static_cast<Coord>(seed));
    const PolygonSet p = set_of({cp.rings}), q = set_of({cq.rings});
    for (DecompositionMethod method : {DecompositionMethod::AngleBisector, DecompositionMethod::Slab, DecompositionMethod::GreedyConvex}) {
      SCOPED_TRACE(cp.describe() + " against " + cq.describe() + " by " + std::string(to_string(method)));
      DecompositionOptions options;
      options.method = method;
      const Decomposition fixed_q = decompose(q, options).value();
      Result<Decomposition> r = decompose_mixed_against(p, q, fixed_q);
      ASSERT_TRUE(r.ok());
      expect_valid(p, r.value());
      // Oracle: min over counts of P of k_Q S_P(k) + k S_Q, exactly.
      std::vector<RationalRootTerm> s_q;
      for (const ConvexPiece& piece : fixed_q.pieces) {
        for (std::size_t k = 0; k < piece.size(); ++k) s_q.push_back(length_term(piece[k], piece[(k + 1) % piece.size()]));
      }
      auto cost = [&](std::size_t k_p, const RootSum& s_p) {
        std::vector<RationalRootTerm> terms = to_rational_terms(static_cast<detail::Int128>(fixed_q.pieces.size()) * s_p);
        for (const RationalRootTerm& t : s_q) terms.push_back({t.coef * static_cast<long>(k_p), t.radicand});
        return terms;
      };
      const SetCurve curve = set_curve(p);
      std::vector<RationalRootTerm> got = cost(r.value().pieces.size(), perimeter_of(r.value().pieces));
      for (std::size_t k = 1; k < curve.present.size(); ++k) {
        if (!curve.present[k]) continue;
        std::vector<RationalRootTerm> diff = got;
        for (const RationalRootTerm& t : cost(k, curve.perimeter[k])) diff.push_back({-t.coef, t.radicand});
        EXPECT_NE(sign_of_root_sum(diff), Sign::Positive) << "k = " << k;
      }
    }
  }
}

TEST(MixedDecomposition, AgainstRejectsAForeignDecomposition) {
  const PolygonSet p = set_of({{kKnife}});
  const PolygonSet q = set_of({{{{0, 0}, {3, 0}, {0, 3}}}});
  Decomposition empty;
  EXPECT_FALSE(decompose_mixed_against(p, q, empty).ok());
  DecompositionOptions options;
  options.method = DecompositionMethod::Slab;
  const Decomposition of_p = decompose(p, options).value();
  Result<Decomposition> r = decompose_mixed_against(p, q, of_p);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code, ErrorCode::Unsupported);
}

// Holes are bridged (footnote 4): valid decompositions, metrics as decompose() reports them.
TEST(MixedDecomposition, HolesGiveValidDecompositions) {
  for (gen::Family family : {gen::Family::Holes, gen::Family::StarHoles, gen::Family::TouchingHoles}) {
    for (std::uint64_t seed = 1; seed <= 4; ++seed) {
      const gen::Case cp = gen::make_case(family, 4, seed);
      const gen::Case cq = gen::make_case(gen::Family::Star, 5, seed);
      SCOPED_TRACE(cp.describe());
      const PolygonSet p = set_of({cp.rings}), q = set_of({cq.rings});
      Result<MixedDecomposition> r = decompose_mixed(p, q);
      ASSERT_TRUE(r.ok());
      expect_valid(p, r.value().p);
      expect_valid(q, r.value().q);
      // The graph metrics are decompose()'s: a vertex-only method's degrees on the same pieces.
      DecompositionOptions options;
      options.method = DecompositionMethod::Mixed;
      const Decomposition self = decompose(p, options).value();
      EXPECT_EQ(self.metrics.reflex_vertices, r.value().p.metrics.reflex_vertices);
      EXPECT_GE(r.value().p.metrics.max_degree, 2u);
    }
  }
}

// finish_decomposition reports what decompose() reports for the same pieces.
TEST(MixedDecomposition, FinishMatchesDecompose) {
  for (gen::Family family : {gen::Family::Star, gen::Family::Holes, gen::Family::TouchingHoles, gen::Family::CollinearComb}) {
    const gen::Case c = gen::make_case(family, 5, 3);
    SCOPED_TRACE(c.describe());
    const PolygonWithHoles polygon = PolygonWithHoles::from_rings(c.rings).value();
    DecompositionOptions options;
    options.method = DecompositionMethod::MinLengthConvex;
    const Decomposition expected = decompose(polygon, options).value();
    std::vector<RatRing> pieces;
    std::size_t chords = 0;
    for (const VertexRing& ring : make_vertex_rings(polygon)) {
      const std::vector<Diagonal> diagonals = min_length_convex(ring, DiagonalTable(ring, true));
      for (RatRing& piece : pieces_from_diagonals(ring, diagonals)) pieces.push_back(std::move(piece));
      chords += diagonals.size() + ring.bridges;
    }
    const Decomposition got = finish_decomposition(polygon, pieces, chords);
    EXPECT_EQ(got.pieces, expected.pieces);
    const DecompositionMetrics &a = got.metrics, &b = expected.metrics;
    EXPECT_EQ(a.pieces, b.pieces);
    EXPECT_EQ(a.reflex_vertices, b.reflex_vertices);
    EXPECT_EQ(a.steiner_points, b.steiner_points);
    EXPECT_EQ(a.chords, b.chords);
    EXPECT_EQ(a.max_piece_size, b.max_piece_size);
    EXPECT_EQ(a.degree_squares, b.degree_squares);
    EXPECT_EQ(a.max_degree, b.max_degree);
    EXPECT_DOUBLE_EQ(a.chord_length, b.chord_length);
  }
}

}  // namespace
}  // namespace msum::decompose_detail
