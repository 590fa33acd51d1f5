// SPDX-License-Identifier: Apache-2.0
// choose_grid / to_polygon_set / unscale: exact power-of-ten scales, snapping, range errors.
#include <gtest/gtest.h>

#include "msum/io.hpp"

namespace msum {
namespace {

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

ParsedInput dat(const std::string& text, const std::string& name = "t.dat") {
  Result<ParsedInput> in = parse_polygon_text(text, ".dat", name);
  EXPECT_TRUE(in.ok()) << in.error().describe();
  return in.ok() ? in.value() : ParsedInput{};
}

TEST(GridChoose, IntegersNeedNoScale) {
  ParsedInput a = dat("3 0 0 4 0 0 4");
  Result<GridMapping> m = choose_grid({&a}, {});
  ASSERT_TRUE(m.ok());
  EXPECT_EQ(m.value().scale_exponent, 0);
  EXPECT_FALSE(m.value().snapped);
}

TEST(GridChoose, SmallestExactPowerOfTenOverAllInputs) {
  ParsedInput a = dat("3 0 0 0.5 0 0 1");      // needs 10^1
  ParsedInput b = dat("3 0 0 1/4 0 0 0.003");  // 1/4 needs 10^2, 0.003 needs 10^3
  Result<GridMapping> m = choose_grid({&a, &b}, {});
  ASSERT_TRUE(m.ok());
  EXPECT_EQ(m.value().scale_exponent, 3);
  Result<PolygonSet> s = to_polygon_set(b, m.value());
  ASSERT_TRUE(s.ok()) << s.error().describe();
  Ring expected{{0, 0}, {250, 0}, {0, 3}};
  EXPECT_EQ(s.value().polygons()[0].outer().vertices(), expected);
  // unscale brings a result back to input units exactly.
  RatRing back = unscale(to_rat_ring(expected), 3);
  EXPECT_EQ(back[1].x(), mpq_class(1, 4));
  EXPECT_EQ(back[2].y(), mpq_class(3, 1000));
  std::vector<RatPolygonWithHoles> polys{to_rat(s.value().polygons()[0])};
  EXPECT_EQ(area(unscale(polys, 3)), mpq_class(3, 8000));
}

TEST(GridChoose, SmallRobotHasTwoDecimals) {
  Result<ParsedInput> in = parse_polygon_file(std::string(MSUM_TEST_DATA) + "/cgal/test/small_robot.dat");
  ASSERT_TRUE(in.ok());
  Result<GridMapping> m = choose_grid({&in.value()}, {});
  ASSERT_TRUE(m.ok());
  EXPECT_EQ(m.value().scale_exponent, 2);
}

TEST(GridChoose, ThirdIsInexactUnlessSnapped) {
  ParsedInput a = dat("3 0 0 1/3 0 0 1");
  Result<GridMapping> m = choose_grid({&a}, {});
  ASSERT_FALSE(m.ok());
  EXPECT_EQ(m.error().code, ErrorCode::Inexact);
  EXPECT_EQ(m.error().vertex, 1);
  EXPECT_TRUE(has(m.error().describe(), "t.dat: polygon 0, ring 0, vertex 1: x coordinate 1/3")) << m.error().describe();

  Result<GridMapping> s = choose_grid({&a}, {std::nullopt, true});
  ASSERT_TRUE(s.ok());
  EXPECT_EQ(s.value().scale_exponent, 9);  // the finest automatic grid that keeps 1 in range
  EXPECT_TRUE(s.value().snapped);
  EXPECT_EQ(s.value().moved_vertices, 1u);
  EXPECT_EQ(s.value().max_moved, mpq_class(1, 3000000000));  // 333333333/10^9 vs 1/3
  Result<PolygonSet> p = to_polygon_set(a, s.value());
  ASSERT_TRUE(p.ok());
  EXPECT_EQ(p.value().polygons()[0].outer()[1], (Point{333333333, 0}));
}

TEST(GridChoose, SnapPicksACoarserGridWhenCoordinatesAreLarge) {
  ParsedInput a = dat("3 0 0 1000/3 0 0 1000");  // 1000 * 10^6 = 10^9 fits; 10^7 does not
  Result<GridMapping> s = choose_grid({&a}, {std::nullopt, true});
  ASSERT_TRUE(s.ok());
  EXPECT_EQ(s.value().scale_exponent, 6);
  // 1000/3 * 10^6 = 333333333.33.. -> 333333333
  EXPECT_EQ(s.value().max_moved, mpq_class(1, 3000000));
}

TEST(GridChoose, RoundingHalvesAwayFromZero) {
  ParsedInput a = dat("4 0.5 0 -0.5 0 -2.5 3 2.5 3");
  Result<GridMapping> m = choose_grid({&a}, {0, true});
  ASSERT_TRUE(m.ok());
  EXPECT_EQ(m.value().moved_vertices, 4u);
  EXPECT_EQ(m.value().max_moved, mpq_class(1, 2));
  Result<PolygonSet> s = to_polygon_set(a, m.value());
  ASSERT_TRUE(s.ok()) << s.error().describe();
  // Vertex order after orientation to CCW may differ; compare the set of points.
  Ring v = s.value().polygons()[0].outer().vertices();
  std::sort(v.begin(), v.end());
  Ring expected{{-3, 3}, {-1, 0}, {1, 0}, {3, 3}};
  EXPECT_EQ(v, expected);
}

TEST(GridChoose, SnappingThatCreatesADuplicateIsReportedNotRepaired) {
  ParsedInput a = dat("4 0 0 10 0 10.2 0.1 0 10");  // (10.2, 0.1) rounds onto (10, 0)
  Result<GridMapping> m = choose_grid({&a}, {0, true});
  ASSERT_TRUE(m.ok());
  Result<PolygonSet> s = to_polygon_set(a, m.value());
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().code, ErrorCode::ZeroLengthEdge);
  EXPECT_TRUE(has(s.error().message, "vertices 1 and 2")) << s.error().message;
  EXPECT_TRUE(has(s.error().message, "after rounding")) << s.error().message;
}

TEST(GridChoose, ExplicitScale) {
  ParsedInput a = dat("3 0 0 0.5 0 0 1");
  Result<GridMapping> m = choose_grid({&a}, {3, false});
  ASSERT_TRUE(m.ok());
  EXPECT_EQ(m.value().scale_exponent, 3);
  Result<GridMapping> coarse = choose_grid({&a}, {0, false});
  ASSERT_FALSE(coarse.ok());
  EXPECT_EQ(coarse.error().code, ErrorCode::Inexact);
  EXPECT_TRUE(has(coarse.error().message, "0.5") || has(coarse.error().message, "1/2")) << coarse.error().message;
  Result<GridMapping> bad = choose_grid({&a}, {-1, false});
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().code, ErrorCode::Unsupported);
}

TEST(GridChoose, OutOfRangeAtTheNeededScale) {
  ParsedInput a = dat("3 0 0 3000000 0 0 0.001");  // 10^3 makes it exact, 3 * 10^9 is too large
  Result<GridMapping> m = choose_grid({&a}, {});
  ASSERT_FALSE(m.ok());
  EXPECT_EQ(m.error().code, ErrorCode::OutOfRange);
  EXPECT_EQ(m.error().vertex, 1);
  EXPECT_TRUE(has(m.error().message, "3000000000 at scale 10^3")) << m.error().message;
  Result<GridMapping> s = choose_grid({&a}, {std::nullopt, true});
  ASSERT_TRUE(s.ok());
  EXPECT_EQ(s.value().scale_exponent, 2);
}

TEST(GridChoose, OutOfRangeEvenUnscaled) {
  ParsedInput a = dat("3 0 0 -2147483648 0 0 1");
  for (bool snap : {false, true}) {
    Result<GridMapping> m = choose_grid({&a}, {std::nullopt, snap});
    ASSERT_FALSE(m.ok());
    EXPECT_EQ(m.error().code, ErrorCode::OutOfRange);
  }
  ParsedInput edge = dat("3 0 0 -2147483647 0 0 2147483647");
  EXPECT_TRUE(choose_grid({&edge}, {}).ok());
}

TEST(GridChoose, TooManyDecimalsIsInexact) {
  ParsedInput a = dat("3 0 0 0.0000000001 0 0 1");  // needs 10^10
  Result<GridMapping> m = choose_grid({&a}, {});
  ASSERT_FALSE(m.ok());
  EXPECT_EQ(m.error().code, ErrorCode::Inexact);
  EXPECT_TRUE(has(m.error().message, "10^10")) << m.error().message;
}

TEST(GridToPolygonSet, InputNotGivenToChooseGrid) {
  ParsedInput a = dat("3 0 0 1 0 0 1");
  ParsedInput b = dat("3 0 0 0.5 0 0 1", "b.dat");
  Result<GridMapping> m = choose_grid({&a}, {});
  ASSERT_TRUE(m.ok());
  Result<PolygonSet> s = to_polygon_set(b, m.value());
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().code, ErrorCode::Inexact);
  EXPECT_EQ(s.error().file, "b.dat");
}

TEST(GridToPolygonSet, ValidationErrorsCarryFileAndPolygon) {
  ParsedInput a = dat("4 0 0 0.2 0.2 0.2 0 0 0.2", "bow.dat");
  Result<GridMapping> m = choose_grid({&a}, {});
  ASSERT_TRUE(m.ok());
  Result<PolygonSet> s = to_polygon_set(a, m.value());
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().code, ErrorCode::SelfIntersection);
  EXPECT_TRUE(has(s.error().describe(), "bow.dat: polygon 0, ring 0, vertex 0: edge 0-1 crosses edge 2-3"))
      << s.error().describe();
  EXPECT_TRUE(has(s.error().message, "multiplied by 10^1")) << s.error().message;
}

TEST(GridToPolygonSet, DefectIsToldOnTheInputsOwnGrid) {
  ParsedInput a = dat("4 0 0 4 0 4 0 0 4", "a.dat");           // integers, zero-length edge 1-2
  ParsedInput b = dat("4 0 0 0.25 0 0.25 0.25 0 0.25", "b.dat");  // makes the common grid 10^2
  Result<GridMapping> m = choose_grid({&a, &b}, {});
  ASSERT_TRUE(m.ok());
  ASSERT_EQ(m.value().scale_exponent, 2);
  Result<PolygonSet> s = to_polygon_set(a, m.value());
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().code, ErrorCode::ZeroLengthEdge);
  EXPECT_EQ(s.error().vertex, 2);
  EXPECT_TRUE(has(s.error().message, "(4, 0)")) << s.error().message;
  EXPECT_FALSE(has(s.error().message, "10^")) << s.error().message;
}

TEST(GridToPolygonSet, ClosedDatRingGetsAHint) {
  ParsedInput a = dat("5 0 0 4 0 4 4 0 4 0 0", "closed.dat");
  Result<PolygonSet> s = to_polygon_set(a, choose_grid({&a}, {}).value());
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().code, ErrorCode::ZeroLengthEdge);
  EXPECT_TRUE(has(s.error().message, ".dat rings are not closed")) << s.error().message;
  ParsedInput middle = dat("5 0 0 4 0 4 0 4 4 0 4", "middle.dat");  // a zero-length edge elsewhere
  Result<PolygonSet> t = to_polygon_set(middle, choose_grid({&middle}, {}).value());
  ASSERT_FALSE(t.ok());
  EXPECT_FALSE(has(t.error().message, "not closed")) << t.error().message;
}

TEST(GridChoose, SnapHintOnlyWhenACoarserGridFits) {
  ParsedInput fine = dat("3 0 0 2147483.6475 0 0 1");  // exact at 10^4, too large there; fits at 10^2
  Result<GridMapping> m = choose_grid({&fine}, {});
  ASSERT_FALSE(m.ok());
  EXPECT_TRUE(has(m.error().message, "--snap would round to a coarser grid")) << m.error().message;
  ParsedInput huge = dat("3 0 0 3000000000.5 0 0 1");  // too large at every scale
  Result<GridMapping> h = choose_grid({&huge}, {});
  ASSERT_FALSE(h.ok());
  EXPECT_FALSE(has(h.error().message, "--snap")) << h.error().message;
  EXPECT_TRUE(has(h.error().message, "even unscaled")) << h.error().message;
}

}  // namespace
}  // namespace msum
