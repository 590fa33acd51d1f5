// SPDX-License-Identifier: Apache-2.0
// Holes of the sum where one operand sits in a hole of the other, with exact and near fits: every
// method (the convolutions included) agrees, the point oracle agrees, and the hole count is known.
#include <gtest/gtest.h>

#include "property/property_support.hpp"

namespace msum::prop {
namespace {

Ring square(Coord x0, Coord y0, Coord w) { return {{x0, y0}, {x0 + w, y0}, {x0 + w, y0 + w}, {x0, y0 + w}}; }

PolygonSet set_of(std::vector<std::vector<Ring>> polygons) {
  std::vector<PolygonWithHoles> out;
  for (std::vector<Ring>& rings : polygons) {
    Result<PolygonWithHoles> p = PolygonWithHoles::from_rings(std::move(rings));
    EXPECT_TRUE(p.ok()) << p.error().describe();
    if (p) out.push_back(std::move(p.value()));
  }
  return PolygonSet(std::move(out));
}

bool any_holes(const PolygonSet& s) {
  for (const PolygonWithHoles& p : s.polygons()) {
    if (p.has_holes()) return true;
  }
  return false;
}

// Sums with every configuration, expects one answer with `holes` holes that the point oracle
// confirms at probes around it.
void check_case(const PolygonSet& p, const PolygonSet& q, std::size_t holes) {
  const std::vector<Config> table = configs(any_holes(p), any_holes(q), true);
  const auto reference = run_sum(p, q, table.front().options, table.front().name);
  ASSERT_TRUE(reference);
  std::size_t found = 0;
  for (const RatPolygonWithHoles& poly : *reference) found += poly.holes.size();
  EXPECT_EQ(found, holes) << "holes of the sum";
  for (std::size_t k = 1; k < table.size(); ++k) {
    SCOPED_TRACE(table[k].name);
    const auto result = run_sum(p, q, table[k].options, table[k].name);
    if (result) expect_same(*result, *reference, table[k].name, table.front().name);
  }
  const oracle::QRegion rp = oracle::region_of(p), rq = oracle::region_of(q), sum = oracle::region_of(*reference);
  int wrong = 0;
  for (const oracle::QPoint& z : probe_points(*reference, 200, 77)) {
    const bool truth = oracle::in_minkowski_sum(rp, rq, z);
    if ((oracle::locate(sum, z) != oracle::Where::Outside) != truth && ++wrong <= 3) {
      ADD_FAILURE() << "at " << oracle::to_string(z) << " the point oracle says " << (truth ? "in" : "out");
    }
  }
  EXPECT_EQ(wrong, 0);
}

// A frame: the square [0, 100]^2 with the hole [30, 70]^2 (40 wide).
std::vector<Ring> frame() { return {square(0, 0, 100), square(30, 30, 40)}; }

TEST(ConvolutionHoles, SmallSquareInsideTheHole) { check_case(set_of({frame()}), set_of({{square(45, 45, 10)}}), 1); }

TEST(ConvolutionHoles, SquareFittingTheHoleExactlyLeavesNoHole) {
  check_case(set_of({frame()}), set_of({{square(30, 30, 40)}}), 0);
}

TEST(ConvolutionHoles, SquareOneUnitNarrowerLeavesAUnitHole) {
  check_case(set_of({frame()}), set_of({{square(30, 30, 39)}}), 1);
}

TEST(ConvolutionHoles, OperandsSwappedFrameAsQ) { check_case(set_of({{square(45, 45, 10)}}), set_of({frame()}), 1); }

TEST(ConvolutionHoles, FrameInsideTheHoleOfAFrame) {
  // Q: a 10-wide frame with a 4-wide hole, placed inside P's hole; only Q's outer ring limits it.
  check_case(set_of({frame()}), set_of({{square(40, 40, 10), square(43, 43, 4)}}), 1);
}

TEST(ConvolutionHoles, HoleOfPCoveredByQ) {
  // P's hole is narrower than Q: covered (the hole filter's case), no hole in the sum.
  check_case(set_of({{square(0, 0, 100), square(45, 45, 10)}}), set_of({{square(0, 0, 30)}}), 0);
}

TEST(ConvolutionHoles, TwoHolesOneFitsExactlyOneDoesNot) {
  const std::vector<Ring> p = {square(0, 0, 100), square(10, 10, 20), square(50, 50, 30)};
  check_case(set_of({p}), set_of({{square(0, 0, 20)}}), 1);
}

TEST(ConvolutionHoles, UnitGapAtLargeCoordinates) {
  // Hole 2e9 wide, Q one unit narrower, far from the origin: the sum's hole is one unit wide.
  const Coord s = 1000000000;
  const std::vector<Ring> p = {square(-2 * s, -2 * s, 4 * s), square(-s, -s, 2 * s)};
  check_case(set_of({p}), set_of({{square(-s + 7, -s + 7, 2 * s - 1)}}), 1);
}

TEST(ConvolutionHoles, LShapedHoleWithNoRoomForQ) {
  // An L-shaped hole with arms 20 wide and an L-shaped Q 20 across: Q touches both sides of an
  // arm wherever it fits, so the sum has no hole (only tight placements).
  const std::vector<Ring> p = {square(0, 0, 60), {{10, 10}, {50, 10}, {50, 50}, {30, 50}, {30, 30}, {10, 30}}};
  const Ring l = {{0, 0}, {20, 0}, {20, 10}, {10, 10}, {10, 20}, {0, 20}};
  check_case(set_of({p}), set_of({{l}}), 0);
}

TEST(ConvolutionHoles, TwoComponentsOfQFarApart) {
  // Two disjoint copies of P + square, each with both holes.
  const std::vector<Ring> p = {square(0, 0, 100), square(10, 10, 30), square(60, 60, 30)};
  check_case(set_of({p}), set_of({{square(0, 0, 10)}, {square(200, 0, 10)}}), 4);
}

TEST(ConvolutionHoles, TwoComponentsOfQOverlappingCopies) {
  // P + square has holes (20, 40)^2 and (70, 90)^2; the copy shifted by (50, 50) has (70, 90)^2
  // and (120, 140)^2. The union keeps all three: none is covered by the other copy.
  const std::vector<Ring> p = {square(0, 0, 100), square(10, 10, 30), square(60, 60, 30)};
  check_case(set_of({p}), set_of({{square(0, 0, 10)}, {square(50, 50, 10)}}), 3);
}

}  // namespace
}  // namespace msum::prop
