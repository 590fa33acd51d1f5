// SPDX-License-Identifier: Apache-2.0
// Regression inputs of the sum pipeline (tests/data/regress), one test per defect fixed.
#include <gtest/gtest.h>

#include <random>

#include "msum/boolean.hpp"
#include "msum/io.hpp"
#include "msum/sum.hpp"

namespace msum {
namespace {

PolygonSet read_set(const std::string& name) {
  const ParsedInput in = parse_polygon_file(std::string(MSUM_TEST_DATA) + "/regress/" + name).take();
  const GridMapping grid = choose_grid({&in}, {}).take();
  EXPECT_EQ(grid.scale_exponent, 0);
  return to_polygon_set(in, grid).take();
}

// The hole of frame + diamond touches the island + diamond at (1, 10), the midpoint of a hole
// edge once collinear vertices are dropped; hole assignment sampled exactly there and stopped
// with an internal error (exit 70) before the sample point was searched for.
TEST(SumRegression, IslandTouchingHoleAtEdgeMidpoint) {
  const PolygonSet p = read_set("island-touching-hole-at-edge-midpoint.geojson");
  const PolygonSet q = read_set("diamond.dat");
  std::vector<RatPolygonWithHoles> first;
  for (UnionMethod u : {UnionMethod::Arrangement, UnionMethod::DivideConquer, UnionMethod::Incremental}) {
    SumOptions o;
    o.method = SumMethod::Decomposition;
    o.union_method = u;
    Result<SumResult> r = minkowski_sum(p, q, o);
    ASSERT_TRUE(r.ok()) << r.error().describe();
    const auto& polys = r.value().polygons;
    ASSERT_EQ(polys.size(), 2u);
    EXPECT_EQ(polys[0].holes.size() + polys[1].holes.size(), 1u);
    // (40 x 40 square + diamond: 1762) - (hole [1,19]^2: 324) + (triangle + diamond: 18).
    EXPECT_EQ(area(polys), mpq_class(1456));
    if (first.empty()) first = polys;
    EXPECT_EQ(polys, first);
  }
}

// ---- Inputs that no integer grid holds: the exact rational path (issue 7 item 5) ----------

InputMapping map_regress(const std::string& a, const std::string& b) {
  const std::string dir = std::string(MSUM_TEST_DATA) + "/regress/";
  const ParsedInput p = parse_polygon_file(dir + a).take(), q = parse_polygon_file(dir + b).take();
  return map_inputs({&p, &q}, {}).take();
}

// z is in P + Q iff P and z - Q meet (DESIGN.md, testing doctrine), decided by the exact Boolean
// intersection, against point location in the computed sum: at every output vertex and at seeded
// random rational points of the sum's box.
void expect_point_oracle(const RatPolygonSet& p, const RatPolygonSet& q, const RatPolygonSet& sum) {
  auto in_sum = [&](const RatPoint& z) {
    for (const RatPolygonWithHoles& poly : sum) {
      if (locate(poly.outer, z) == Location::Outside) continue;
      bool in_hole = false;
      for (const RatRing& h : poly.holes) in_hole = in_hole || locate(h, z) == Location::Inside;
      if (!in_hole) return true;
    }
    return false;
  };
  auto meets = [&](const RatPoint& z) {
    const BooleanResult r = boolean_operation(p, translated(negated(q), z), BooleanOp::Intersection);
    return !r.polygons.empty() || !r.degenerate.empty();
  };
  std::vector<RatPoint> probes;
  mpq_class lo_x = sum[0].outer[0].x(), hi_x = lo_x, lo_y = sum[0].outer[0].y(), hi_y = lo_y;
  for (const RatPolygonWithHoles& poly : sum) {
    for (const RatPoint& v : poly.outer) {
      probes.push_back(v);
      lo_x = std::min(lo_x, v.x()), hi_x = std::max(hi_x, v.x());
      lo_y = std::min(lo_y, v.y()), hi_y = std::max(hi_y, v.y());
    }
    for (const RatRing& h : poly.holes) probes.insert(probes.end(), h.begin(), h.end());
  }
  const std::uint64_t seed = 20240705;
  std::mt19937_64 rng(seed);
  for (int i = 0; i < 40; ++i) {
    const mpq_class tx(static_cast<long>(rng() % 1001), 1000), ty(static_cast<long>(rng() % 1001), 1000);
    probes.emplace_back(mpq_class(lo_x + (hi_x - lo_x) * tx), mpq_class(lo_y + (hi_y - lo_y) * ty));
  }
  for (const RatPoint& z : probes) EXPECT_EQ(in_sum(z), meets(z)) << "at " << z.to_string() << ", seed " << seed;
}

void expect_rational_sum(const InputMapping& m, std::size_t holes) {
  ASSERT_EQ(m.path, SumPath::Rational);
  std::vector<RatPolygonWithHoles> first;
  for (UnionMethod u : {UnionMethod::Arrangement, UnionMethod::DivideConquer, UnionMethod::Incremental}) {
    SumOptions o;
    o.method = SumMethod::Decomposition;
    o.union_method = u;
    o.tight_set = true;
    Result<SumResult> r = sum_inputs(m, o);
    ASSERT_TRUE(r.ok()) << r.error().describe();
    EXPECT_EQ(r.value().stats.path, SumPath::Rational);
    EXPECT_EQ(r.value().stats.holes, holes);
    EXPECT_TRUE(r.value().tight.empty());
    if (first.empty()) first = r.value().polygons;
    EXPECT_EQ(r.value().polygons, first);
    o.force_rational = true;  // no grid at all: the same bytes
    EXPECT_EQ(sum_inputs(m, o).take().polygons, first);
  }
  expect_point_oracle(m.exact[0], m.exact[1], first);
}

// A double printed by a float formatter, -1.7763568394002505e-15, needs scale 10^31: exit 4
// before; now the exact rational path, with a hole in P.
TEST(SumRegression, FloatFormatterTinyCoordinate) {
  expect_rational_sum(map_regress("float-formatter-tiny-coordinate.dat", "float-formatter-tiny-coordinate-robot.dat"), 1);
}

// 121100000 at the scale 10^2 that the robot's two decimals need is past 2^31, and the polygon
// is too wide for translation to help (and the least common denominator is 100 too): exit 4
// before; now the exact rational path.
TEST(SumRegression, LargeIntegerBesideTwoDecimals) {
  expect_rational_sum(map_regress("large-integer-beside-two-decimals.dat:1", "large-integer-beside-two-decimals.dat:2"), 0);
}

// 3000000000 with a small extent: translated onto the grid (it was exit 4).
TEST(SumRegression, IntegerBeyondTwoToThe31IsTranslated) {
  const std::string dir = std::string(MSUM_TEST_DATA) + "/regress/";
  const ParsedInput p = parse_polygon_file(dir + "integer-beyond-2-31-translated.dat").take();
  const ParsedInput q = parse_polygon_file(dir + "diamond.dat").take();
  const InputMapping m = map_inputs({&p, &q}, {}).take();
  EXPECT_EQ(m.path, SumPath::Grid);
  EXPECT_TRUE(m.translated());
  SumOptions slow;
  slow.force_rational = true;
  EXPECT_EQ(sum_inputs(m, {}).take().polygons, sum_inputs(m, slow).take().polygons);
}

}  // namespace
}  // namespace msum
