// SPDX-License-Identifier: Apache-2.0
// Unit tests of the SVG picture: fitted viewBox, y pointing up, even-odd sum, legend, determinism.
#include <gtest/gtest.h>

#include "msum/io.hpp"

namespace msum {
namespace {

RatPoint rp(long x, long y) { return RatPoint(Point{x, y}); }

RatPolygonWithHoles square(long x0, long y0, long side) {
  RatPolygonWithHoles p;
  p.outer = {rp(x0, y0), rp(x0 + side, y0), rp(x0 + side, y0 + side), rp(x0, y0 + side)};
  return p;
}

SvgScene scene() {
  SvgScene s;
  s.p = {square(0, 0, 2)};
  s.q = {square(0, 0, 1)};
  s.pieces_p = {{rp(0, 0), rp(2, 0), rp(2, 2)}, {rp(0, 0), rp(2, 2), rp(0, 2)}};
  s.pieces_q = {s.q[0].outer};
  RatPolygonWithHoles sum = square(0, 0, 3);
  sum.holes = {{rp(1, 1), rp(1, 2), rp(2, 2), rp(2, 1)}};
  s.sum = {sum};
  s.arrangement_edges = {{rp(0, 0), rp(3, 0)}, {rp(3, 0), rp(3, 3)}};
  return s;
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

TEST(WriteSvg, ViewBoxFitsContentAndYPointsUp) {
  std::string svg = write_svg(scene());
  // Content 3 x 3 units -> 800 px plus 20 px margins; legend band of 4 lines (4 * 20 + 8 px) on top.
  EXPECT_TRUE(contains(svg, "viewBox=\"0 0 840.00 928.00\"")) << svg;
  // The sum's outer ring: (0,0) is bottom left, (3,3) top right.
  EXPECT_TRUE(contains(svg, "M 20.00 908.00 L 820.00 908.00 L 820.00 108.00 L 20.00 108.00 Z")) << svg;
}

TEST(WriteSvg, SumUsesEvenOddSoHolesShow) {
  std::string svg = write_svg(scene());
  auto at = svg.find("id=\"sum\"");
  ASSERT_NE(at, std::string::npos);
  auto end = svg.find('\n', at);
  std::string line = svg.substr(at, end - at);
  EXPECT_TRUE(contains(line, "fill-rule=\"evenodd\""));
  EXPECT_EQ(std::count(line.begin(), line.end(), 'Z'), 2);  // outer ring and hole in one path
}

TEST(WriteSvg, LegendCountsEveryPart) {
  std::string svg = write_svg(scene());
  EXPECT_TRUE(contains(svg, "P: 1 polygon, 4 vertices, 0 holes; 2 convex pieces")) << svg;
  EXPECT_TRUE(contains(svg, "Q: 1 polygon, 4 vertices, 0 holes; 1 convex piece<")) << svg;
  EXPECT_TRUE(contains(svg, "P + Q: 1 polygon, 8 vertices, 1 hole<")) << svg;
  EXPECT_TRUE(contains(svg, "arrangement: 2 edges")) << svg;
}

TEST(WriteSvg, EmptyPartsAreLeftOutAndOutputIsDeterministic) {
  SvgScene s;
  s.sum = {square(-5, -5, 10)};
  std::string svg = write_svg(s);
  EXPECT_FALSE(contains(svg, "id=\"p\""));
  EXPECT_FALSE(contains(svg, "id=\"arrangement\""));
  EXPECT_FALSE(contains(svg, "P: "));
  EXPECT_EQ(svg, write_svg(s));
  EXPECT_EQ(write_svg(scene()), write_svg(scene()));
}

TEST(WriteSvg, TightSetIsDrawnOverTheSumWithALegendLine) {
  SvgScene s = scene();
  s.tight.points = {rp(3, 3)};
  s.tight.segments = {{rp(1, 0), rp(1, 3)}};
  std::string svg = write_svg(s);
  auto at = svg.find("<g id=\"tight\"");
  ASSERT_NE(at, std::string::npos) << svg;
  EXPECT_GT(at, svg.find("id=\"sum\""));  // drawn after (over) the sum
  // Legend of 5 lines now: top = 20 + 5 * 20 + 8 = 128 px; (1, 0) -> x 20 + 800/3, y 128 + 800.
  EXPECT_TRUE(contains(svg, "<path d=\"M 286.67 928.00 L 286.67 128.00\"/>")) << svg;
  EXPECT_TRUE(contains(svg, "<circle cx=\"820.00\" cy=\"128.00\" r=\"3.00\"")) << svg;
  EXPECT_TRUE(contains(svg, "tight set: 1 point, 1 segment<")) << svg;
  EXPECT_FALSE(contains(write_svg(scene()), "id=\"tight\""));
}

TEST(WriteSvg, EmptySceneIsStillAValidPicture) {
  std::string svg = write_svg(SvgScene{});
  EXPECT_TRUE(contains(svg, "<svg "));
  EXPECT_TRUE(contains(svg, "</svg>"));
}

}  // namespace
}  // namespace msum
