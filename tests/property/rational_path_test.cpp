// SPDX-License-Identifier: Apache-2.0
// Property: the exact rational path (minkowski_sum on RatPolygonSet, force_rational) and the grid
// fast path print the same canonical sum and tight set; translation onto the grid changes no
// result; from_rat_rings finds the same defects as the grid validation.
#include <gtest/gtest.h>

#include <filesystem>

#include "msum/io.hpp"
#include "property/property_support.hpp"

namespace msum::prop {
namespace {

void check_paths_agree(const std::vector<CasePair>& pairs, bool tight) {
  for (const CasePair& pair : pairs) {
    SCOPED_TRACE(pair.describe());
    SumOptions fast;
    fast.tight_set = tight;
    Result<SumResult> grid = minkowski_sum(pair.p.set, pair.q.set, fast);
    ASSERT_TRUE(grid.ok()) << grid.error().describe();
    SumOptions slow = fast;
    slow.force_rational = true;
    Result<SumResult> exact = minkowski_sum(rat_set(pair.p.set), rat_set(pair.q.set), slow);
    ASSERT_TRUE(exact.ok()) << exact.error().describe();
    EXPECT_EQ(exact.value().stats.path, SumPath::Rational);
    expect_same(exact.value().polygons, grid.value().polygons, "rational path", "grid path");
    if (tight) {
      EXPECT_EQ(exact.value().tight, grid.value().tight);
    }
  }
}

TEST(PropertyRationalPath, SameBytesAsTheGridOnSmallPairs) { check_paths_agree(family_pairs(12, 6, {1, 2}), true); }

TEST(PropertyRationalPath, SameBytesAsTheGridOnMediumPairs) { check_paths_agree(family_pairs(30, 10, {3}), false); }

TEST(PropertyRationalPath, SameBytesOnHolesAndTouchingHoles) {
  std::vector<CasePair> pairs;
  for (std::uint64_t seed : {4, 5, 6}) {
    for (gen::Family f : {gen::Family::Holes, gen::Family::StarHoles, gen::Family::TouchingHoles, gen::Family::CollinearComb}) {
      CasePair c{operand(f, 24, seed), operand(gen::Family::Star, 8, seed, 600)};
      pairs.push_back(c);
      pairs.push_back({c.q, c.p});
    }
  }
  check_paths_agree(pairs, true);
}

TEST(PropertyRationalPath, SameBytesOnMultiPolygonSets) { check_paths_agree(multi_polygon_pairs(10, 6, {7}), false); }

// (P + a) + (Q + b) = (P + Q) + (a + b): large integer offsets that only translation keeps on the
// grid, and a half-integer one (scale 2). Results come back on the grid path, the same bytes.
TEST(PropertyRationalPath, TranslationChangesNoResult) {
  for (const CasePair& pair : family_pairs(14, 6, {8, 9})) {
    SCOPED_TRACE(pair.describe());
    SumOptions o;
    o.tight_set = true;
    const SumResult reference = minkowski_sum(pair.p.set, pair.q.set, o).take();
    const RatPoint a(mpq_class("3000000000"), mpq_class("-4000000007"));
    const RatPoint b(mpq_class("-1/2"), mpq_class("9000000000001"));
    Result<SumResult> moved = minkowski_sum(translated(rat_set(pair.p.set), a), translated(rat_set(pair.q.set), b), o);
    ASSERT_TRUE(moved.ok()) << moved.error().describe();
    EXPECT_EQ(moved.value().stats.path, SumPath::Grid);
    expect_same(moved.value().polygons, translated(reference.polygons, a + b), "translated inputs", "translated sum");
    TightSet t = reference.tight;
    for (RatPoint& v : t.points) v = v + a + b;
    for (auto& [u, v] : t.segments) u = u + a + b, v = v + a + b;
    EXPECT_EQ(moved.value().tight, t);
  }
}

// The io workflow: inputs far from the origin go onto the grid translated; the sum in input units
// is the translated sum; msum boolean's common offset gives the translated operation.
TEST(PropertyRationalPath, MapInputsTranslatesAndMapsBack) {
  for (const CasePair& pair : family_pairs(10, 6, {10})) {
    SCOPED_TRACE(pair.describe());
    const RatPoint a(mpq_class("5000000000"), mpq_class("7"));
    const RatPoint b(mpq_class("-6000000000"), mpq_class("3000000000"));
    auto parsed = [](const RatPolygonSet& set) {
      ParsedInput in;
      in.file = "far.dat";
      in.format = ".dat";
      for (const RatPolygonWithHoles& p : set) {
        std::vector<RatRing> rings{p.outer};
        rings.insert(rings.end(), p.holes.begin(), p.holes.end());
        in.polygons.push_back(rings);
      }
      return in;
    };
    const ParsedInput pa = parsed(translated(rat_set(pair.p.set), a)), pb = parsed(translated(rat_set(pair.q.set), b));
    InputMappingOptions mo;
    const InputMapping m = map_inputs({&pa, &pb}, mo).take();
    EXPECT_EQ(m.path, SumPath::Grid);
    EXPECT_TRUE(m.translated());
    const SumResult r = sum_inputs(m, {}).take();
    const SumResult reference = minkowski_sum(pair.p.set, pair.q.set, {}).take();
    expect_same(r.polygons, translated(reference.polygons, a + b), "map_inputs", "translated sum");
    mo.common_offset = true;
    const InputMapping common = map_inputs({&pa, &pb}, mo).take();
    const BooleanResult u = boolean_inputs(common, BooleanOp::Union);
    const BooleanResult direct = boolean_operation(translated(rat_set(pair.p.set), a), translated(rat_set(pair.q.set), b),
                                                   BooleanOp::Union);
    EXPECT_EQ(u.polygons, direct.polygons);
  }
}

// The rational checks are the grid checks: the same code, indices and message on every bad file
// that reaches validation, and acceptance of every generated polygon.
TEST(PropertyRationalPath, RationalValidationFindsTheSameDefects) {
  std::size_t compared = 0;
  for (const auto& entry : std::filesystem::directory_iterator(std::string(MSUM_TEST_DATA) + "/bad")) {
    Result<ParsedInput> in = parse_polygon_file(entry.path().string());
    if (!in) continue;
    SCOPED_TRACE(entry.path().filename().string());
    for (const std::vector<RatRing>& rings : in.value().polygons) {
      std::vector<Ring> grid;
      bool integral = true;
      for (const RatRing& r : rings) {
        Ring g;
        for (const RatPoint& v : r) {
          integral = integral && v.is_integer();
          if (integral) g.push_back(v.to_point());
        }
        grid.push_back(g);
      }
      if (!integral) continue;
      Result<PolygonWithHoles> expected = PolygonWithHoles::from_rings(grid);
      Result<RatPolygonWithHoles> got = from_rat_rings(rings);
      ASSERT_EQ(got.ok(), expected.ok());
      if (expected.ok()) continue;
      ++compared;
      EXPECT_EQ(got.error().code, expected.error().code);
      EXPECT_EQ(got.error().ring, expected.error().ring);
      EXPECT_EQ(got.error().vertex, expected.error().vertex);
      EXPECT_EQ(got.error().message, expected.error().message);
    }
  }
  EXPECT_GE(compared, 10u);
  for (const CasePair& pair : family_pairs(20, 8, {11})) {
    for (const PolygonWithHoles& p : pair.p.set.polygons()) {
      std::vector<RatRing> rings{to_rat(p).outer};
      for (const RatRing& h : to_rat(p).holes) rings.push_back(h);
      Result<RatPolygonWithHoles> got = from_rat_rings(rings);
      ASSERT_TRUE(got.ok()) << got.error().describe();
      EXPECT_EQ(got.value(), to_rat(p));
    }
  }
}

}  // namespace
}  // namespace msum::prop
