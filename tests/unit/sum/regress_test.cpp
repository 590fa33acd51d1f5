// SPDX-License-Identifier: Apache-2.0
// Regression inputs of the sum pipeline (tests/data/regress), one test per defect fixed.
#include <gtest/gtest.h>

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

}  // namespace
}  // namespace msum
