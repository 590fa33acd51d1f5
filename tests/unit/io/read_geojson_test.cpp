// SPDX-License-Identifier: Apache-2.0
// The GeoJSON reader: geometry kinds, exact number text, features, and the ISR/CHL country data.
#include <gtest/gtest.h>

#include "msum/io.hpp"

namespace msum {
namespace {

const std::string kData = MSUM_TEST_DATA;

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

Result<ParsedInput> geojson(const std::string& text) { return parse_polygon_text(text, ".geojson", "t.geojson"); }

TEST(ReadGeoJson, PolygonWithExactNumbers) {
  Result<ParsedInput> in = geojson(
      R"({"type": "Polygon", "coordinates": [[[0.1, 0], [1e-2, 0.3], [12345678901234567890123, 2.5E+1], [0.1, 0]]]})");
  ASSERT_TRUE(in.ok()) << in.error().describe();
  const RatRing& r = in.value().polygons[0][0];
  ASSERT_EQ(r.size(), 3u);
  EXPECT_EQ(r[0].x(), mpq_class(1, 10));
  EXPECT_EQ(r[1].x(), mpq_class(1, 100));
  EXPECT_EQ(r[1].y(), mpq_class(3, 10));
  EXPECT_EQ(r[2].x(), mpq_class("12345678901234567890123"));
  EXPECT_EQ(r[2].y(), mpq_class(25));
}

TEST(ReadGeoJson, MultiPolygonInAFeatureWithAltitude) {
  Result<ParsedInput> in = geojson(R"({"type": "Feature", "properties": {"name": "x"}, "geometry":
      {"type": "MultiPolygon", "coordinates": [
        [[[0, 0, 7], [4, 0, 7], [4, 4, 7], [0, 0, 7]]],
        [[[10, 0], [20, 0], [20, 10], [10, 10], [10, 0]], [[12, 2], [12, 4], [14, 4], [12, 2]]]]}})");
  ASSERT_TRUE(in.ok()) << in.error().describe();
  ASSERT_EQ(in.value().polygons.size(), 2u);
  EXPECT_EQ(in.value().polygons[1].size(), 2u);
  Result<GridMapping> m = choose_grid({&in.value()}, {});
  Result<PolygonSet> s = to_polygon_set(in.value(), m.value());
  ASSERT_TRUE(s.ok()) << s.error().describe();
  EXPECT_EQ(s.value().polygons()[1].area(), mpq_class(98));
}

TEST(ReadGeoJson, FeatureCollectionTakesTheAskedFeature) {
  std::string text = R"({"type": "FeatureCollection", "features": [
      {"type": "Feature", "geometry": {"type": "Polygon", "coordinates": [[[0, 0], [1, 0], [0, 1], [0, 0]]]}},
      {"type": "Feature", "geometry": {"type": "Polygon", "coordinates": [[[5, 5], [7, 5], [5, 7], [5, 5]]]}}]})";
  Result<ParsedInput> first = geojson(text);
  ASSERT_TRUE(first.ok());
  EXPECT_EQ(first.value().polygons[0][0][0], RatPoint(Point{0, 0}));
  Result<ParsedInput> second = parse_polygon_text(text, ".json");
  ASSERT_TRUE(second.ok());
  ParseOptions o;
  o.feature = 1;
  Result<ParsedInput> from_text = parse_polygon_text(text, ".json", "two.json", o);
  ASSERT_TRUE(from_text.ok()) << from_text.error().describe();
  EXPECT_EQ(from_text.value().polygons[0][0][0], RatPoint(Point{5, 5}));
  // The same options from a file.
  std::string path = testing::TempDir() + "/two-features.geojson";
  {
    FILE* f = std::fopen(path.c_str(), "w");
    ASSERT_NE(f, nullptr);
    std::fputs(text.c_str(), f);
    std::fclose(f);
  }
  Result<ParsedInput> b = parse_polygon_file(path, o);
  ASSERT_TRUE(b.ok()) << b.error().describe();
  EXPECT_EQ(b.value().polygons[0][0][0], RatPoint(Point{5, 5}));
  o.feature = 2;
  Result<ParsedInput> c = parse_polygon_file(path, o);
  ASSERT_FALSE(c.ok());
  EXPECT_EQ(c.error().code, ErrorCode::Unsupported);
  EXPECT_TRUE(has(c.error().message, "has 2 features")) << c.error().message;
}

TEST(ReadGeoJson, TruncatedJson) {
  Result<ParsedInput> in = parse_polygon_file(kData + "/bad/truncated.geojson");
  ASSERT_FALSE(in.ok());
  EXPECT_EQ(in.error().code, ErrorCode::Syntax);
  EXPECT_TRUE(has(in.error().describe(), "truncated.geojson: invalid JSON")) << in.error().describe();
}

TEST(ReadGeoJson, StringCoordinateNamesItsPath) {
  Result<ParsedInput> in = parse_polygon_file(kData + "/bad/string-coordinate.geojson");
  ASSERT_FALSE(in.ok());
  EXPECT_EQ(in.error().code, ErrorCode::Syntax);
  EXPECT_EQ(in.error().vertex, 2);
  EXPECT_TRUE(has(in.error().message, "expected a number at $.coordinates[0][2][1], found a string"))
      << in.error().message;
}

TEST(ReadGeoJson, UnclosedRingAndOtherTypes) {
  Result<ParsedInput> open = geojson(R"({"type": "Polygon", "coordinates": [[[0, 0], [1, 0], [0, 1]]]})");
  ASSERT_FALSE(open.ok());
  EXPECT_TRUE(has(open.error().message, "not closed")) << open.error().message;
  // A LineString of two positions and a Point are operands without interior; other lengths
  // and other types are not read.
  Result<ParsedInput> rod = geojson(R"({"type": "LineString", "coordinates": [[0, 0], [1, 0.5]]})");
  ASSERT_TRUE(rod.ok()) << rod.error().describe();
  ASSERT_EQ(rod.value().points.size(), 2u);
  EXPECT_EQ(rod.value().points[1], RatPoint(mpq_class(1), mpq_class(1, 2)));
  Result<ParsedInput> point = geojson(R"({"type": "Feature", "geometry": {"type": "Point", "coordinates": [2, 3]}})");
  ASSERT_TRUE(point.ok()) << point.error().describe();
  ASSERT_EQ(point.value().points.size(), 1u);
  Result<ParsedInput> line = geojson(R"({"type": "LineString", "coordinates": [[0, 0], [1, 0], [1, 1]]})");
  ASSERT_FALSE(line.ok());
  EXPECT_TRUE(has(line.error().message, "exactly two positions")) << line.error().message;
  Result<ParsedInput> multi = geojson(R"({"type": "MultiPoint", "coordinates": [[0, 0]]})");
  ASSERT_FALSE(multi.ok());
  EXPECT_TRUE(has(multi.error().message, "'MultiPoint'")) << multi.error().message;
  Result<ParsedInput> none = geojson(R"({"type": "Feature", "geometry": null, "properties": {}})");
  ASSERT_FALSE(none.ok());
  EXPECT_TRUE(has(none.error().message, "no geometry")) << none.error().message;
}

TEST(ReadGeoJson, IsraelReadsAndValidatesAtScaleTwo) {
  Result<ParsedInput> in = parse_polygon_file(kData + "/countries/ISR.geojson");
  ASSERT_TRUE(in.ok()) << in.error().describe();
  ASSERT_EQ(in.value().polygons.size(), 1u);
  EXPECT_EQ(in.value().polygons[0][0].size(), 42u);  // 43 positions, the last repeating the first
  Result<GridMapping> m = choose_grid({&in.value()}, {});
  ASSERT_TRUE(m.ok()) << m.error().describe();
  EXPECT_EQ(m.value().scale_exponent, 2);
  Result<PolygonSet> s = to_polygon_set(in.value(), m.value());
  ASSERT_TRUE(s.ok()) << s.error().describe();
  EXPECT_EQ(s.value().polygons()[0].outer().size(), 42u);
}

TEST(ReadGeoJson, ChileReadsButItsSpikeIsNamed) {
  Result<ParsedInput> in = parse_polygon_file(kData + "/countries/CHL.geojson");
  ASSERT_TRUE(in.ok()) << in.error().describe();
  ASSERT_EQ(in.value().polygons[0].size(), 9u);
  EXPECT_EQ(in.value().polygons[0][0].size(), 514u);  // 515 positions
  Result<GridMapping> m = choose_grid({&in.value()}, {});
  ASSERT_TRUE(m.ok()) << m.error().describe();
  EXPECT_EQ(m.value().scale_exponent, 2);
  // The data rounded to two decimals leaves a spike: (-73.12, -48.92) -> (-73.12, -48.94) -> back.
  Result<PolygonSet> s = to_polygon_set(in.value(), m.value());
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().code, ErrorCode::RepeatedVertex);
  EXPECT_EQ(s.error().polygon, 0);
  EXPECT_EQ(s.error().ring, 0);
  EXPECT_EQ(s.error().vertex, 166);
  EXPECT_TRUE(has(s.error().message, "vertex 166 repeats vertex 164 (-7312, -4892): vertex 165 (-7312, -4894) is the tip "
                                     "of a zero-width spike"))
      << s.error().message;
}

}  // namespace
}  // namespace msum

namespace msum {
namespace {

// Regression: a deeply nested array was built into a recursive tree whose destructor overflowed
// the stack (a 6 MB file of '[' segfaulted); nesting is now capped.
TEST(ReadGeoJsonRegression, DeepNestingIsASyntaxErrorNotACrash) {
  const std::size_t n = 100000;
  const std::string text = std::string(n, '[') + std::string(n, ']');
  Result<ParsedInput> r = parse_polygon_text(text, ".geojson", "deep.geojson");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code, ErrorCode::Syntax);
  EXPECT_NE(r.error().describe().find("nesting deeper"), std::string::npos) << r.error().describe();
}

// Regression: 1e400 is an exact number outside the range (exit 4), not malformed JSON (exit 3).
TEST(ReadGeoJsonRegression, NumberBeyondDoubleRangeIsOutOfRange) {
  Result<ParsedInput> r =
      parse_polygon_text(R"({"type":"Polygon","coordinates":[[[0,0],[1e400,0],[0,1],[0,0]]]})", ".geojson", "big.geojson");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code, ErrorCode::OutOfRange);
}

}  // namespace
}  // namespace msum
