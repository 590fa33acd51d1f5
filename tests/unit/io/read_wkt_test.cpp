// SPDX-License-Identifier: Apache-2.0
// The WKT reader: POLYGON and MULTIPOLYGON, exact decimals, closing vertex, syntax errors.
#include <gtest/gtest.h>

#include "msum/io.hpp"

namespace msum {
namespace {

const std::string kData = MSUM_TEST_DATA;

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

Result<ParsedInput> wkt(const std::string& text) { return parse_polygon_text(text, ".wkt", "t.wkt"); }

TEST(ReadWkt, PolygonWithHoleDropsClosingVertices) {
  Result<ParsedInput> in = wkt("POLYGON ((0 0, 10 0, 10 10, 0 10, 0 0), (2 2, 2 4, 4 4, 4 2, 2 2))");
  ASSERT_TRUE(in.ok()) << in.error().describe();
  ASSERT_EQ(in.value().polygons.size(), 1u);
  ASSERT_EQ(in.value().polygons[0].size(), 2u);
  EXPECT_EQ(in.value().polygons[0][0].size(), 4u);
  EXPECT_EQ(in.value().polygons[0][1].size(), 4u);
  EXPECT_EQ(in.value().polygons[0][1][2], RatPoint(Point{4, 4}));
  Result<GridMapping> m = choose_grid({&in.value()}, {});
  Result<PolygonSet> s = to_polygon_set(in.value(), m.value());
  ASSERT_TRUE(s.ok()) << s.error().describe();
  EXPECT_EQ(s.value().polygons()[0].area(), mpq_class(96));
}

TEST(ReadWkt, MultiPolygonExactDecimalsAnyCaseAnyWhitespace) {
  Result<ParsedInput> in =
      wkt("multipolygon(((0.1 0,1 0,1 1.25,0.1 0)),\n ((-3e-1 5,-1 5,\t-1 6,-3E-1 5)))");
  ASSERT_TRUE(in.ok()) << in.error().describe();
  ASSERT_EQ(in.value().polygons.size(), 2u);
  EXPECT_EQ(in.value().polygons[0][0][0].x(), mpq_class(1, 10));
  EXPECT_EQ(in.value().polygons[0][0][2].y(), mpq_class(5, 4));
  EXPECT_EQ(in.value().polygons[1][0][0].x(), mpq_class(-3, 10));
  EXPECT_EQ(in.value().polygons[1][0].size(), 3u);
}

TEST(ReadWkt, SridPrefixIsSkipped) {
  Result<ParsedInput> in = wkt("SRID=4326;POLYGON((0 0,1 0,0 1,0 0))");
  ASSERT_TRUE(in.ok()) << in.error().describe();
  EXPECT_EQ(in.value().polygons[0][0].size(), 3u);
}

TEST(ReadWkt, EmptyGeometry) {
  Result<ParsedInput> in = wkt("POLYGON EMPTY");
  ASSERT_FALSE(in.ok());
  EXPECT_EQ(in.error().code, ErrorCode::EmptyRing);
}

TEST(ReadWkt, UnclosedRingIsClosedWithANote) {
  Result<ParsedInput> in = parse_polygon_file(kData + "/lenient/unclosed-ring.wkt");
  ASSERT_TRUE(in.ok()) << in.error().describe();
  ASSERT_EQ(in.value().polygons.size(), 1u);
  EXPECT_EQ(in.value().polygons[0][0].size(), 4u);  // nothing dropped: the closing edge is implied
  ASSERT_EQ(in.value().notes.size(), 1u);
  EXPECT_TRUE(has(in.value().notes[0], "unclosed-ring.wkt: polygon 0, ring 0: ring 0 is not closed"))
      << in.value().notes[0];
}

TEST(ReadWkt, ClosedRingsGiveNoNote) {
  Result<ParsedInput> in = wkt("POLYGON ((0 0, 4 0, 4 4, 0 4, 0 0), (1 1, 1 2, 2 2, 1 1))");
  ASSERT_TRUE(in.ok());
  EXPECT_TRUE(in.value().notes.empty());
  EXPECT_EQ(in.value().format, ".wkt");
}

TEST(ReadWkt, UnclosedHoleIsNamed) {
  Result<ParsedInput> in = wkt("MULTIPOLYGON (((0 0, 4 0, 4 4, 0 4, 0 0)), ((10 0, 14 0, 14 4, 10 0), (11 1, 12 1, 12 2)))");
  ASSERT_TRUE(in.ok());
  ASSERT_EQ(in.value().notes.size(), 1u);
  EXPECT_TRUE(has(in.value().notes[0], "polygon 1, ring 1: ring 1 is not closed")) << in.value().notes[0];
  EXPECT_EQ(in.value().polygons[1][1].size(), 3u);
}

TEST(ReadWkt, MissingCommaNamesThePlace) {
  Result<ParsedInput> in = parse_polygon_file(kData + "/bad/wkt-missing-comma.wkt");
  ASSERT_FALSE(in.ok());
  EXPECT_EQ(in.error().code, ErrorCode::Syntax);
  EXPECT_EQ(in.error().vertex, 2);
  EXPECT_TRUE(has(in.error().message, "expected ',' or ')' after vertex 2, found '0' (line 1, column 25)"))
      << in.error().message;
}

TEST(ReadWkt, ThreeDimensionsAreRejected) {
  Result<ParsedInput> in = wkt("POLYGON Z ((0 0 0, 1 0 0, 0 1 0, 0 0 0))");
  ASSERT_FALSE(in.ok());
  EXPECT_TRUE(has(in.error().message, "only 2D")) << in.error().message;
}

TEST(ReadWkt, PointsAndTwoPointLineStringsAreOperandsWithoutInterior) {
  Result<ParsedInput> rod = wkt("LINESTRING (0 0, 1.5 -2)");
  ASSERT_TRUE(rod.ok()) << rod.error().describe();
  EXPECT_TRUE(rod.value().polygons.empty());
  ASSERT_EQ(rod.value().points.size(), 2u);
  EXPECT_EQ(rod.value().points[1], RatPoint(mpq_class(3, 2), mpq_class(-2)));
  Result<ParsedInput> point = wkt("point (7/3 1)");
  ASSERT_TRUE(point.ok()) << point.error().describe();
  ASSERT_EQ(point.value().points.size(), 1u);
  EXPECT_EQ(point.value().points[0], RatPoint(mpq_class(7, 3), mpq_class(1)));
  Result<ParsedInput> three = wkt("LINESTRING (0 0, 1 1, 2 0)");
  ASSERT_FALSE(three.ok());
  EXPECT_EQ(three.error().code, ErrorCode::Unsupported);
  EXPECT_TRUE(has(three.error().message, "exactly two points, found 3")) << three.error().message;
  EXPECT_FALSE(wkt("POINT (0 0, 1 1)").ok());
  EXPECT_EQ(wkt("POINT EMPTY").error().code, ErrorCode::EmptyRing);
}

TEST(ReadWkt, OtherGeometriesAndGarbage) {
  EXPECT_FALSE(wkt("MULTILINESTRING ((0 0, 1 1))").ok());
  EXPECT_FALSE(wkt("GEOMETRYCOLLECTION (POINT (0 0))").ok());
  Result<ParsedInput> bad = wkt("POLYGON ((0 0, 1 x, 0 1, 0 0))");
  ASSERT_FALSE(bad.ok());
  EXPECT_TRUE(has(bad.error().message, "expected the y coordinate of vertex 1, found 'x'")) << bad.error().message;
  Result<ParsedInput> tail = wkt("POLYGON ((0 0, 1 0, 0 1, 0 0)) POLYGON");
  ASSERT_FALSE(tail.ok());
  EXPECT_TRUE(has(tail.error().message, "after the geometry")) << tail.error().message;
  Result<ParsedInput> cut = wkt("POLYGON ((0 0, 1 0, 0 1, 0 0)");
  ASSERT_FALSE(cut.ok());
  EXPECT_TRUE(has(cut.error().message, "end of the file")) << cut.error().message;
}

}  // namespace
}  // namespace msum
